// Interface core (thesis Sec 3.2-3.3): snake moments -> bearing, depth and relative position. ROS-free.
//
// Frames (REP-103): camera optical frame z forward, x right, y down; body (base_link) x forward,
// y left, z up; the camera's optical axis is along body x (camera mounted level, looking forward).
// A target right of the image centre has camera x > 0 and body y < 0.
#pragma once

#include <string>

#include <Eigen/Core>

namespace convoy_tracking
{
/// Pinhole intrinsics, px. From CameraInfo (K) when a camera publishes it, else the calibration.
struct Intrinsics
{
  double fx = 835.235;
  double fy = 835.235;
  double cx = 319.5;
  double cy = 239.5;
  /// Empty when usable; otherwise names the bad field (NaN, non-positive focal length, ...).
  std::string validate() const;
};

struct InterfaceParams
{
  double depth_gain = 50.067;          ///< gamma = D b = L f (Eq 3.15), m px, (0, 1e6]
  double focal_length_px = 835.235;    ///< calibrated f (Eq 3.10), px; used when no CameraInfo, (0, 1e6]
  double switch_angle_rad = M_PI / 4;  ///< Eq 3.17: minor axis below |Phi| < this, major at and above, (0, pi/2)
  std::string depth_axis = "switch";   ///< "switch" (Eq 3.17), "minor" or "major" (for the Fig 3.6/3.7 study)
  Eigen::Vector3d camera_in_body{ 0.1, 0.0, 0.3 };  ///< optical centre in base_link, m
  double breadcrumb_rate_hz = 1.0;                  ///< Table 6.1, (0, 1000]
  /// A CameraInfo fx more than this fraction away from focal_length_px (the f the depth gain was
  /// calibrated with, gamma = L f) is refused (checkIntrinsics), (0, 1]
  double focal_tolerance = 0.2;
  std::string validate() const;
};

/// Whether intrinsics from a camera (its CameraInfo) can be trusted with calibration `p`, for an image
/// of width x height px (0 x 0: unknown, no principal-point check). Empty if plausible, otherwise one
/// sentence saying why not. Refused, in this order: a non-finite entry; fx or fy <= 0 (an uncalibrated
/// camera_info_manager sends K = 0); the placeholder fx = fy = 1 (image_publisher and other drivers
/// without a camera_info_url); the principal point outside [0, width] x [0, height]; fx more than
/// p.focal_tolerance from p.focal_length_px (the depth gain gamma = L f was calibrated with that f: with
/// another fx the depth and the bearing disagree); fy / fx off 1 by more than p.focal_tolerance.
std::string checkIntrinsics(const Intrinsics& k, unsigned width, unsigned height, const InterfaceParams& p);

/// The image size (px) assumed for the nominal principal point while the image's is unknown (0).
constexpr unsigned kNominalImageWidthPx = 640;
constexpr unsigned kNominalImageHeightPx = 480;

/// The intrinsics used while no CameraInfo is trusted (none arrived within camera_info_wait_s):
/// fx = fy = focal_length_px (the calibration's), the principal point at the image centre
/// ((width - 1) / 2, (height - 1) / 2), with kNominalImageWidthPx / HeightPx for an unknown (0) size.
Intrinsics nominalIntrinsics(double focal_length_px, unsigned width_px, unsigned height_px);

enum class DepthAxis
{
  Minor = 0,  ///< b = 2 h (Eq 3.17a)
  Major = 1   ///< b = 2 l (Eq 3.17b)
};

/// The snake quantities the interface needs (pixels, radians; see convoy_msgs/SnakeState).
struct SnakeMeasurement
{
  double xc = 0, yc = 0, l = 0, h = 0, phi = 0;
};

struct RelativePosition
{
  bool valid = false;
  std::string error;         ///< why not valid
  double depth_m = 0.0;      ///< D along the optical axis (Eq 3.16-3.17)
  double bearing_rad = 0.0;  ///< from the optical axis, positive to the left (REP-103)
  DepthAxis axis = DepthAxis::Minor;
  double b_px = 0.0;                                 ///< the side length used: 2h or 2l (l, h of Eq 3.9 are half-sides)
  Eigen::Vector3d camera = Eigen::Vector3d::Zero();  ///< in the camera optical frame, m
  Eigen::Vector3d body = Eigen::Vector3d::Zero();    ///< in base_link, m
};

/// Which side gives the depth (Eq 3.17): the target's vertical side. `mode` is "switch", "minor" or "major".
DepthAxis chooseDepthAxis(double phi_rad, double switch_angle_rad, const std::string& mode);

/// Eq 3.10 (bearing), 3.16-3.17 (depth D = gamma / b) and the pinhole back-projection.
/// Note: for a rectangle of sides W x H, Eq 3.9 gives l = W / 2 and h = H / 2, so b = 2 h (or 2 l) is the
/// side itself and gamma = L f holds with the physical side L (DESIGN.md: L = 0.060 m).
RelativePosition computeRelativePosition(const SnakeMeasurement& s, const Intrinsics& k, const InterfaceParams& p);

/// Calibration (Sec 3.2.1): average snake measurements of a target at a known depth D and lateral
/// offset X (camera x, right positive), then f = x_c / tan(theta) with tan(theta) = X / D (Eq 3.10)
/// and gamma = D b (Eq 3.15).
class Calibrator
{
public:
  Calibrator(double depth_m, double lateral_m, const Intrinsics& k, const InterfaceParams& p);
  void add(const SnakeMeasurement& s);
  int frames() const { return n_; }
  struct Result
  {
    bool success = false;
    std::string message;
    double focal_length_px = 0.0;
    double depth_gain = 0.0;
    int frames_used = 0;
  };
  /// f from Eq 3.10 when |X| is at least min_lateral_m (else the given intrinsics' fx is kept).
  Result result(double min_lateral_m = 0.01) const;

private:
  double depth_, lateral_;
  Intrinsics k_;
  InterfaceParams p_;
  int n_ = 0;
  double sum_xc_ = 0, sum_b_ = 0;
};

/// Writes "focal_length_px: ...\ndepth_gain: ..." (commented) to `path`, creating missing parent
/// directories. False + *error on failure.
bool writeCalibrationYaml(const std::string& path, double focal_length_px, double depth_gain, std::string* error);

/// Reads the two keys of a file writeCalibrationYaml wrote (or config/calibration.yaml): "key: value"
/// lines, '#' comments. False + *error when the file cannot be read, a key is missing or a value is not
/// a finite number > 0.
bool readCalibrationYaml(const std::string& path, double* focal_length_px, double* depth_gain, std::string* error);

}  // namespace convoy_tracking
