// Run metrics (DESIGN.md "Metrics", docs/metrics.md).
#include "convoy_sim/metrics.h"

#include <convoy_common/geometry.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
namespace
{
void require(bool ok, const char* name, double value, const char* range)
{
  if (!ok)
  {
    std::ostringstream os;
    os << "metrics parameter " << name << " = " << value << " out of range: must be " << range;
    throw std::invalid_argument(os.str());
  }
}
}  // namespace

void MetricsParams::validate() const
{
  require(std::isfinite(footprint_radius_m) && footprint_radius_m >= 0.0, "footprint_radius_m", footprint_radius_m,
          ">= 0 m");
  require(std::isfinite(settle_threshold_m) && settle_threshold_m > 0.0, "settle_threshold_m", settle_threshold_m,
          "> 0 m");
  require(std::isfinite(backward_extension_m) && backward_extension_m >= 0.0, "backward_extension_m",
          backward_extension_m, ">= 0 m");
  require(std::isfinite(min_point_spacing_m) && min_point_spacing_m > 0.0 && min_point_spacing_m <= 1.0,
          "min_point_spacing_m", min_point_spacing_m, "in (0, 1] m");
  require(std::isfinite(gap_search_window_m) && gap_search_window_m > 0.0, "gap_search_window_m", gap_search_window_m,
          "> 0 m");
}

// ------------------------------------------------------------------------------------------------
double boxDistance(const Obstacle& b, const Eigen::Vector2d& p)
{
  const Eigen::Rotation2Dd to_box(-b.yaw);
  const Eigen::Vector2d d = to_box * (p - Eigen::Vector2d(b.x, b.y));
  const Eigen::Vector2d q = d.cwiseAbs() - Eigen::Vector2d(0.5 * b.size_x, 0.5 * b.size_y);
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(std::max(q.x(), q.y()), 0.0);
  return outside + inside;
}

namespace
{
std::array<Eigen::Vector2d, 4> bodyCorners(const Pose2D& p, double length, double width)
{
  const Eigen::Vector2d f(std::cos(p.yaw), std::sin(p.yaw)), l(-f.y(), f.x()), c(p.x, p.y);
  return { c + 0.5 * length * f + 0.5 * width * l, c - 0.5 * length * f + 0.5 * width * l,
           c - 0.5 * length * f - 0.5 * width * l, c + 0.5 * length * f - 0.5 * width * l };
}

using convoy_common::pointSegmentDistance;
}  // namespace

double bodyGap(const Pose2D& a, const Pose2D& b, double length_m, double width_m)
{
  const auto ca = bodyCorners(a, length_m, width_m), cb = bodyCorners(b, length_m, width_m);
  // separating axes of two rectangles: the edge normals of each; the least overlap says how deep they are
  double min_overlap = std::numeric_limits<double>::infinity();
  bool separated = false;
  for (const auto* poly : { &ca, &cb })
    for (int e = 0; e < 2; ++e)
    {
      const Eigen::Vector2d axis = ((*poly)[e + 1] - (*poly)[e]).normalized();
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const auto& q : ca)
      {
        a0 = std::min(a0, q.dot(axis));
        a1 = std::max(a1, q.dot(axis));
      }
      for (const auto& q : cb)
      {
        b0 = std::min(b0, q.dot(axis));
        b1 = std::max(b1, q.dot(axis));
      }
      const double overlap = std::min(a1, b1) - std::max(a0, b0);
      separated = separated || overlap <= 0.0;
      min_overlap = std::min(min_overlap, overlap);
    }
  if (!separated)
    return -min_overlap;
  // apart: the least distance is between a corner of one and an edge of the other
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
    {
      d = std::min(d, pointSegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      d = std::min(d, pointSegmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  return d;
}

Eigen::Isometry3d nominalCameraPose(const Pose2D& self, const Camera& camera)
{
  // world <- base_link (planar pose) <- camera_link (the mount, level) <- optical (z forward, x right, y down)
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(self.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(self.x, self.y, 0.0);
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(camera.mount_x, camera.mount_y, camera.mount_z);
  Eigen::Matrix3d link_to_optical;
  link_to_optical << 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0;  // columns: optical x, y, z in camera_link
  mount.linear() = link_to_optical;
  return T * mount;
}

std::optional<Eigen::Vector2d> plateInImage(const Eigen::Isometry3d& T_world_optical, const Camera& camera,
                                            const Pose2D& vehicle)
{
  // the plate centre (the vehicle's origin at the camera's mount height) in the optical frame
  const Eigen::Vector3d p = T_world_optical.inverse(Eigen::Isometry) *
                            Eigen::Vector3d(vehicle.x, vehicle.y, camera.mount_z);
  if (p.z() < 0.05)
    return std::nullopt;
  const double cx = camera.cx < 0.0 ? 0.5 * camera.width : camera.cx;
  const double cy = camera.cy < 0.0 ? 0.5 * camera.height : camera.cy;
  return Eigen::Vector2d(cx + camera.fx * p.x() / p.z(), cy + camera.fy * p.y() / p.z());
}

std::optional<Eigen::Vector2d> plateInImage(const Pose2D& self, const Camera& camera, const Pose2D& vehicle)
{
  return plateInImage(nominalCameraPose(self, camera), camera, vehicle);
}

namespace
{
struct SeenPlate
{
  const std::string* name;
  double u, forward;
  bool hidden;
};

/// The plates of `others` in front of the camera, nearest first, each marked hidden when a nearer
/// vehicle's body covers it on the image.
std::vector<SeenPlate> seenPlates(const Eigen::Isometry3d& T_world_optical, const Camera& camera,
                                  const std::vector<std::pair<std::string, Pose2D>>& others, double half_width_m)
{
  std::vector<SeenPlate> seen;
  const Eigen::Isometry3d T_optical_world = T_world_optical.inverse(Eigen::Isometry);
  for (const auto& o : others)
  {
    const auto px = plateInImage(T_world_optical, camera, o.second);
    if (px)
      seen.push_back({ &o.first, px->x(),
                       (T_optical_world * Eigen::Vector3d(o.second.x, o.second.y, camera.mount_z)).z(), false });
  }
  std::sort(seen.begin(), seen.end(), [](const SeenPlate& a, const SeenPlate& b) { return a.forward < b.forward; });
  for (std::size_t i = 0; i < seen.size(); ++i)
    for (std::size_t j = 0; j < i && !seen[i].hidden; ++j)
      seen[i].hidden = std::abs(seen[i].u - seen[j].u) < camera.fx * half_width_m / seen[j].forward;
  return seen;
}
}  // namespace

std::optional<std::string> trackedVehicle(const Pose2D& self, const Camera& camera,
                                          const std::vector<std::pair<std::string, Pose2D>>& others,
                                          const Eigen::Vector2d& centroid_px, double plate_half_width_m)
{
  return trackedVehicle(nominalCameraPose(self, camera), camera, others, centroid_px, plate_half_width_m);
}

std::optional<std::string> trackedVehicle(const Eigen::Isometry3d& T_world_optical, const Camera& camera,
                                          const std::vector<std::pair<std::string, Pose2D>>& others,
                                          const Eigen::Vector2d& centroid_px, double plate_half_width_m)
{
  const SeenPlate* best = nullptr;
  const auto seen = seenPlates(T_world_optical, camera, others, plate_half_width_m);
  for (const SeenPlate& p : seen)
    if (!p.hidden && (!best || std::abs(p.u - centroid_px.x()) < std::abs(best->u - centroid_px.x())))
      best = &p;
  if (!best)
    return std::nullopt;
  return *best->name;
}

std::vector<std::string> visiblePlates(const Pose2D& self, const Camera& camera,
                                       const std::vector<std::pair<std::string, Pose2D>>& others,
                                       double plate_half_width_m)
{
  std::vector<std::string> out;
  for (const SeenPlate& p : seenPlates(nominalCameraPose(self, camera), camera, others, plate_half_width_m))
    if (!p.hidden && p.u >= 0.0 && p.u < camera.width)
      out.push_back(*p.name);
  return out;
}

double footprintClearance(const Obstacle& b, const Eigen::Vector2d& p, double radius_m)
{
  return boxDistance(b, p) - radius_m;
}

// ------------------------------------------------------------------------------------------------
LeaderPath::LeaderPath(const MetricsParams& params) : params_(params)
{
  params_.validate();
}

void LeaderPath::add(const Eigen::Vector2d& p, double yaw_rad)
{
  if (!p.allFinite())
    return;
  if (points_.empty())
  {
    points_.push_back(p);
    s_.push_back(0.0);
    if (std::isfinite(yaw_rad))
      start_dir_ = Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad));
    has_tip_ = false;
    return;
  }
  const double d = (p - points_.back()).norm();
  if (d >= params_.min_point_spacing_m)
  {
    points_.push_back(p);
    s_.push_back(s_.back() + d);
    has_tip_ = false;
  }
  else
  {
    tip_ = p;
    has_tip_ = d > 0.0;
  }
}

double LeaderPath::length() const
{
  if (points_.empty())
    return 0.0;
  return has_tip_ ? s_.back() + (tip_ - points_.back()).norm() : s_.back();
}

std::size_t LeaderPath::vertexCount() const
{
  return points_.empty() ? 0 : 1 + points_.size() + (has_tip_ ? 1 : 0);
}

Eigen::Vector2d LeaderPath::vertex(std::size_t i) const
{
  if (i == 0)
    return points_.front() - params_.backward_extension_m * start_dir_;
  if (i <= points_.size())
    return points_[i - 1];
  return tip_;
}

double LeaderPath::vertexS(std::size_t i) const
{
  if (i == 0)
    return -params_.backward_extension_m;
  if (i <= points_.size())
    return s_[i - 1];
  return length();
}

LeaderPath::Projection LeaderPath::project(const Eigen::Vector2d& q) const
{
  const double inf = std::numeric_limits<double>::infinity();
  return project(q, -inf, inf);
}

LeaderPath::Projection LeaderPath::project(const Eigen::Vector2d& q, double s_min, double s_max) const
{
  Projection best;
  best.distance = std::numeric_limits<double>::infinity();
  const std::size_t n = vertexCount();
  if (n == 0)
    return best;
  bool any = false;
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    const double sa = vertexS(i), sb = vertexS(i + 1);
    if (sb < s_min || sa > s_max)
      continue;
    const Eigen::Vector2d a = vertex(i), b = vertex(i + 1);
    const double len = sb - sa;
    double u_lo = 0.0, u_hi = 1.0;
    if (len > 0.0)
    {
      u_lo = std::max(0.0, (s_min - sa) / len);
      u_hi = std::min(1.0, (s_max - sa) / len);
    }
    const Eigen::Vector2d ab = b - a;
    const double ab2 = ab.squaredNorm();
    double u = ab2 > 0.0 ? (q - a).dot(ab) / ab2 : 0.0;
    u = std::clamp(u, u_lo, std::max(u_lo, u_hi));
    const Eigen::Vector2d c = a + u * ab;
    const double d = (q - c).norm();
    if (!any || d < best.distance)
    {
      best.distance = d;
      best.s = sa + u * len;
      best.point = c;
      any = true;
    }
  }
  if (!any)  // a single point (or a window beyond both ends): the nearest vertex in the window
  {
    std::size_t k = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
    {
      const double s = vertexS(i);
      const double gap = std::max({ 0.0, s_min - s, s - s_max });
      if (gap < bd)
      {
        bd = gap;
        k = i;
      }
    }
    best.point = vertex(k);
    best.s = vertexS(k);
    best.distance = (q - best.point).norm();
  }
  return best;
}

// ------------------------------------------------------------------------------------------------
void FollowerMetrics::Stat::add(double v)
{
  sum_sq += v * v;
  max = n == 0 ? std::abs(v) : std::max(max, std::abs(v));
  ++n;
}

std::optional<double> FollowerMetrics::Stat::rms() const
{
  if (n == 0)
    return std::nullopt;
  return std::sqrt(sum_sq / static_cast<double>(n));
}

std::optional<double> FollowerMetrics::Stat::maximum() const
{
  if (n == 0)
    return std::nullopt;
  return max;
}

FollowerMetrics::FollowerMetrics(std::string name, double follow_distance_m, std::vector<Obstacle> obstacles,
                                 const MetricsParams& params)
  : name_(std::move(name)), follow_distance_m_(follow_distance_m), obstacles_(std::move(obstacles)), params_(params)
{
  params_.validate();
  if (!std::isfinite(follow_distance_m_) || follow_distance_m_ <= 0.0)
    throw std::invalid_argument("follow_distance_m must be > 0");
}

void FollowerMetrics::setTimeHeadway(double time_headway_s)
{
  if (!std::isfinite(time_headway_s) || time_headway_s < 0.0)
    throw std::invalid_argument("time_headway_s must be >= 0");
  time_headway_s_ = time_headway_s;
}

void FollowerMetrics::setConvoy(const std::string& follows, const Camera& camera, double plate_half_width_m)
{
  follows_ = follows;
  camera_ = camera;
  plate_half_width_m_ = plate_half_width_m;
}

FollowerRowMetrics FollowerMetrics::update(const FollowerSample& sample, const LeaderPath& leader,
                                           const LeaderPath* convoy_leader)
{
  FollowerRowMetrics row;
  if (!std::isfinite(sample.t_s) || (last_t_ && sample.t_s <= *last_t_))
    return row;
  const double dt = last_t_ ? sample.t_s - *last_t_ : 0.0;
  last_t_ = sample.t_s;

  // target lost time: the interval since the previous row counts when the status held over it was LOST
  if (last_snake_status_ && (*last_snake_status_ == SNAKE_LOST || *last_snake_status_ == SNAKE_ACQUIRING))
    *lost_s_ += dt;
  if (sample.snake_status)
  {
    last_snake_status_ = sample.snake_status;
    if (!lost_s_)
      lost_s_ = 0.0;
  }
  if (sample.crumbs_accepted)
    crumbs_accepted_ = sample.crumbs_accepted;
  if (sample.crumbs_refused)
    crumbs_refused_ = sample.crumbs_refused;
  leader_moved_ = leader_moved_ || sample.leader_moving;

  if (sample.odom && sample.desired && sample.odom->allFinite() && sample.desired->allFinite())
  {
    const double e = (*sample.odom - *sample.desired).norm();
    row.desired_error = e;
    if (!settle_t_ && e < params_.settle_threshold_m)
      settle_t_ = sample.t_s;
    if (settle_t_)
      desired_.add(e);
  }

  if (sample.truth && sample.truth->allFinite())
  {
    const Eigen::Vector2d& p = *sample.truth;
    if (!leader.empty())
    {
      const LeaderPath::Projection nearest = leader.project(p);
      row.path_deviation = nearest.distance;
      if (settle_t_)
        deviation_.add(nearest.distance);
      // the follower's place along the leader's path, followed from row to row so that a path
      // crossing itself (a full circle) does not make it jump to an earlier lap
      const LeaderPath::Projection along = follower_s_ ? leader.project(p, *follower_s_ - params_.gap_search_window_m,
                                                                        *follower_s_ + params_.gap_search_window_m)
                                                       : nearest;
      follower_s_ = along.s;
      const double v = sample.truth_speed && std::isfinite(*sample.truth_speed) ? std::max(0.0, *sample.truth_speed)
                                                                                : 0.0;
      const double gap = leader.length() - along.s - follow_distance_m_ - time_headway_s_ * v;
      row.gap_error = gap;
      gap_.add(gap);
      last_gap_ = gap;
      if (leader_moved_)
      {
        gap_sq_dt_ += gap * gap * dt;
        gap_peak_ = std::max(gap_peak_, std::abs(gap));
        have_gap_norm_ = true;
      }
    }
    if (convoy_leader && !convoy_leader->empty())
    {
      const double d = convoy_leader->project(p).distance;
      row.leader_path_deviation = d;
      if (settle_t_)
        leader_deviation_.add(d);
    }
    if (sample.truth_yaw && !sample.others.empty())
    {
      const Pose2D self{ p.x(), p.y(), *sample.truth_yaw };
      double g = std::numeric_limits<double>::infinity();
      for (const auto& o : sample.others)
        g = std::min(g, bodyGap(self, o.second, params_.body_length_m, params_.body_width_m));
      row.vehicle_gap = g;
      min_vehicle_gap_ = min_vehicle_gap_ ? std::min(*min_vehicle_gap_, g) : g;
      const bool contact = g <= 0.0;
      if (contact && !in_vehicle_contact_)
        ++vehicle_collisions_;
      in_vehicle_contact_ = contact;
    }
    // another vehicle's plate in view: what an identity swap would need
    if (camera_ && sample.truth_yaw)
      for (const std::string& v :
           visiblePlates(Pose2D{ p.x(), p.y(), *sample.truth_yaw }, *camera_, sample.others, plate_half_width_m_))
        if (v != follows_)
        {
          other_in_view_s_ += dt;
          break;
        }
    // identity: whose plate the tracked contour's centroid is on, judged from ground truth
    if (camera_ && sample.truth_yaw && sample.snake_centroid_px)
    {
      // through the camera that took the image when the simulator says where it was (the shaking mount,
      // the latency), else through the nominal camera at this row
      row.tracked_vehicle = sample.image_truth
                                ? trackedVehicle(sample.image_truth->T_world_optical, *camera_,
                                                 sample.image_truth->others, *sample.snake_centroid_px,
                                                 plate_half_width_m_)
                                : trackedVehicle(Pose2D{ p.x(), p.y(), *sample.truth_yaw }, *camera_, sample.others,
                                                 *sample.snake_centroid_px, plate_half_width_m_);
      const bool swapped = row.tracked_vehicle && *row.tracked_vehicle != follows_;
      if (swapped && !swapped_)
        ++swaps_;
      if (swapped)
        swap_s_ += dt;
      swapped_ = swapped;
    }
    else
      swapped_ = false;
    if (!obstacles_.empty())
    {
      double c = std::numeric_limits<double>::infinity();
      for (const Obstacle& b : obstacles_)
        c = std::min(c, footprintClearance(b, p, params_.footprint_radius_m));
      row.clearance = c;
      min_clearance_ = min_clearance_ ? std::min(*min_clearance_, c) : c;
      const bool contact = c <= 0.0;
      if (contact && !in_contact_)
        ++collisions_;
      in_contact_ = contact;
    }
  }
  return row;
}

FollowerSummary FollowerMetrics::summary() const
{
  FollowerSummary s;
  s.name = name_;
  s.rms_desired_error_m = desired_.rms();
  s.max_desired_error_m = desired_.maximum();
  s.rms_path_deviation_m = deviation_.rms();
  s.max_path_deviation_m = deviation_.maximum();
  s.rms_gap_error_m = gap_.rms();
  s.min_clearance_m = min_clearance_;
  s.collisions = collisions_;
  s.target_lost_s = lost_s_;
  s.breadcrumbs_accepted = crumbs_accepted_;
  s.settle_time_s = settle_t_;
  s.final_gap_error_m = last_gap_;
  s.rms_leader_path_deviation_m = leader_deviation_.rms();
  s.max_leader_path_deviation_m = leader_deviation_.maximum();
  s.vehicle_collisions = vehicle_collisions_;
  s.collisions = collisions_ + vehicle_collisions_;
  s.min_vehicle_gap_m = min_vehicle_gap_;
  s.breadcrumbs_rejected = crumbs_refused_;
  s.identity_swaps = swaps_;
  s.identity_swap_s = swap_s_;
  s.other_plate_in_view_s = other_in_view_s_;
  if (have_gap_norm_)
  {
    s.gap_error_l2 = std::sqrt(gap_sq_dt_);
    s.gap_error_peak_m = gap_peak_;
  }
  return s;
}

// ------------------------------------------------------------------------------------------------
namespace
{
std::string jsonString(const std::string& s)
{
  std::string out = "\"";
  for (char c : s)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        }
        else
          out += c;
    }
  }
  return out + "\"";
}

std::string jsonNumber(double v)
{
  if (!std::isfinite(v))
    return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string jsonNumber(const std::optional<double>& v)
{
  return v ? jsonNumber(*v) : "null";
}

std::string jsonNumber(const std::optional<unsigned>& v)
{
  return v ? std::to_string(*v) : "null";
}
}  // namespace

std::string toJson(const RunSummary& run)
{
  std::ostringstream os;
  os << "{\n";
  os << "  \"scenario\": " << jsonString(run.scenario) << ",\n";
  os << "  \"sim_duration_s\": " << jsonNumber(run.sim_duration_s) << ",\n";
  os << "  \"wall_duration_s\": " << jsonNumber(run.wall_duration_s) << ",\n";
  os << "  \"real_time_factor\": " << jsonNumber(run.real_time_factor) << ",\n";
  os << "  \"followers\": [";
  for (std::size_t i = 0; i < run.followers.size(); ++i)
  {
    const FollowerSummary& f = run.followers[i];
    os << (i ? ",\n" : "\n") << "    {\n";
    os << "      \"name\": " << jsonString(f.name) << ",\n";
    os << "      \"rms_desired_error_m\": " << jsonNumber(f.rms_desired_error_m) << ",\n";
    os << "      \"max_desired_error_m\": " << jsonNumber(f.max_desired_error_m) << ",\n";
    os << "      \"rms_path_deviation_m\": " << jsonNumber(f.rms_path_deviation_m) << ",\n";
    os << "      \"max_path_deviation_m\": " << jsonNumber(f.max_path_deviation_m) << ",\n";
    os << "      \"rms_gap_error_m\": " << jsonNumber(f.rms_gap_error_m) << ",\n";
    os << "      \"min_clearance_m\": " << jsonNumber(f.min_clearance_m) << ",\n";
    os << "      \"collisions\": " << f.collisions << ",\n";
    os << "      \"target_lost_s\": " << jsonNumber(f.target_lost_s) << ",\n";
    os << "      \"breadcrumbs_accepted\": " << jsonNumber(f.breadcrumbs_accepted) << ",\n";
    os << "      \"settle_time_s\": " << jsonNumber(f.settle_time_s) << ",\n";
    os << "      \"final_gap_error_m\": " << jsonNumber(f.final_gap_error_m) << ",\n";
    os << "      \"rms_leader_path_deviation_m\": " << jsonNumber(f.rms_leader_path_deviation_m) << ",\n";
    os << "      \"max_leader_path_deviation_m\": " << jsonNumber(f.max_leader_path_deviation_m) << ",\n";
    os << "      \"vehicle_collisions\": " << f.vehicle_collisions << ",\n";
    os << "      \"min_vehicle_gap_m\": " << jsonNumber(f.min_vehicle_gap_m) << ",\n";
    os << "      \"breadcrumbs_rejected\": " << jsonNumber(f.breadcrumbs_rejected) << ",\n";
    os << "      \"identity_swaps\": " << f.identity_swaps << ",\n";
    os << "      \"identity_swap_s\": " << jsonNumber(f.identity_swap_s) << ",\n";
    os << "      \"other_plate_in_view_s\": " << jsonNumber(f.other_plate_in_view_s) << ",\n";
    os << "      \"gap_error_l2\": " << jsonNumber(f.gap_error_l2) << ",\n";
    os << "      \"gap_error_peak_m\": " << jsonNumber(f.gap_error_peak_m) << ",\n";
    os << "      \"gap_error_ratio_l2\": " << jsonNumber(f.gap_error_ratio_l2) << ",\n";
    os << "      \"gap_error_ratio_peak\": " << jsonNumber(f.gap_error_ratio_peak) << ",\n";
    const auto pct = [](const Percentiles& p) {
      return "{\"median\": " + jsonNumber(p.median) + ", \"p99\": " + jsonNumber(p.p99) +
             ", \"n\": " + std::to_string(p.n) + "}";
    };
    os << "      \"pipeline_ms\": " << pct(f.pipeline_ms) << ",\n";
    os << "      \"stage_cpu_ms\": {";
    bool first = true;
    for (const auto& [stage, p] : f.stage_cpu_ms)
    {
      os << (first ? "" : ", ") << jsonString(stage) << ": " << pct(p);
      first = false;
    }
    os << "}\n";
    os << "    }";
  }
  os << (run.followers.empty() ? "]\n" : "\n  ]\n");
  os << "}\n";
  return os.str();
}

TimedPose alignToTime(const TimedPose& p, double t, double max_dt)
{
  const double dt = std::clamp(t - p.t, -max_dt, max_dt);
  TimedPose q = p;
  const double mid = p.yaw + 0.5 * p.omega * dt;
  q.x += p.v * dt * std::cos(mid);
  q.y += p.v * dt * std::sin(mid);
  q.yaw = std::atan2(std::sin(p.yaw + p.omega * dt), std::cos(p.yaw + p.omega * dt));
  q.t = p.t + dt;
  return q;
}

std::optional<double> quantile(std::vector<double> values, double q)
{
  if (values.empty() || !(q >= 0.0 && q <= 1.0))
    return std::nullopt;
  std::sort(values.begin(), values.end());
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
  return values[std::min(values.size() - 1, k == 0 ? 0 : k - 1)];
}

Percentiles percentiles(std::vector<double> values)
{
  Percentiles p;
  p.n = values.size();
  p.median = quantile(values, 0.5);
  p.p99 = quantile(std::move(values), 0.99);
  return p;
}

void PipelineTiming::add(const std::string& stage, std::int64_t frame_ns, double cpu_ms, double start_mono_s,
                         double end_mono_s)
{
  if (!std::isfinite(cpu_ms) || !std::isfinite(start_mono_s) || !std::isfinite(end_mono_s))
    return;
  cpu_[stage].push_back(cpu_ms);
  if (stage == "tracker")
    tracker_start_.emplace(frame_ns, start_mono_s);
  else if (stage == "controller")
    controller_end_.emplace(frame_ns, end_mono_s);  // the first command answering the frame
}

Percentiles PipelineTiming::latencyMs() const
{
  std::vector<double> ms;
  for (const auto& [frame, start] : tracker_start_)
  {
    const auto it = controller_end_.find(frame);
    if (it != controller_end_.end() && it->second >= start)
      ms.push_back(1e3 * (it->second - start));
  }
  return percentiles(std::move(ms));
}

std::map<std::string, Percentiles> PipelineTiming::stageCpuMs() const
{
  std::map<std::string, Percentiles> out;
  for (const auto& [stage, v] : cpu_)
    out[stage] = percentiles(v);
  return out;
}

}  // namespace convoy_sim
