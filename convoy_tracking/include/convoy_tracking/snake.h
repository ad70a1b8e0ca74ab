// Statistical pressure snake (thesis Sec 3.1): a closed contour of control points pushed along its
// normal by the statistical pressure rho (1 - eps) of Eq 3.3-3.4 and held smooth by an internal term
// that keeps a constant third derivative (Perrin & Smith, thesis Ref 15). ROS-free.
//
// Only the pixels the contour needs are read (bilinear local averages at the control points,
// converted to HSV one sample at a time), in the layout the frame arrived in (ImageView + the
// per-layout readers of pixel_access.h): the frame is never converted or copied as a whole.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include "convoy_tracking/colour_model.h"
#include "convoy_tracking/image_view.h"
#include "convoy_tracking/moments.h"
#include "convoy_tracking/snake_params.h"

namespace convoy_tracking
{
/// Same values as convoy_msgs/SnakeState's constants.
enum class SnakeStatus : std::uint8_t
{
  Idle = 0,
  Tracking = 1,
  Lost = 2,
  Acquiring = 3  ///< a candidate found after a loss is being confirmed: not the target yet, no measurement
};
enum class LostReason : std::uint8_t
{
  None = 0,
  AreaCollapse = 1,
  ColourMismatch = 2,
  LeftImage = 3,
  SelfIntersection = 4,
  BadImage = 5,
  NoModel = 6,
  Identity = 7,    ///< the contour jumped (area or centroid changed more in a frame than the target can)
  Unconfirmed = 8  ///< (Acquiring) the candidate does not match the last known target yet
};
enum SnakeFlags : std::uint8_t
{
  kFlagNone = 0,
  kFlagTouchesBorder = 1,
  kFlagPartial = 2,
  kFlagReacquired = 4
};

const char* statusName(SnakeStatus s);
const char* reasonName(LostReason r);

struct SnakeResult
{
  SnakeStatus status = SnakeStatus::Idle;
  LostReason reason = LostReason::NoModel;
  std::uint8_t flags = kFlagNone;
  /// Control points, px, counter-clockwise as seen in the image (negative shoelace area in x right / y down).
  std::vector<Eigen::Vector2d> contour;
  ContourMoments moments;     ///< while lost: the last good moments
  double colour_match = 0.0;  ///< mean eps of the interior samples
  int iterations = 0;
  double time_ms = 0.0;  ///< wall time of track(), ms
};

class Snake
{
public:
  explicit Snake(const SnakeParams& params = SnakeParams());

  /// Replaces the parameters (call between frames). Keeps the contour and the colour model
  /// except that the model's gains / mode / floors follow the new parameters.
  void setParams(const SnakeParams& params);
  const SnakeParams& params() const { return params_; }

  /// Learns the colour model from `roi` of `image` and starts the contour on the ROI's border
  /// (shrunk by 2 px). Returns false with *error on an invalid image or an empty / out-of-image /
  /// zero-area ROI.
  bool initFromRoi(const ImageView& image, const Roi& roi, std::string* error);
  bool initFromRoi(const vpImage<vpRGBa>& image, const Roi& roi, std::string* error);
  /// Uses a given colour model; the target is found by the coarse colour search on the next frame.
  void setColourModel(const ColourModel& model);
  const ColourModel& colourModel() const { return model_; }
  bool hasModel() const { return model_.valid; }

  /// One frame: iterate the contour (bounded), decide the status, re-acquire when lost.
  /// The image in any layout ImageView reads, read in place (an invalid view: Lost / BadImage).
  SnakeResult track(const ImageView& image);
  SnakeResult track(const vpImage<vpRGBa>& image);

  /// Coarse colour search on a grid of search_step_px over the whole image (or `area` if non-empty):
  /// the bounding box of the largest 4-connected blob of matching grid cells. False if none.
  bool coarseSearch(const ImageView& image, const Roi& area, Roi* found) const;
  bool coarseSearch(const vpImage<vpRGBa>& image, const Roi& area, Roi* found) const;

  /// Reports the image as unusable (e.g. a bad encoding) and returns the Lost / BadImage result.
  SnakeResult reportBadImage();

  const std::vector<Eigen::Vector2d>& contour() const { return contour_; }
  bool tracking() const { return tracking_; }
  /// A candidate found after a loss is being confirmed (status Acquiring).
  bool acquiring() const { return acquiring_; }

private:
  // The per-frame work is a template on the pixel reader Px (pixel_access.h); instantiated in
  // snake.cpp for every layout.
  template <class Px>
  SnakeResult trackPixels(const Px& px);
  // trackPixels' steps, in the order it runs them, on one frame's working state
  struct Frame
  {
    double match_needed = 0.0;  ///< interior colour match a good contour needs
    bool was_tracking = false;  ///< the state the frame started in
    bool was_acquiring = false;
    bool searched = false;                             ///< the colour search ran this frame
    double mean_eps = 0.0;                             ///< mean eps of the interior samples
    Eigen::Vector2d motion = Eigen::Vector2d::Zero();  ///< predicted centroid motion, px
    int iterations = 0;
    std::vector<Eigen::Vector2d> refined;  ///< the sub-pixel contour
    ContourMoments m;
    LostReason reason = LostReason::None;
    std::size_t on_border = 0;  ///< control points on the image border
    Hsv interior;               ///< the matched interior colour
  };
  /// Shifts the contour by the last two tracked frames' motion (bounded by max_prediction_px); returns
  /// the unbounded motion (the identity gate's prediction; zero when not tracking).
  template <class Px>
  Eigen::Vector2d predictContour(const Px& px);
  /// Iterates, measures and checks the contour; the reason it is no good (None if it is).
  template <class Px>
  LostReason attempt(const Px& px, int max_iterations, Frame* f);
  /// From the predicted contour; false: restart from the search (collapsed, crossed itself, jumped).
  template <class Px>
  bool followTarget(const Px& px, Frame* f);
  /// The colour search and an attempt from what it found; false: nothing found (the target is lost).
  template <class Px>
  bool searchTarget(const Px& px, Frame* f);
  /// A good contour is the target, or a candidate not yet confirmed (confirm_frames).
  bool confirmed(const Frame& f);
  /// The target tracked: the result, its flags, the next frame's prediction, the colour model's drift.
  SnakeResult acceptTarget(Frame* f);
  template <class Px>
  bool initFromRoiPixels(const Px& px, const Roi& roi, std::string* error);
  template <class Px>
  bool coarseSearchPixels(const Px& px, const Roi& area, Roi* found) const;
  void startContour(const Roi& box);
  template <class Px>
  int iterate(const Px& px, int max_iterations);
  void respace();
  template <class Px>
  double sampleEps(const Px& px, double x, double y) const;
  /// Fraction of interior samples that match the colour; *mean_eps gets their mean eps.
  template <class Px>
  double interiorMatch(const Px& px, double* mean_eps, Hsv* matched_mean = nullptr) const;
  bool selfIntersects() const;
  /// The contour moved, along each control point's normal, onto the 50 % transition between the
  /// colour inside and outside (sub-pixel; the snake's own state is left as it is).
  template <class Px>
  std::vector<Eigen::Vector2d> refinedContour(const Px& px) const;
  SnakeResult lostResult(LostReason reason) const;
  /// Searches the colour near the last target (its box grown by the reacquire radius; and, when
  /// `whole_image`, everywhere after that) and
  /// starts the contour on the blob found; false if none.
  template <class Px>
  bool reacquire(const Px& px, bool whole_image);
  /// How far from the last good centroid a candidate is the last target again, px: reacquire_radius_px
  /// plus reacquire_radius_growth_px per frame lost.
  double reacquireRadiusPx() const;
  /// The candidate `m` is the last known target again: its area within reacquire_area_ratio and its
  /// centroid within the reacquire radius (grown by the frames lost) of the last good ones.
  bool matchesLastTarget(const ContourMoments& m) const;
  /// `m` can be the same blob as `previous` one frame later (area change and centroid jump beyond
  /// `predicted_motion` within max_area_change / max_centroid_jump_px).
  bool sameBlob(const ContourMoments& previous, const ContourMoments& m, const Eigen::Vector2d& predicted_motion) const;

  SnakeParams params_;
  ColourModel model_;
  std::vector<Eigen::Vector2d> contour_;
  std::vector<Eigen::Vector2d> scratch_;
  std::vector<double> steps_;   // per-point pressure step, px (halved when the pressure reverses)
  std::vector<int> last_sign_;  // per-point sign of the last pressure
  std::vector<double> scratch_steps_;
  std::vector<int> scratch_signs_;
  bool tracking_ = false;     // the contour is on the confirmed target
  bool acquiring_ = false;    // the contour is on a candidate being confirmed
  int confirm_count_ = 0;     // frames the candidate has been tracked
  ContourMoments candidate_;  // the candidate's moments in the last frame
  int frames_lost_ = 0;       // frames since the last Tracking frame
  bool have_good_ = false;
  ContourMoments last_good_;
  Roi last_good_box_;
  double mean_area_ = 0.0;
  bool have_velocity_ = false;
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();  // centroid motion between the last two tracked frames, px
};

}  // namespace convoy_tracking
