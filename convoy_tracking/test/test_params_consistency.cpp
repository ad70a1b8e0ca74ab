// One default per parameter: SnakeParams (its forEachParam) is the source of the snake tracker's;
// config/default.yaml's snake_tracker section and cfg/SnakeTracker.cfg must agree with it, and the
// interface's live parameters (cfg/Interface.cfg) with InterfaceParams (docs/parameters.md).
#include <gtest/gtest.h>

#include <params_consistency.h>

#include <cmath>

#include "convoy_tracking/InterfaceConfig.h"
#include "convoy_tracking/SnakeTrackerConfig.h"
#include "convoy_tracking/relative_position.h"
#include "convoy_tracking/snake_params.h"
#include "convoy_tracking/snake_tracker_ros.h"

using namespace convoy_common::testing;

namespace
{
const char* const kYaml = CONVOY_PACKAGE_DIR "/config/default.yaml";
}

TEST(SnakeParams, YamlHoldsEveryParameterWithTheStructDefault)
{
  const YAML::Node yaml = YAML::LoadFile(kYaml)["snake_tracker"];
  ASSERT_TRUE(yaml.IsMap());
  // the wrapper's own options (snake_tracker_ros.h TrackerOptions) are known keys too
  EXPECT_EQ(yamlMismatches(yaml, defaultsOf(convoy_tracking::SnakeParams()),
                           { "roi", "target_rgb", "target_hsv_std", "publish_view_address", "force_copy",
                             "publish_timing", "overlay_rate_hz" }),
            "");
  const convoy_tracking::TrackerOptions o;
  EXPECT_EQ(yaml["target_rgb"].as<std::vector<double>>(), o.target_rgb);
  EXPECT_EQ(yaml["target_hsv_std"].as<std::vector<double>>(), o.target_hsv_std);
  EXPECT_EQ(yaml["overlay_rate_hz"].as<double>(), o.overlay_rate_hz);
}

TEST(SnakeParams, CfgDefaultsAndRangesFollowTheStruct)
{
  EXPECT_EQ(cfgMismatches<convoy_tracking::SnakeTrackerConfig>(defaultsOf(convoy_tracking::SnakeParams())), "");
}

TEST(InterfaceParams, YamlAndCfgFollowTheStruct)
{
  const convoy_tracking::InterfaceParams p;
  const YAML::Node yaml = YAML::LoadFile(kYaml)["interface"];
  const convoy_tracking::InterfaceConfig& cfg = convoy_tracking::InterfaceConfig::__getDefault__();
  EXPECT_EQ(yaml["breadcrumb_rate_hz"].as<double>(), p.breadcrumb_rate_hz);
  EXPECT_EQ(cfg.breadcrumb_rate_hz, p.breadcrumb_rate_hz);
  EXPECT_EQ(yaml["depth_axis"].as<std::string>(), p.depth_axis);
  EXPECT_EQ(cfg.depth_axis, p.depth_axis);
  EXPECT_NEAR(yaml["switch_angle_deg"].as<double>(), p.switch_angle_rad * 180.0 / M_PI, 1e-12);
  EXPECT_NEAR(cfg.switch_angle_deg, p.switch_angle_rad * 180.0 / M_PI, 1e-12);
  EXPECT_EQ(yaml["focal_tolerance"].as<double>(), p.focal_tolerance);
  EXPECT_EQ(yaml["camera_x"].as<double>(), p.camera_in_body.x());
  EXPECT_EQ(yaml["camera_y"].as<double>(), p.camera_in_body.y());
  EXPECT_EQ(yaml["camera_z"].as<double>(), p.camera_in_body.z());
}

TEST(SnakeParams, EveryParameterHasOneNameAndEveryRangeIsValidated)
{
  EXPECT_EQ(duplicateNames(defaultsOf(convoy_tracking::SnakeParams())), "");
  EXPECT_EQ(unreportedRangedParams<convoy_tracking::SnakeParams>(), "");
}

TEST(SnakeParams, DocsTableIsTheStructs)
{
  EXPECT_EQ(docsTableMismatch(CONVOY_PACKAGE_DIR "/../docs/parameters.md", "snake_tracker",
                              defaultsOf(convoy_tracking::SnakeParams())),
            "");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
