// One default per parameter: PlannerParams / RosParams (their forEachParam) are the source;
// config/default.yaml, cfg/Planner.cfg and docs/parameters.md's table must agree with them. The
// launch files' defaults are checked by tools/test/test_param_defaults.py.
#include <gtest/gtest.h>

#include <params_consistency.h>

#include "convoy_planner/PlannerConfig.h"
#include "convoy_planner/planner_params.h"
#include "convoy_planner/planner_ros.h"

using namespace convoy_common::testing;

namespace
{
std::vector<ParamDefault> allDefaults()
{
  std::vector<ParamDefault> all = defaultsOf(convoy_planner::PlannerParams());
  const std::vector<ParamDefault> ros = defaultsOf(convoy_planner::RosParams());
  all.insert(all.end(), ros.begin(), ros.end());
  return all;
}
}  // namespace

TEST(PlannerParams, YamlHoldsEveryParameterWithTheStructDefaultAndNothingElse)
{
  const YAML::Node yaml = YAML::LoadFile(CONVOY_PACKAGE_DIR "/config/default.yaml");
  EXPECT_EQ(yamlMismatches(yaml, allDefaults()), "");
}

TEST(PlannerParams, CfgDefaultsAndRangesFollowTheStruct)
{
  EXPECT_EQ(cfgMismatches<convoy_planner::PlannerConfig>(allDefaults()), "");
}

TEST(PlannerParams, EveryParameterHasOneNameAndEveryRangeIsValidated)
{
  EXPECT_EQ(duplicateNames(allDefaults()), "");
  EXPECT_EQ(unreportedRangedParams<convoy_planner::PlannerParams>(), "");
}

TEST(PlannerParams, DocsTableIsTheStructs)
{
  EXPECT_EQ(docsTableMismatch(CONVOY_PACKAGE_DIR "/../docs/parameters.md", "planner", allDefaults()), "");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
