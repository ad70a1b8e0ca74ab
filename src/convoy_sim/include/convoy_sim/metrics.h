// Run metrics of a simulated convoy (DESIGN.md "Metrics"; docs/metrics.md documents them).
// ROS-free: Eigen + std only. The recorder feeds one FollowerSample per trace row; a value that
// cannot be computed (nothing published it yet) is std::nullopt, never made up.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "convoy_sim/scenario.h"

namespace convoy_sim
{
/// Tuning of the metrics; defaults in one place.
struct MetricsParams
{
  double footprint_radius_m = 0.25;  ///< follower footprint circle (Pioneer 3-DX body radius), m
  double settle_threshold_m =
      0.05;  ///< desired error / path deviation count from the first desired error below this, m
  double backward_extension_m =
      100.0;                          ///< leader polyline extended backwards from its start along its start heading, m
  double min_point_spacing_m = 0.01;  ///< leader truth points closer than this to the previous are not added, m
  double gap_search_window_m =
      1.0;  ///< the follower's arc-length projection is searched within +-this of the previous one, m
  double body_length_m = 0.511;  ///< vehicle body for contacts (ARIA p3dx: 0.511 x 0.425 m, centred on base_link), m
  double body_width_m = 0.425;   ///< m

  /// Throws std::invalid_argument naming the parameter, its value and the allowed range.
  void validate() const;
};

/// SnakeState status values (mirrors convoy_msgs/SnakeState; the recorder static_asserts they match).
enum SnakeStatus : int
{
  SNAKE_IDLE = 0,
  SNAKE_TRACKING = 1,
  SNAKE_LOST = 2,
  SNAKE_ACQUIRING = 3  ///< a candidate being confirmed: counts as lost (no measurement)
};

/// A planar pose with its stamp and body twist (a sample of an Odometry-like topic).
struct TimedPose
{
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< m, m, rad
  double t = 0.0;                      ///< stamp, s
  double v = 0.0, omega = 0.0;         ///< forward speed m/s, turn rate rad/s
};

/// The pose brought to time t by its own twist (midpoint rule: exact for a constant twist up to
/// second order in omega dt), by at most max_dt either way. A trace row compares topics published
/// at different instants; at 0.5 m/s a sample 33 ms old is 1.7 cm behind.
TimedPose alignToTime(const TimedPose& p, double t, double max_dt);

/// Signed distance from point p (world) to the footprint of box b: > 0 outside, < 0 inside (minus the
/// distance to the nearest side), m.
double boxDistance(const Obstacle& b, const Eigen::Vector2d& p);

/// Clearance of a footprint circle of radius r centred on p to box b: boxDistance - r, m (<= 0: collision).
double footprintClearance(const Obstacle& b, const Eigen::Vector2d& p, double radius_m);

/// Signed distance between two vehicle bodies, rectangles length x width centred on their poses (x
/// along the heading): > 0 the least distance between them, <= 0 touching or overlapping (minus the
/// smallest overlap along a separating axis), m.
double bodyGap(const Pose2D& a, const Pose2D& b, double length_m, double width_m);

/// The nominal camera of a vehicle at `self`: camera_optical_frame in the world (z forward along body x,
/// x right, y down), level on the scenario's mount, no vibration, no pan.
Eigen::Isometry3d nominalCameraPose(const Pose2D& self, const Camera& camera);

/// Pixel (u right, v down) of a vehicle's plate centre, on its origin at the camera's mount height, in
/// the ideal (undistorted) image of the camera whose optical frame is `T_world_optical` (scenario.h
/// Camera: intrinsics, mount height); nullopt when it is less than 5 cm in front of the camera.
std::optional<Eigen::Vector2d> plateInImage(const Eigen::Isometry3d& T_world_optical, const Camera& camera,
                                            const Pose2D& vehicle);
/// The same through the nominal camera of a vehicle at `self`.
std::optional<Eigen::Vector2d> plateInImage(const Pose2D& self, const Camera& camera, const Pose2D& vehicle);

/// Whose plate a tracked contour centred at `centroid_px` is on, from ground truth: of the vehicles in
/// `others` whose plates are in front of the camera and not hidden behind a nearer vehicle's plate
/// (half width with its border `plate_half_width_m`: the bodies stay below the camera's line of sight),
/// the one whose plate projects nearest; nullopt when none is in view.
std::optional<std::string> trackedVehicle(const Pose2D& self, const Camera& camera,
                                          const std::vector<std::pair<std::string, Pose2D>>& others,
                                          const Eigen::Vector2d& centroid_px, double plate_half_width_m);
/// The same through the camera whose optical frame is `T_world_optical` (the simulator's true camera of
/// the image: the vibrating mount, the pan; `others` where they were at that image's exposure).
std::optional<std::string> trackedVehicle(const Eigen::Isometry3d& T_world_optical, const Camera& camera,
                                          const std::vector<std::pair<std::string, Pose2D>>& others,
                                          const Eigen::Vector2d& centroid_px, double plate_half_width_m);

/// The vehicles of `others` whose plates are in the image (projected inside its width) and not hidden
/// behind a nearer vehicle's plate.
std::vector<std::string> visiblePlates(const Pose2D& self, const Camera& camera,
                                       const std::vector<std::pair<std::string, Pose2D>>& others,
                                       double plate_half_width_m);

/// The leader's ground-truth path as a polyline growing with each sample, extended backwards from
/// its first point along its first heading. Arc length s is 0 at the start, negative on the extension.
class LeaderPath
{
public:
  explicit LeaderPath(const MetricsParams& params = MetricsParams());

  /// Adds the leader's truth position (world, m) and heading (rad); the first call fixes the start.
  void add(const Eigen::Vector2d& p, double yaw_rad);
  bool empty() const { return points_.empty(); }
  /// Arc length from the start to the leader's newest position, m.
  double length() const;

  struct Projection
  {
    double distance = 0.0;  ///< m
    double s = 0.0;         ///< arc length of the closest point, m (negative on the extension)
    Eigen::Vector2d point{ 0.0, 0.0 };
  };
  /// Closest point of the whole polyline (extension included) to q. Requires !empty().
  Projection project(const Eigen::Vector2d& q) const;
  /// Closest point among the parts of the polyline whose arc length lies in [s_min, s_max].
  Projection project(const Eigen::Vector2d& q, double s_min, double s_max) const;

private:
  std::size_t vertexCount() const;
  Eigen::Vector2d vertex(std::size_t i) const;  // 0: far end of the extension, then points_, then tip_
  double vertexS(std::size_t i) const;

  MetricsParams params_;
  std::vector<Eigen::Vector2d> points_;  // committed truth points, >= min spacing apart
  std::vector<double> s_;                // arc length of each committed point
  Eigen::Vector2d start_dir_{ 1.0, 0.0 };
  Eigen::Vector2d tip_{ 0.0, 0.0 };  // the newest position (may be closer than the spacing)
  bool has_tip_ = false;
};

/// What the recorder knows about one follower at one trace row. Positions: m.
struct FollowerSample
{
  double t_s = 0.0;                      ///< sim time of the row
  std::optional<Eigen::Vector2d> truth;  ///< ground truth, world
  std::optional<double> truth_speed;     ///< its true forward speed, m/s (the time-headway gap error)
  std::optional<double> truth_yaw;       ///< its heading, rad
  /// every other vehicle's true pose (world), named: contacts, and which plate the tracker is on
  std::vector<std::pair<std::string, Pose2D>> others;
  std::optional<Eigen::Vector2d> snake_centroid_px;  ///< the tracked contour's centroid while TRACKING, px
  /// The image the centroid was measured in, as the simulator took it (camera/pose_truth): its camera's
  /// optical frame in the world at the exposure's middle, and every other vehicle's pose at that
  /// instant. The identity judge projects the plates through it; nullopt: through the nominal camera at
  /// this row (a recording without it).
  struct ImageTruth
  {
    Eigen::Isometry3d T_world_optical = Eigen::Isometry3d::Identity();
    std::vector<std::pair<std::string, Pose2D>> others;
  };
  std::optional<ImageTruth> image_truth;
  bool leader_moving = false;           ///< the leader moves at this row (gap-error norms count from its first motion)
  std::optional<Eigen::Vector2d> odom;  ///< odometry position, odom
  std::optional<Eigen::Vector2d> desired;   ///< planner desired point, odom
  std::optional<int> snake_status;          ///< latest SnakeState status
  std::optional<unsigned> crumbs_accepted;  ///< latest DesiredState crumbs_accepted
  std::optional<unsigned> crumbs_refused;   ///< latest DesiredState crumbs_refused
};

/// The per-row metrics (trace.csv columns desired_error, path_deviation, gap_error, clearance).
struct FollowerRowMetrics
{
  std::optional<double> desired_error;   ///< |odom - desired|, m
  std::optional<double> path_deviation;  ///< distance of truth to the leader polyline, m
  std::optional<double> gap_error;    ///< arc length leader - follower - follow distance (+ h v with time headway), m
  std::optional<double> clearance;    ///< least footprint clearance to any obstacle, m
  std::optional<double> vehicle_gap;  ///< least body-to-body distance to any other vehicle, m
  std::optional<double> leader_path_deviation;  ///< distance of truth to the leader's own path (a convoy), m
  std::optional<std::string> tracked_vehicle;   ///< whose plate the tracked contour is on (nearest projection)
};

/// Median and 99th percentile (nearest rank) of a sample; nullopt when empty.
struct Percentiles
{
  std::optional<double> median;
  std::optional<double> p99;
  std::size_t n = 0;
};
Percentiles percentiles(std::vector<double> values);
/// The q-quantile (nearest rank, q in [0, 1]) of a sample; nullopt when empty.
std::optional<double> quantile(std::vector<double> values, double q);

/// The cost of each camera frame in one follower's pipeline, from the stages' reports
/// (convoy_msgs/StageTiming): CPU time per stage, and the latency from the tracker starting on a
/// frame to the controller publishing the command that answers it (CLOCK_MONOTONIC, so wall time
/// on the host, whatever the rate factor).
class PipelineTiming
{
public:
  /// stage: "camera" | "tracker" | "interface" | "planner" | "controller"; frame_ns: the image stamp.
  void add(const std::string& stage, std::int64_t frame_ns, double cpu_ms, double start_mono_s, double end_mono_s);
  /// tracker start -> first controller end of each frame that has both, ms.
  Percentiles latencyMs() const;
  /// CPU ms of each stage that reported.
  std::map<std::string, Percentiles> stageCpuMs() const;

private:
  std::map<std::int64_t, double> tracker_start_, controller_end_;
  std::map<std::string, std::vector<double>> cpu_;
};

/// One follower's entry of metrics.json.
struct FollowerSummary
{
  std::string name;
  std::optional<double> rms_desired_error_m;
  std::optional<double> max_desired_error_m;
  std::optional<double> rms_path_deviation_m;
  std::optional<double> max_path_deviation_m;
  std::optional<double> rms_gap_error_m;
  std::optional<double> min_clearance_m;
  int collisions = 0;  ///< number of contacts (clearance going <= 0)
  std::optional<double> target_lost_s;
  std::optional<unsigned> breadcrumbs_accepted;
  std::optional<double> settle_time_s;      ///< sim time the desired error first fell below the threshold (extension)
  std::optional<double> final_gap_error_m;  ///< gap error at the last row (extension)
  std::optional<double>
      rms_leader_path_deviation_m;  ///< distance from the leader's true path (a convoy), after settling
  std::optional<double> max_leader_path_deviation_m;
  int vehicle_collisions = 0;               ///< contacts with another vehicle's body (gap going <= 0)
  std::optional<double> min_vehicle_gap_m;  ///< least body-to-body distance to any vehicle, m
  std::optional<unsigned>
      breadcrumbs_rejected;            ///< breadcrumbs the planner refused (not where the vehicle ahead can be)
  int identity_swaps = 0;              ///< times the tracked plate became another vehicle's than the one followed
  double identity_swap_s = 0.0;        ///< time spent tracking another vehicle's plate, s
  double other_plate_in_view_s = 0.0;  ///< time another vehicle's plate (not the one followed) was in view, s
  /// string stability: the gap error's L2 norm (sqrt of the integral of its square, m s^0.5) and peak |e|
  /// from the leader's first motion on, and their ratios to the vehicle ahead's (null for the first follower)
  std::optional<double> gap_error_l2;
  std::optional<double> gap_error_peak_m;
  std::optional<double> gap_error_ratio_l2;
  std::optional<double> gap_error_ratio_peak;
  /// Host timing, not the simulation's (differs run to run): image in -> command out per frame, and
  /// CPU per stage, ms
  Percentiles pipeline_ms;
  std::map<std::string, Percentiles> stage_cpu_ms;
};

/// Accumulates one follower's metrics over the rows of a run.
class FollowerMetrics
{
public:
  FollowerMetrics(std::string name, double follow_distance_m, std::vector<Obstacle> obstacles,
                  const MetricsParams& params = MetricsParams());

  /// A convoy: the vehicle this follower's camera tracks, its camera and the plates' half width with
  /// their border, m (for the identity check).
  void setConvoy(const std::string& follows, const Camera& camera, double plate_half_width_m);

  /// The follower runs the planner's time-headway spacing (issue 16): its gap error is measured against
  /// follow distance + h * its true speed (>= 0), the gap its own policy asks for. h = 0: constant distance.
  void setTimeHeadway(double time_headway_s);

  /// Rows must come in increasing time; a row not later than the previous one is ignored (returns nullopt values).
  /// `leader` is the path of the vehicle followed (gap, path deviation); `convoy_leader`, when given, the
  /// leader's own path (leader_path_deviation).
  FollowerRowMetrics update(const FollowerSample& sample, const LeaderPath& leader,
                            const LeaderPath* convoy_leader = nullptr);
  FollowerSummary summary() const;

private:
  struct Stat
  {
    double sum_sq = 0.0;
    double max = 0.0;
    std::size_t n = 0;
    void add(double v);
    std::optional<double> rms() const;
    std::optional<double> maximum() const;
  };

  std::string name_;
  double follow_distance_m_;
  double time_headway_s_ = 0.0;
  std::vector<Obstacle> obstacles_;
  MetricsParams params_;

  std::optional<double> last_t_;
  std::optional<double> settle_t_;
  std::optional<double> follower_s_;  // arc-length coordinate tracked along the leader path
  Stat desired_, deviation_, gap_;
  std::optional<double> min_clearance_;
  int collisions_ = 0;
  bool in_contact_ = false;
  std::optional<int> last_snake_status_;
  std::optional<double> lost_s_;
  std::optional<unsigned> crumbs_accepted_;
  std::optional<double> last_gap_;
  Stat leader_deviation_;
  std::optional<double> min_vehicle_gap_;
  int vehicle_collisions_ = 0;
  bool in_vehicle_contact_ = false;
  std::optional<unsigned> crumbs_refused_;
  std::string follows_ = "leader";
  std::optional<Camera> camera_;
  double plate_half_width_m_ = 0.06;
  int swaps_ = 0;
  double swap_s_ = 0.0;
  bool swapped_ = false;
  double other_in_view_s_ = 0.0;
  bool leader_moved_ = false;
  double gap_sq_dt_ = 0.0;  // integral of the gap error squared since the leader's first motion, m^2 s
  double gap_peak_ = 0.0;
  bool have_gap_norm_ = false;
};

/// metrics.json content.
struct RunSummary
{
  std::string scenario;
  double sim_duration_s = 0.0;
  std::optional<double> wall_duration_s;
  std::optional<double> real_time_factor;
  std::vector<FollowerSummary> followers;
};

/// RunSummary as JSON (keys of the issue; null for nullopt), pretty-printed, ends with a newline.
std::string toJson(const RunSummary& run);

}  // namespace convoy_sim
