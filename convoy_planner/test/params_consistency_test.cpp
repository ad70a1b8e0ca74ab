// One default per parameter: PlannerParams / RosParams (their forEachParam) are the source;
// config/default.yaml and cfg/Planner.cfg must agree with them (docs/parameters.md). The launch
// files' defaults are checked by tools/test/test_param_defaults.py.
#include <gtest/gtest.h>

#include <params_consistency.h>

#include <limits>
#include <type_traits>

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

TEST(PlannerParams, EveryParameterIsValidatedOnceByName)
{
  const std::vector<ParamDefault> all = allDefaults();
  for (std::size_t i = 0; i < all.size(); ++i)
  {
    for (std::size_t j = i + 1; j < all.size(); ++j)
      EXPECT_NE(all[i].name, all[j].name) << "two fields read from one key";
  }
  convoy_planner::PlannerParams p;
  p.forEachParam([](const std::string&, auto& field, const std::string&, auto&&... range) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (sizeof...(range) == 1 && std::is_floating_point<T>::value)
      field = std::numeric_limits<T>::quiet_NaN();
    else if constexpr (sizeof...(range) == 1 && std::is_integral<T>::value)
      field = std::numeric_limits<T>::max();  // max: a range bounded by another field still excludes it
  });
  const std::string errors = p.validate();  // every ranged parameter bad at once: each reported by name
  for (const ParamDefault& d : defaultsOf(convoy_planner::PlannerParams()))
  {
    if (!d.has_range)
      continue;
    EXPECT_NE(errors.find(d.name + " = "), std::string::npos) << d.name << " not reported in: " << errors;
  }
}

TEST(PlannerParams, DocsTableIsTheStructs)
{
  // docs/parameters.md's table is written from the struct: paste the expected text below to update it
  const std::string table = markdownTable(allDefaults());
  EXPECT_EQ(docsSection(CONVOY_PACKAGE_DIR "/../docs/parameters.md", "planner"), table)
      << "docs/parameters.md between <!-- params:planner --> and <!-- /params:planner --> should read:\n" << table;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
