// One default per parameter: ControllerParams / PlausibilityParams / RosParams (their forEachParam)
// are the source; config/default.yaml, cfg/Controller.cfg and docs/parameters.md's table must agree
// with them. The launch files' defaults are checked by tools/test/test_param_defaults.py.
#include <gtest/gtest.h>

#include <params_consistency.h>

#include "convoy_control/ControllerConfig.h"
#include "convoy_control/controller_params.h"
#include "convoy_control/controller_ros.h"

using namespace convoy_common::testing;

namespace
{
std::vector<ParamDefault> allDefaults()
{
  std::vector<ParamDefault> all = defaultsOf(convoy_control::ControllerParams());
  for (const auto& more : { defaultsOf(convoy_control::PlausibilityParams()), defaultsOf(convoy_control::RosParams()) })
    all.insert(all.end(), more.begin(), more.end());
  return all;
}
}  // namespace

TEST(ControllerParams, YamlHoldsEveryParameterWithTheStructDefaultAndNothingElse)
{
  const YAML::Node yaml = YAML::LoadFile(CONVOY_PACKAGE_DIR "/config/default.yaml");
  EXPECT_EQ(yamlMismatches(yaml, allDefaults()), "");
}

TEST(ControllerParams, CfgDefaultsAndRangesFollowTheStruct)
{
  EXPECT_EQ(cfgMismatches<convoy_control::ControllerConfig>(allDefaults()), "");
}

TEST(ControllerParams, EveryParameterHasOneNameAndEveryRangeIsValidated)
{
  EXPECT_EQ(duplicateNames(allDefaults()), "");
  EXPECT_EQ(unreportedRangedParams<convoy_control::ControllerParams>(), "");
  EXPECT_EQ(unreportedRangedParams<convoy_control::PlausibilityParams>(), "");
}

TEST(ControllerParams, DocsTableIsTheStructs)
{
  EXPECT_EQ(docsTableMismatch(CONVOY_PACKAGE_DIR "/../docs/parameters.md", "controller", allDefaults()), "");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
