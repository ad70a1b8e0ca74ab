#include "convoy_tracking/relative_position.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

#include <sys/stat.h>

#include <convoy_common/validation.h>

namespace convoy_tracking
{
std::string Intrinsics::validate() const
{
  using convoy_common::Range;
  const double inf = std::numeric_limits<double>::infinity();
  convoy_common::ParamErrors e;
  e.check("fx", fx, Range::leftOpen(0.0, 1e6), "px").check("fy", fy, Range::leftOpen(0.0, 1e6), "px");
  e.check("cx", cx, Range::open(-inf, inf), "px").check("cy", cy, Range::open(-inf, inf), "px");
  return e.str();
}

std::string InterfaceParams::validate() const
{
  using convoy_common::Range;
  const double inf = std::numeric_limits<double>::infinity();
  convoy_common::ParamErrors e;
  e.check("depth_gain", depth_gain, Range::leftOpen(0.0, 1e6), "m px");
  e.check("focal_length_px", focal_length_px, Range::leftOpen(0.0, 1e6), "px");
  e.check("switch_angle_deg", switch_angle_rad * 180.0 / M_PI, Range::open(0.0, 90.0), "deg");
  e.checkChoice("depth_axis", depth_axis, { "switch", "minor", "major" });
  e.check("camera_x", camera_in_body.x(), Range::open(-inf, inf), "m");
  e.check("camera_y", camera_in_body.y(), Range::open(-inf, inf), "m");
  e.check("camera_z", camera_in_body.z(), Range::open(-inf, inf), "m");
  e.check("breadcrumb_rate_hz", breadcrumb_rate_hz, Range::leftOpen(0.0, 1000.0), "Hz");
  e.check("focal_tolerance", focal_tolerance, Range::leftOpen(0.0, 1.0));  // a fraction of focal_length_px
  return e.str();
}

std::string checkIntrinsics(const Intrinsics& k, unsigned width, unsigned height, const InterfaceParams& p)
{
  std::ostringstream o;
  o << std::setprecision(6);
  if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) || !std::isfinite(k.cy))
    o << "non-finite intrinsics (fx = " << k.fx << ", fy = " << k.fy << ", cx = " << k.cx << ", cy = " << k.cy << ")";
  else if (!(k.fx > 0) || !(k.fy > 0))
    o << "focal length fx = " << k.fx << ", fy = " << k.fy
      << " px is not positive (an uncalibrated camera: K is all zero)";
  else if (std::fabs(k.fx - 1.0) < 1e-9 && std::fabs(k.fy - 1.0) < 1e-9)
    o << "placeholder K (fx = fy = 1 px, what image_publisher or a driver without a camera_info_url sends): "
         "calibrate the camera (camera_calibration) and give its driver the camera_info_url";
  else if (width > 0 && height > 0 && (k.cx < 0 || k.cx > width || k.cy < 0 || k.cy > height))
    o << "principal point (" << k.cx << ", " << k.cy << ") px is outside the " << width << "x" << height << " image";
  else if (std::fabs(k.fx / p.focal_length_px - 1.0) > p.focal_tolerance)
    o << "fx = " << k.fx << " px is inconsistent with the calibrated depth gain: gamma = " << p.depth_gain
      << " m px was calibrated with f = " << p.focal_length_px
      << " px (target side L = gamma / f = " << p.depth_gain / p.focal_length_px << " m), fx is "
      << std::setprecision(3) << 100.0 * std::fabs(k.fx / p.focal_length_px - 1.0) << " % off (tolerance "
      << 100.0 * p.focal_tolerance << " %): recalibrate (./convoy calibrate) or fix the camera's camera_info";
  else if (std::fabs(k.fy / k.fx - 1.0) > p.focal_tolerance)
    o << "fy = " << k.fy << " px differs from fx = " << k.fx << " px by more than " << std::setprecision(3)
      << 100.0 * p.focal_tolerance << " % (not a plausible pixel aspect)";
  return o.str();
}

DepthAxis chooseDepthAxis(double phi, double switch_angle, const std::string& mode)
{
  if (mode == "minor")
    return DepthAxis::Minor;
  if (mode == "major")
    return DepthAxis::Major;
  return std::fabs(phi) < switch_angle ? DepthAxis::Minor : DepthAxis::Major;
}

Intrinsics nominalIntrinsics(double focal_length_px, unsigned width_px, unsigned height_px)
{
  Intrinsics k;
  k.fx = k.fy = focal_length_px;
  k.cx = ((width_px > 0 ? width_px : kNominalImageWidthPx) - 1.0) / 2.0;
  k.cy = ((height_px > 0 ? height_px : kNominalImageHeightPx) - 1.0) / 2.0;
  return k;
}

RelativePosition computeRelativePosition(const SnakeMeasurement& s, const Intrinsics& k, const InterfaceParams& p)
{
  RelativePosition r;
  const std::string ke = k.validate();
  if (!ke.empty())
  {
    r.error = "intrinsics: " + ke;
    return r;
  }
  if (!std::isfinite(s.xc) || !std::isfinite(s.yc) || !std::isfinite(s.l) || !std::isfinite(s.h) ||
      !std::isfinite(s.phi))
  {
    r.error = "snake measurement has a non-finite value";
    return r;
  }
  r.axis = chooseDepthAxis(s.phi, p.switch_angle_rad, p.depth_axis);
  r.b_px = 2.0 * (r.axis == DepthAxis::Minor ? s.h : s.l);
  if (!(r.b_px > 1e-6))
  {
    r.error = "target side b is zero";
    return r;
  }
  r.depth_m = p.depth_gain / r.b_px;      // Eq 3.16
  const double u = (s.xc - k.cx) / k.fx;  // tan(theta), theta to the right (Eq 3.10)
  const double v = (s.yc - k.cy) / k.fy;
  r.bearing_rad = -std::atan(u);  // REP-103: positive to the left
  r.camera = Eigen::Vector3d(r.depth_m * u, r.depth_m * v, r.depth_m);
  // optical (x right, y down, z forward) -> body (x forward, y left, z up)
  r.body = p.camera_in_body + Eigen::Vector3d(r.camera.z(), -r.camera.x(), -r.camera.y());
  // finite inputs can still overflow (a centroid 1e308 px off the principal point, f near 0)
  // (or underflow: a side of 1e308 px puts the target at depth 0)
  if (!std::isfinite(r.b_px) || !(r.depth_m > 0.0) || !std::isfinite(r.depth_m) || !std::isfinite(r.bearing_rad) ||
      !r.camera.allFinite() || !r.body.allFinite())
  {
    r.error = "relative position overflows (measurement or intrinsics out of any real range)";
    return r;
  }
  r.valid = true;
  return r;
}

Calibrator::Calibrator(double depth_m, double lateral_m, const Intrinsics& k, const InterfaceParams& p)
  : depth_(depth_m), lateral_(lateral_m), k_(k), p_(p)
{}

void Calibrator::add(const SnakeMeasurement& s)
{
  if (!std::isfinite(s.xc) || !std::isfinite(s.l) || !std::isfinite(s.h) || !std::isfinite(s.phi))
    return;
  const DepthAxis a = chooseDepthAxis(s.phi, p_.switch_angle_rad, p_.depth_axis);
  sum_b_ += 2.0 * (a == DepthAxis::Minor ? s.h : s.l);
  sum_xc_ += s.xc - k_.cx;
  ++n_;
}

Calibrator::Result Calibrator::result(double min_lateral_m) const
{
  Result r;
  r.frames_used = n_;
  std::ostringstream o;
  if (!(std::isfinite(depth_) && depth_ > 0))
    o << "depth_m = " << depth_ << " must be > 0";
  else if (!std::isfinite(lateral_))
    o << "lateral_m must be finite";
  else if (n_ == 0)
    o << "no tracked frames to average";
  if (!o.str().empty())
  {
    r.message = o.str();
    return r;
  }
  const double xc = sum_xc_ / n_, b = sum_b_ / n_;
  r.depth_gain = depth_ * b;  // Eq 3.15
  if (std::fabs(lateral_) >= min_lateral_m)
  {
    r.focal_length_px = xc / (lateral_ / depth_);  // Eq 3.10: f = x_c / tan(theta)
    if (!(r.focal_length_px > 0))
    {
      r.message = "the target's image offset has the wrong sign for lateral_m (x_c = " + std::to_string(xc) + " px)";
      return r;
    }
  }
  else
    r.focal_length_px = k_.fx;
  // a result the interface refuses to load is no calibration (an offset of 1e-300 m gave f = inf)
  InterfaceParams check = p_;
  check.focal_length_px = r.focal_length_px;
  check.depth_gain = r.depth_gain;
  const std::string invalid = check.validate();
  if (!invalid.empty())
  {
    r.message = "calibration result rejected: " + invalid;
    return r;
  }
  r.success = true;
  std::ostringstream m;
  m << "f = " << r.focal_length_px << " px, gamma = " << r.depth_gain << " m px from " << n_ << " frames";
  r.message = m.str();
  return r;
}

namespace
{
/// mkdir -p of the directory part of `path`; false + *error when a component cannot be made.
bool makeParents(const std::string& path, std::string* error)
{
  for (size_t pos = path.find('/', 1); pos != std::string::npos; pos = path.find('/', pos + 1))
  {
    const std::string dir = path.substr(0, pos);
    if (::mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST)
    {
      if (error)
        *error = "cannot create directory " + dir + ": " + std::strerror(errno);
      return false;
    }
  }
  return true;
}
}  // namespace

bool writeCalibrationYaml(const std::string& path, double f, double gamma, std::string* error)
{
  if (!makeParents(path, error))
    return false;
  std::ofstream out(path);
  if (!out)
  {
    if (error)
      *error = "cannot write " + path + ": " + std::strerror(errno);
    return false;
  }
  out << std::setprecision(9);
  out << "# convoy_tracking calibration (thesis Sec 3.2.1), written by the interface's calibrate service.\n"
      << "# focal length f = x_c / tan(theta) (Eq 3.10), px\n"
      << "focal_length_px: " << f << "\n"
      << "# depth gain gamma = D b (Eq 3.15), m px (b: the target's vertical side in the image, px)\n"
      << "depth_gain: " << gamma << "\n";
  if (!out)
  {
    if (error)
      *error = "error writing " + path;
    return false;
  }
  return true;
}

bool readCalibrationYaml(const std::string& path, double* focal_length_px, double* depth_gain, std::string* error)
{
  std::ifstream in(path);
  if (!in)
  {
    if (error)
      *error = "cannot read " + path;
    return false;
  }
  double f = NAN, gamma = NAN;
  std::string line;
  while (std::getline(in, line))
  {
    const size_t hash = line.find('#');
    if (hash != std::string::npos)
      line.erase(hash);
    const size_t colon = line.find(':');
    if (colon == std::string::npos)
      continue;
    std::string key = line.substr(0, colon);
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    const std::string value = line.substr(colon + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    const bool number = end != value.c_str() &&
                        value.find_first_not_of(" \t\r", end - value.c_str()) == std::string::npos;
    if (key == "focal_length_px")
      f = number ? v : NAN;
    else if (key == "depth_gain")
      gamma = number ? v : NAN;
  }
  std::ostringstream o;
  if (!(std::isfinite(f) && f > 0))
    o << path << ": focal_length_px missing or not a finite number > 0";
  else if (!(std::isfinite(gamma) && gamma > 0))
    o << path << ": depth_gain missing or not a finite number > 0";
  if (!o.str().empty())
  {
    if (error)
      *error = o.str();
    return false;
  }
  *focal_length_px = f;
  *depth_gain = gamma;
  return true;
}

}  // namespace convoy_tracking
