// The simulated world (node `world`): sim time, every vehicle's base, the leader's driver, static
// frames, markers. See docs/simulation.md "World", "Time" and "Lock-step".
//
//   pub  /clock (rosgraph_msgs/Clock)                at every published state
//   pub  /world/state (convoy_sim/WorldState)        every vehicle's truth and odometry: at state_rate_hz
//                                                    and at every camera frame (frame = true)
//   sub  /<follower>/cmd_vel (Twist or TwistStamped) the follower's command; stamped: the image stamp it was
//                                                    computed from (lock-step needs it)
//   sub  /<leader>/cmd_vel (Twist)                   leader mode "cmd_vel" only (teleop)
//   sub  /<follower>/pipeline_timing (StageTiming)   lock-step: which stage answered the last frame
//   pub  /<leader>/odom, /<leader>/base_pose_ground_truth (Odometry), tf <leader>/odom -> <leader>/base_link
//   tf_static world -> <vehicle>/odom at the start poses
//   pub  ~markers (visualization_msgs/MarkerArray, latched): obstacles, the target plate, the leader's path
//   pub  ~done (std_msgs/Bool, latched): true once sim time passes duration_s (the clock keeps running)
//
// Lock-step: after publishing a camera frame's state the world waits until every follower's
// command stamped with that frame has arrived, then applies each at stamp + pipeline_latency_s.
// A follower that does not answer within lockstep_timeout_s (wall) ends the run with an error
// naming the stage that did not answer. Free-running: the clock is paced against the wall clock
// and commands apply when they arrive.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <convoy_msgs/StageTiming.h>
#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <topic_tools/shape_shifter.h>

#include "convoy_sim/diff_drive_params.h"
#include "convoy_sim/leader_driver.h"
#include "convoy_sim/scenario.h"
#include "convoy_sim/vehicle_plant.h"

namespace convoy_sim
{
struct WorldParams
{
  std::string scenario_file;  ///< required
  /// sim / wall; < 0: the scenario's; +inf: "max" (as fast as the machine allows; lock-step only)
  double rate_factor = -1.0;
  int lockstep = -1;                 ///< -1: the scenario's; 0 free-running; 1 lock-step
  double pipeline_latency_s = -1;    ///< image -> command at the wheels, s; < 0: the scenario's
  double lockstep_timeout_s = 20.0;  ///< wall s a follower may take to answer one frame
  double startup_timeout_s = 120.0;  ///< wall s to wait for every node before the clock starts
  double state_rate_hz = 50.0;       ///< /world/state (odometry) rate between frames, Hz, [1, 1000]
  double leader_cmd_rate_hz = 100;   ///< leader command rate, Hz, [10, 1000]
  double reference_step_s = 0.001;   ///< the leader reference's integration step, s, (0, 0.01]
  std::string leader_name = "leader";
  std::string world_frame = "world";
  bool leader_feedback = true;  ///< correct the leader onto the primitives from its true pose
  LeaderDriverParams driver;
  DiffDriveParams leader_base;    ///< ~leader_base/* (config/base_leader.yaml)
  DiffDriveParams follower_base;  ///< ~follower_base/* (config/base_follower.yaml); encoder errors per scenario
  std::vector<std::string> wait_for_subscribers;  ///< topics that need a subscriber before the clock starts
  int state_subscribers = -1;                     ///< /world/state subscribers to wait for at least (< 0: one per
                                                  ///< follower); every one the master lists is waited for
  /// lock-step: per follower, topics (relative to its namespace) that must have a subscriber
  /// before the clock starts: the chain camera -> tracker -> interface -> planner -> controller
  std::vector<std::string> chain_topics{ "camera/image_raw", "snake_state", "leader_position", "desired_state" };
  /// lock-step: topics (std_msgs/Header) on which observers (the recorder) acknowledge each frame by
  /// its stamp; the world also waits for these, so they see every frame whatever the host's load
  std::vector<std::string> lockstep_observers;
  std::string error_file;  ///< optional: the reason of a failed run is written here too
  /// optional: free-running, the image stamp -> command-at-the-base latency of each follower is
  /// written here as JSON when the scenario is done (how pipeline_latency_s was measured)
  std::string latency_file;
  void validate() const;
};

WorldParams loadWorldParams(const ros::NodeHandle& pnh);

class WorldRos
{
public:
  WorldRos(ros::NodeHandle nh, ros::NodeHandle pnh);  ///< throws on a bad scenario / parameter
  /// Runs the world until ROS shuts down (0) or a lock-step follower stops answering (1).
  /// Call from the main thread (an AsyncSpinner serves the callbacks).
  int run();

  bool lockstep() const { return lockstep_; }
  double rateFactor() const { return rate_; }

private:
  struct FollowerLink
  {
    std::string name;
    std::size_t plant = 0;  // index into plants_
    ros::Subscriber cmd_sub, timing_sub;
    std::int64_t last_cmd_ns = -1;                 // stamp of the newest stamped command (guarded by mutex_)
    std::map<std::string, std::int64_t> stage_ns;  // newest frame stamp each stage reported
    std::uint64_t commands = 0, late = 0;
    std::vector<double> latency_s;  // free-running: arrival (sim time) - stamp of each stamped command
  };

  void cmdCallback(std::size_t follower, const topic_tools::ShapeShifter::ConstPtr& msg);  // spinner thread
  void timingCallback(std::size_t follower, const convoy_msgs::StageTiming::ConstPtr& msg);
  void leaderCmdCallback(const geometry_msgs::Twist::ConstPtr& msg);
  void publishStatic();
  bool waitForNodes();
  void driveLeader(double t);
  void publishState(std::int64_t t_ns, bool frame, std::uint64_t frame_index);
  bool waitForCommands(std::int64_t t_ns);
  /// Wall time a lock-step frame may take to be answered: the start-up timeout for the first one.
  double frameTimeoutS() const;
  std::uint64_t frames_answered_ = 0;  ///< lock-step frames every follower and observer answered
  std::string whoIsLate(const FollowerLink& f, std::int64_t t_ns) const;
  void fail(const std::string& why);
  void writeLatency() const;

  WorldParams params_;
  Scenario scenario_;
  bool lockstep_ = true;
  double rate_ = 1.0;
  double latency_s_ = 0.0;
  ros::NodeHandle nh_, pnh_;
  ros::Publisher clock_pub_, state_pub_, markers_pub_, done_pub_, leader_odom_pub_, leader_truth_pub_;
  ros::Subscriber leader_cmd_sub_;
  tf2_ros::TransformBroadcaster tf_;
  std::unique_ptr<LeaderReference> reference_;

  mutable std::mutex mutex_;          // guards plants_ (callbacks queue commands), links' stamps
  std::condition_variable answered_;  // a stamped command arrived
  std::vector<VehiclePlant> plants_;  // leader first, then the followers in scenario order
  std::vector<FollowerLink> followers_;
  struct Observer
  {
    std::string topic;
    ros::Subscriber sub;
    std::int64_t acked_ns = -1;  // guarded by mutex_
  };
  std::vector<Observer> observers_;
  double now_s_ = 0.0;                              // the world's current time (free-running commands apply here)
  std::chrono::steady_clock::time_point now_wall_;  // when the world got to now_s_
  std::int64_t awaited_ns_ = -1;                    // lock-step: the frame whose commands the world waits for
};

}  // namespace convoy_sim
