#include "eval_common.h"

#include <cmath>

namespace convoy_tracking_eval
{
convoy_sim::PinholeCamera camera(int width, int height)
{
  convoy_sim::PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = c.fy = 835.235;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  return c;
}

ColourModel targetColourModel(const SnakeParams& p)
{
  Hsv sigma;
  sigma.h = 3.0;
  sigma.s = 0.05;
  sigma.v = 0.05;
  ColourModel m = makeColourModel(rgbToHsv(230, 40, 140), sigma, p.mode, p.gains, p.sigma_floor);
  m.min_saturation = p.min_saturation;
  return m;
}

ContourMoments truthMoments(const convoy_sim::PlateGroundTruth& gt)
{
  std::vector<Eigen::Vector2d> poly(gt.inner_corners_px.begin(), gt.inner_corners_px.end());
  return computeMoments(poly);
}

Errors compare(const ContourMoments& m, const ContourMoments& t)
{
  Errors e;
  e.centroid_px = std::hypot(m.xc - t.xc, m.yc - t.yc);
  e.area_rel = std::fabs(m.m00 - t.m00) / t.m00;
  double dphi = std::fabs(m.phi - t.phi);
  if (dphi > M_PI / 2)
    dphi = M_PI - dphi;  // Phi is an axis angle (mod pi)
  e.phi_deg = dphi * 180.0 / M_PI;
  e.l_rel = std::fabs(m.l - t.l) / t.l;
  e.h_rel = std::fabs(m.h - t.h) / t.h;
  return e;
}

DepthStudy::DepthStudy(double distance_m, double noise_std) : d_(distance_m), noise_(noise_std)
{
  convoy_sim::PlateShot shot;
  shot.camera = camera(640, 480);
  shot.T_camera_plate = convoy_sim::plateFacingCamera(d_);
  ContourMoments s, t;
  if (measure(shot, &s, &t))
  {
    gains_.minor = d_ * 2.0 * s.h;  // Eq 3.15 with b = the vertical side
    gains_.major = d_ * 2.0 * s.l;
  }
  gains_.an_minor = d_ * 2.0 * t.h;
  gains_.an_major = d_ * 2.0 * t.l;
}

bool DepthStudy::measure(const convoy_sim::PlateShot& shot_in, ContourMoments* snake_m, ContourMoments* truth_m)
{
  convoy_sim::PlateShot shot = shot_in;
  shot.noise_std = noise_;
  shot.frame_index = ++frame_;
  convoy_sim::PlateGroundTruth gt;
  const convoy_sim::RgbaImage img = convoy_sim::renderPlateShot(shot, &gt);
  *truth_m = truthMoments(gt);
  ImageView view;
  if (!view.set(img.data.data(), img.data.size(), img.width, img.height, img.step, "rgba8"))
    return false;
  SnakeParams p;
  Snake snake(p);
  snake.setColourModel(targetColourModel(p));  // acquired from scratch by the coarse colour search
  SnakeResult r;
  for (int i = 0; i < 4; ++i)
    r = snake.track(view);
  if (r.status != SnakeStatus::Tracking)
    return false;
  *snake_m = r.moments;
  return true;
}

DepthPoint DepthStudy::run(double yaw_deg, double pitch_deg, double roll_deg)
{
  const double k = M_PI / 180.0;
  DepthPoint pt;
  pt.yaw_deg = yaw_deg;
  pt.pitch_deg = pitch_deg;
  pt.roll_deg = roll_deg;
  convoy_sim::PlateShot shot;
  shot.camera = camera(640, 480);
  shot.T_camera_plate = convoy_sim::plateFacingCamera(d_, yaw_deg * k, pitch_deg * k, roll_deg * k);
  ContourMoments s, t;
  pt.tracked = measure(shot, &s, &t);
  auto err = [&](double gamma, double b) { return (gamma / b - d_) / d_; };
  const double sw = 45.0 * k;
  if (t.valid)
  {
    pt.an_err_major = err(gains_.an_major, 2 * t.l);
    pt.an_err_minor = err(gains_.an_minor, 2 * t.h);
    pt.an_err_switch = std::fabs(t.phi) < sw ? pt.an_err_minor : err(gains_.an_minor, 2 * t.l);
  }
  if (pt.tracked)
  {
    pt.phi_deg = s.phi / k;
    pt.err_major = err(gains_.major, 2 * s.l);
    pt.err_minor = err(gains_.minor, 2 * s.h);
    // Eq 3.17: the same gamma (calibrated on the vertical side) for both axes
    pt.err_switch = std::fabs(s.phi) < sw ? pt.err_minor : err(gains_.minor, 2 * s.l);
  }
  return pt;
}

}  // namespace convoy_tracking_eval
