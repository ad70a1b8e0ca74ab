#include "convoy_tracking/snake.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "convoy_tracking/pixel_access.h"

namespace convoy_tracking
{
const char* statusName(SnakeStatus s)
{
  switch (s)
  {
    case SnakeStatus::Idle:
      return "idle";
    case SnakeStatus::Tracking:
      return "tracking";
    case SnakeStatus::Lost:
      return "lost";
    case SnakeStatus::Acquiring:
      return "acquiring";
  }
  return "?";
}

const char* reasonName(LostReason r)
{
  switch (r)
  {
    case LostReason::None:
      return "none";
    case LostReason::AreaCollapse:
      return "area collapse";
    case LostReason::ColourMismatch:
      return "colour mismatch";
    case LostReason::LeftImage:
      return "left image";
    case LostReason::SelfIntersection:
      return "self-intersection";
    case LostReason::BadImage:
      return "bad image";
    case LostReason::NoModel:
      return "no colour model";
    case LostReason::Identity:
      return "identity (the contour jumped)";
    case LostReason::Unconfirmed:
      return "unconfirmed candidate";
  }
  return "?";
}

namespace
{
/// Bilinear RGB sample at (x, y) (pixel centres at integers), clamped to the image; reads the four
/// neighbouring pixels through the layout's reader.
template <class Px>
inline void sampleRgb(const Px& img, double x, double y, double* rgb)
{
  const int w = img.width(), h = img.height();
  x = std::min(std::max(x, 0.0), w - 1.0);
  y = std::min(std::max(y, 0.0), h - 1.0);
  const int x0 = std::min(static_cast<int>(x), w - 2 < 0 ? 0 : w - 2);
  const int y0 = std::min(static_cast<int>(y), h - 2 < 0 ? 0 : h - 2);
  const int x1 = std::min(x0 + 1, w - 1), y1 = std::min(y0 + 1, h - 1);
  const double fx = x - x0, fy = y - y0;
  double a[3], b[3], c[3], d[3];
  img.rgb(x0, y0, a);
  img.rgb(x1, y0, b);
  img.rgb(x0, y1, c);
  img.rgb(x1, y1, d);
  const double wa = (1 - fx) * (1 - fy), wb = fx * (1 - fy), wc = (1 - fx) * fy, wd = fx * fy;
  for (int k = 0; k < 3; ++k)
    rgb[k] = wa * a[k] + wb * b[k] + wc * c[k] + wd * d[k];
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d)
{
  // bounding-box rejection first (almost every pair of a contour's segments is far apart)
  if (std::max(a.x(), b.x()) < std::min(c.x(), d.x()) || std::max(c.x(), d.x()) < std::min(a.x(), b.x()) ||
      std::max(a.y(), b.y()) < std::min(c.y(), d.y()) || std::max(c.y(), d.y()) < std::min(a.y(), b.y()))
    return false;
  auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  return ((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0;
}
}  // namespace

Snake::Snake(const SnakeParams& params)
{
  setParams(params);
}

void Snake::setParams(const SnakeParams& params)
{
  params_ = params;
  if (model_.valid)
  {
    model_.mode = params.mode;
    model_.gains = params.gains;
    model_.min_saturation = params.min_saturation;
  }
}

void Snake::setColourModel(const ColourModel& model)
{
  model_ = model;
  tracking_ = false;
  have_good_ = false;
  contour_.clear();
}

bool Snake::initFromRoi(const ImageView& image, const Roi& roi, std::string* error)
{
  if (!image.valid())
  {
    if (error)
      *error = image.error().empty() ? "empty image" : image.error();
    return false;
  }
  return pixels::visit(image, [&](const auto& px) { return initFromRoiPixels(px, roi, error); });
}

bool Snake::initFromRoi(const vpImage<vpRGBa>& image, const Roi& roi, std::string* error)
{
  return initFromRoiPixels(pixels::VispRgba<false>{ &image }, roi, error);
}

template <class Px>
bool Snake::initFromRoiPixels(const Px& image, const Roi& roi, std::string* error)
{
  ColourModel m;
  m.min_saturation = params_.min_saturation;
  // the ROI is checked (inside the image) before any arithmetic on it: x + w / 10 of a ROI at
  // x = INT_MAX overflowed (found by fuzz_snake)
  if (!learnColourModelFrom(image, roi, params_.mode, params_.gains, params_.sigma_floor, &m, error))
    return false;
  // learn from the ROI shrunk a little, so a hand-drawn box that grazes the background still works
  Roi inner = roi;
  const int sx = roi.w >= 10 ? roi.w / 10 : 0, sy = roi.h >= 10 ? roi.h / 10 : 0;
  inner.x += sx;
  inner.y += sy;
  inner.w -= 2 * sx;
  inner.h -= 2 * sy;
  learnColourModelFrom(image, inner, params_.mode, params_.gains, params_.sigma_floor, &m, error);
  model_ = m;
  Roi start = roi;
  const int shrink = std::min(2, std::min(roi.w, roi.h) / 4);
  start.x += shrink;
  start.y += shrink;
  start.w -= 2 * shrink;
  start.h -= 2 * shrink;
  startContour(start);
  tracking_ = true;
  have_good_ = false;
  mean_area_ = 0.0;
  return true;
}

void Snake::startContour(const Roi& box)
{
  contour_.clear();
  const double x0 = box.x, y0 = box.y, x1 = box.x + std::max(1, box.w) - 1.0, y1 = box.y + std::max(1, box.h) - 1.0;
  // screen counter-clockwise: down the left side, along the bottom, up the right, along the top
  const Eigen::Vector2d corners[4] = { { x0, y0 }, { x0, y1 }, { x1, y1 }, { x1, y0 } };
  const double perimeter = 2.0 * ((x1 - x0) + (y1 - y0));
  const double spacing = std::max(0.5, std::min(params_.spacing_px, perimeter / std::max(4, params_.min_points)));
  for (int k = 0; k < 4; ++k)
  {
    const Eigen::Vector2d& a = corners[k];
    const Eigen::Vector2d& b = corners[(k + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int i = 0; i < n; ++i)
      contour_.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  steps_.assign(contour_.size(), params_.pressure_step_px);
  last_sign_.assign(contour_.size(), 0);
}

template <class Px>
double Snake::sampleEps(const Px& image, double x, double y) const
{
  double rgb[3];
  sampleRgb(image, x, y, rgb);
  return model_.eps(rgb[0], rgb[1], rgb[2]);
}

void Snake::respace()
{
  const size_t n = contour_.size();
  if (n < 3)
    return;
  double perimeter = 0.0;
  for (size_t i = 0; i < n; ++i)
    perimeter += (contour_[(i + 1) % n] - contour_[i]).norm();
  double spacing = std::max(params_.spacing_px, perimeter / params_.max_points);
  spacing = std::min(spacing, perimeter / params_.min_points);
  spacing = std::max(spacing, 0.25);
  scratch_.clear();
  std::vector<double>& steps = scratch_steps_;  // member buffers: no allocation per iteration
  std::vector<int>& signs = scratch_signs_;
  steps.clear();
  signs.clear();
  for (size_t i = 0; i < n; ++i)
  {
    const Eigen::Vector2d& p = contour_[i];
    if (!scratch_.empty())
    {
      const double d = (p - scratch_.back()).norm();
      // delete: too close to the previous kept point (never drop below min_points)
      if (d < 0.5 * spacing && n - (i - scratch_.size()) > static_cast<size_t>(params_.min_points))
        continue;
    }
    scratch_.push_back(p);
    steps.push_back(steps_[i]);
    signs.push_back(last_sign_[i]);
    const Eigen::Vector2d& q = contour_[(i + 1) % n];
    const double d = (q - p).norm();
    if (d > 1.6 * spacing && scratch_.size() + (n - i) < static_cast<size_t>(params_.max_points))
    {
      const int extra = static_cast<int>(std::floor(d / spacing)) - 1;
      for (int k = 1; k <= std::max(1, extra); ++k)
      {
        scratch_.push_back(p + (q - p) * (static_cast<double>(k) / (std::max(1, extra) + 1)));
        steps.push_back(params_.pressure_step_px);
        signs.push_back(0);
      }
    }
  }
  // the closing segment: last kept point too close to the first
  while (scratch_.size() > static_cast<size_t>(params_.min_points) &&
         (scratch_.back() - scratch_.front()).norm() < 0.5 * spacing)
  {
    scratch_.pop_back();
    steps.pop_back();
    signs.pop_back();
  }
  contour_.swap(scratch_);
  steps_.swap(steps);
  last_sign_.swap(signs);
}

template <class Px>
int Snake::iterate(const Px& image, int max_iterations)
{
  const double w = image.width() - 1.0, h = image.height() - 1.0;
  int it = 0;
  for (; it < max_iterations; ++it)
  {
    const size_t n = contour_.size();
    if (n < 5)
      break;
    const double orient = signedArea(contour_) < 0 ? 1.0 : -1.0;  // maps tangent to outward normal
    scratch_.resize(n);
    double sum_move2 = 0.0;
    for (size_t i = 0; i < n; ++i)
    {
      const Eigen::Vector2d& pm2 = contour_[(i + n - 2) % n];
      const Eigen::Vector2d& pm1 = contour_[(i + n - 1) % n];
      const Eigen::Vector2d& p = contour_[i];
      const Eigen::Vector2d& pp1 = contour_[(i + 1) % n];
      const Eigen::Vector2d& pp2 = contour_[(i + 2) % n];
      Eigen::Vector2d t = pp1 - pm1;
      const double tn = t.norm();
      if (tn < 1e-9)
      {
        scratch_[i] = p;
        continue;
      }
      t /= tn;
      const Eigen::Vector2d nrm(-orient * t.y(), orient * t.x());  // outward
      // statistical pressure (Eq 3.3): inflate where the local colour matches (eps < 1), deflate elsewhere
      const double e = sampleEps(image, p.x(), p.y());
      const double drive = std::max(-1.0, std::min(1.0, 1.0 - e));
      const int sign = drive > 0 ? 1 : -1;
      // per-point step, halved whenever the pressure reverses (the point straddles the edge)
      if (last_sign_[i] != 0 && sign != last_sign_[i])
        steps_[i] *= 0.5;
      else
        steps_[i] = std::min(params_.pressure_step_px, steps_[i] * 1.3);
      last_sign_[i] = sign;
      const double press = steps_[i] * (std::fabs(drive) > 0.2 ? sign : drive / 0.2);
      // internal term (Perrin & Smith): pull towards the position where the fourth difference of
      // the contour vanishes, i.e. the third derivative is constant along it; normal part only
      // (the tangential part is what the insert/delete re-spacing handles).
      const Eigen::Vector2d pred = (4.0 * (pm1 + pp1) - (pm2 + pp2)) / 6.0;
      const double inner = params_.internal_weight * (pred - p).dot(nrm);
      Eigen::Vector2d q = p + (press + inner) * nrm;
      q.x() = std::min(std::max(q.x(), 0.0), w);
      q.y() = std::min(std::max(q.y(), 0.0), h);
      sum_move2 += (q - p).squaredNorm();
      scratch_[i] = q;
    }
    contour_.swap(scratch_);
    respace();
    if (std::sqrt(sum_move2 / n) < params_.converge_px)
    {
      ++it;
      break;
    }
  }
  return it;
}

template <class Px>
double Snake::interiorMatch(const Px& image, double* mean_eps, Hsv* matched_mean) const
{
  double ms = 0.0, mv = 0.0;
  const size_t n = contour_.size();
  if (n < 3)
  {
    *mean_eps = 1e9;
    return 0.0;
  }
  const ContourMoments m = computeMoments(contour_);
  const double depth = std::max(1.0, std::min(6.0, 0.35 * m.h));
  const double orient = signedArea(contour_) < 0 ? 1.0 : -1.0;
  const size_t stride = std::max<size_t>(1, n / 48);
  int matched = 0, total = 0;
  double sum = 0.0;
  for (size_t i = 0; i < n; i += stride)
  {
    Eigen::Vector2d t = contour_[(i + 1) % n] - contour_[(i + n - 1) % n];
    if (t.norm() < 1e-9)
      continue;
    t.normalize();
    const Eigen::Vector2d nrm(-orient * t.y(), orient * t.x());
    const Eigen::Vector2d s = contour_[i] - depth * nrm;
    double rgb[3];
    sampleRgb(image, s.x(), s.y(), rgb);
    const Hsv c = rgbToHsv(rgb[0], rgb[1], rgb[2]);
    const double e = model_.eps(c);
    sum += std::min(e, 10.0);
    if (e < 1.0)
    {
      ++matched;
      ms += c.s;
      mv += c.v;
    }
    ++total;
  }
  if (matched_mean && matched > 0)
  {
    matched_mean->s = ms / matched;
    matched_mean->v = mv / matched;
  }
  // and the centroid
  const double e = sampleEps(image, m.xc, m.yc);
  sum += std::min(e, 10.0);
  matched += e < 1.0 ? 1 : 0;
  ++total;
  *mean_eps = sum / total;
  return static_cast<double>(matched) / total;
}

template <class Px>
std::vector<Eigen::Vector2d> Snake::refinedContour(const Px& image) const
{
  const size_t n = contour_.size();
  std::vector<Eigen::Vector2d> out(contour_);
  if (n < 5 || params_.refine_range_px <= 0)
    return out;
  const double orient = signedArea(contour_) < 0 ? 1.0 : -1.0;
  const double range = params_.refine_range_px, dt = 0.5;
  const int steps = static_cast<int>(std::round(2 * range / dt));
  double prof[64];
  for (size_t i = 0; i < n; ++i)
  {
    Eigen::Vector2d t = contour_[(i + 1) % n] - contour_[(i + n - 1) % n];
    if (t.norm() < 1e-9)
      continue;
    t.normalize();
    const Eigen::Vector2d nrm(-orient * t.y(), orient * t.x());
    const Eigen::Vector2d& p = contour_[i];
    double cin[3], cout[3];
    const Eigen::Vector2d a = p - range * nrm, b = p + range * nrm;
    sampleRgb(image, a.x(), a.y(), cin);
    sampleRgb(image, b.x(), b.y(), cout);
    const double d[3] = { cin[0] - cout[0], cin[1] - cout[1], cin[2] - cout[2] };
    const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    if (dd < 400.0 || model_.eps(cin[0], cin[1], cin[2]) >= 1.0)
      continue;  // no clear target-to-background step along this normal
    for (int k = 0; k <= steps && k < 64; ++k)
    {
      const Eigen::Vector2d q = p + (-range + k * dt) * nrm;
      double c[3];
      sampleRgb(image, q.x(), q.y(), c);
      prof[k] = ((c[0] - cout[0]) * d[0] + (c[1] - cout[1]) * d[1] + (c[2] - cout[2]) * d[2]) / dd;
    }
    // the 50 % transition nearest the snake's own position
    double best = 1e9;
    for (int k = 0; k < steps && k < 63; ++k)
      if (prof[k] >= 0.5 && prof[k + 1] < 0.5)
      {
        const double tk = -range + (k + (prof[k] - 0.5) / (prof[k] - prof[k + 1])) * dt;
        if (std::fabs(tk) < std::fabs(best))
          best = tk;
      }
    if (std::fabs(best) <= range)
      out[i] = p + best * nrm;
  }
  return out;
}

bool Snake::selfIntersects() const
{
  const size_t n = contour_.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j)
    {
      if (i == 0 && j == n - 1)
        continue;
      if (segmentsCross(contour_[i], contour_[(i + 1) % n], contour_[j], contour_[(j + 1) % n]))
        return true;
    }
  return false;
}

bool Snake::coarseSearch(const ImageView& image, const Roi& area, Roi* found) const
{
  if (!image.valid())
    return false;
  return pixels::visit(image, [&](const auto& px) { return coarseSearchPixels(px, area, found); });
}

bool Snake::coarseSearch(const vpImage<vpRGBa>& image, const Roi& area, Roi* found) const
{
  return coarseSearchPixels(pixels::VispRgba<false>{ &image }, area, found);
}

template <class Px>
bool Snake::coarseSearchPixels(const Px& image, const Roi& area, Roi* found) const
{
  if (!model_.valid || image.width() == 0 || image.height() == 0)
    return false;
  Roi a = area;
  if (a.w <= 0 || a.h <= 0)
    a = Roi{ 0, 0, image.width(), image.height() };
  a.x = std::max(0, a.x);
  a.y = std::max(0, a.y);
  a.w = std::min(a.w, image.width() - a.x);
  a.h = std::min(a.h, image.height() - a.y);
  if (a.w <= 0 || a.h <= 0)
    return false;
  const int step = params_.search_step_px;
  const int gw = (a.w + step - 1) / step, gh = (a.h + step - 1) / step;
  const int off = step / 2;
  std::vector<std::uint8_t> match(static_cast<size_t>(gw) * gh, 0);
  for (int gy = 0; gy < gh; ++gy)
    for (int gx = 0; gx < gw; ++gx)
    {
      const int x = std::min(a.x + gx * step + off, a.x + a.w - 1), y = std::min(a.y + gy * step + off, a.y + a.h - 1);
      double c[3];
      image.rgb(x, y, c);
      match[gy * gw + gx] = model_.eps(c[0], c[1], c[2]) < 1.0 ? 1 : 0;
    }
  // largest 4-connected blob
  std::vector<int> label(match.size(), 0);
  int best_count = 0;
  Roi best;
  std::deque<int> queue;
  int next = 0;
  for (size_t s = 0; s < match.size(); ++s)
  {
    if (!match[s] || label[s])
      continue;
    ++next;
    label[s] = next;
    queue.push_back(static_cast<int>(s));
    int count = 0, minx = gw, maxx = -1, miny = gh, maxy = -1;
    while (!queue.empty())
    {
      const int c = queue.front();
      queue.pop_front();
      ++count;
      const int cx = c % gw, cy = c / gw;
      minx = std::min(minx, cx);
      maxx = std::max(maxx, cx);
      miny = std::min(miny, cy);
      maxy = std::max(maxy, cy);
      const int nb[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
      for (const auto& d : nb)
      {
        const int nx = cx + d[0], ny = cy + d[1];
        if (nx < 0 || ny < 0 || nx >= gw || ny >= gh)
          continue;
        const int k = ny * gw + nx;
        if (match[k] && !label[k])
        {
          label[k] = next;
          queue.push_back(k);
        }
      }
    }
    if (count > best_count)
    {
      // the box of the blob's sample points, which the last row / column clamps to the area
      // (it used to reach past the image by up to a step: fuzz_snake)
      best_count = count;
      best.x = std::min(a.x + minx * step + off, a.x + a.w - 1);
      best.y = std::min(a.y + miny * step + off, a.y + a.h - 1);
      best.w = std::min(a.x + maxx * step + off, a.x + a.w - 1) - best.x + 1;
      best.h = std::min(a.y + maxy * step + off, a.y + a.h - 1) - best.y + 1;
    }
  }
  if (best_count < params_.min_search_cells)
    return false;
  *found = best;
  return true;
}

template <class Px>
bool Snake::reacquire(const Px& image, bool whole_image)
{
  Roi box;
  bool ok = false;
  if (have_good_)
  {
    // near the last target: as far as matchesLastTarget accepts a candidate (the reacquire radius)
    // and at least half the box's size around it. A margin of half the box alone is a few pixels for
    // a plate seen edge-on (9 px wide at 80 deg yaw), less than a shaking camera moves it in a frame:
    // the frame was lost although the plate was within the radius (docs/sensing.md)
    const int radius = static_cast<int>(std::ceil(reacquireRadiusPx()));
    Roi near = last_good_box_;
    const int mx = std::max(near.w / 2, radius), my = std::max(near.h / 2, radius);
    near.x -= mx;
    near.y -= my;
    near.w += 2 * mx;
    near.h += 2 * my;
    ok = coarseSearchPixels(image, near, &box);
  }
  if (!ok && (whole_image || !have_good_))
    ok = coarseSearchPixels(image, Roi(), &box);
  if (!ok)
    return false;
  startContour(box);
  return true;
}

bool Snake::matchesLastTarget(const ContourMoments& m) const
{
  if (!have_good_ || !m.valid || !last_good_.valid || last_good_.m00 <= 0.0)
    return false;
  const double ratio = m.m00 / last_good_.m00;
  return ratio <= params_.reacquire_area_ratio && ratio >= 1.0 / params_.reacquire_area_ratio &&
         std::hypot(m.xc - last_good_.xc, m.yc - last_good_.yc) <= reacquireRadiusPx();
}

double Snake::reacquireRadiusPx() const
{
  return params_.reacquire_radius_px + params_.reacquire_radius_growth_px * frames_lost_;
}

bool Snake::sameBlob(const ContourMoments& previous, const ContourMoments& m, const Eigen::Vector2d& motion) const
{
  if (!previous.valid || !m.valid || previous.m00 <= 0.0)
    return true;  // nothing to compare with
  const double ratio = m.m00 / previous.m00;
  const double grow = 1.0 + params_.max_area_change;
  const double jump = std::hypot(m.xc - previous.xc - motion.x(), m.yc - previous.yc - motion.y());
  return ratio <= grow && ratio >= 1.0 / grow && jump <= params_.max_centroid_jump_px;
}

SnakeResult Snake::lostResult(LostReason reason) const
{
  // (the caller clears tracking_; the velocity is only used while tracking)
  SnakeResult r;
  r.status = SnakeStatus::Lost;
  r.reason = reason;
  r.contour = contour_;
  r.moments = last_good_;
  return r;
}

SnakeResult Snake::reportBadImage()
{
  tracking_ = false;
  return lostResult(LostReason::BadImage);
}

SnakeResult Snake::track(const ImageView& image)
{
  if (!image.valid())
    return reportBadImage();
  return pixels::visit(image, [&](const auto& px) { return trackPixels(px); });
}

SnakeResult Snake::track(const vpImage<vpRGBa>& image)
{
  return trackPixels(pixels::VispRgba<false>{ &image });
}

template <class Px>
SnakeResult Snake::trackPixels(const Px& image)
{
  // one frame in named steps: predict the contour, follow the target from there, search for it
  // where following failed, then a candidate is confirmed or the target accepted
  const auto t0 = std::chrono::steady_clock::now();
  auto finish = [&](SnakeResult r) {
    r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  if (!model_.valid)
  {
    SnakeResult r;
    r.status = SnakeStatus::Idle;
    r.reason = LostReason::NoModel;
    return finish(r);
  }
  if (image.width() < 2 || image.height() < 2)
    return finish(reportBadImage());

  Frame f;
  f.match_needed = 1.0 - params_.max_colour_mismatch;
  f.was_tracking = tracking_;
  f.was_acquiring = acquiring_;
  f.interior = model_.mean;
  // a new frame: every control point may move at the full step again
  std::fill(steps_.begin(), steps_.end(), params_.pressure_step_px);
  std::fill(last_sign_.begin(), last_sign_.end(), 0);
  f.motion = predictContour(image);
  bool on_target = tracking_ || acquiring_;  // the contour starts on the target or on a candidate
  if (on_target && interiorMatch(image, &f.mean_eps) < f.match_needed)
    on_target = false;  // the colour is no longer under the contour: look for it again right away
  if (on_target)
    on_target = followTarget(image, &f);
  if (!on_target && !searchTarget(image, &f))
  {
    SnakeResult lost = lostResult(f.reason);
    lost.iterations = f.iterations;
    return finish(lost);
  }
  if (f.reason != LostReason::None)
  {
    tracking_ = acquiring_ = false;
    if (have_good_)
      ++frames_lost_;
    SnakeResult lost = lostResult(f.reason);
    lost.iterations = f.iterations;
    lost.colour_match = f.mean_eps;
    return finish(lost);
  }
  if (!confirmed(f))
  {
    acquiring_ = true;
    tracking_ = false;
    candidate_ = f.m;
    ++frames_lost_;
    SnakeResult r;
    r.status = SnakeStatus::Acquiring;
    r.reason = LostReason::Unconfirmed;
    r.iterations = f.iterations;
    r.contour.swap(f.refined);
    r.moments = f.m;
    r.colour_match = f.mean_eps;
    return finish(r);
  }
  return finish(acceptTarget(&f));
}

template <class Px>
Eigen::Vector2d Snake::predictContour(const Px& image)
{
  // constant-velocity prediction of the contour from the last two tracked frames
  if (!(tracking_ && have_velocity_))
    return Eigen::Vector2d::Zero();
  Eigen::Vector2d v = velocity_;
  if (v.norm() > params_.max_prediction_px)
    v *= params_.max_prediction_px / v.norm();
  const double w = image.width() - 1.0, h = image.height() - 1.0;
  for (auto& p : contour_)
  {
    p += v;
    p.x() = std::min(std::max(p.x(), 0.0), w);
    p.y() = std::min(std::max(p.y(), 0.0), h);
  }
  return velocity_;
}

template <class Px>
LostReason Snake::attempt(const Px& image, int max_iterations, Frame* f)
{
  // iterate, measure and check; returns the reason the contour is no good (None if it is)
  const double w = image.width() - 1.0, h = image.height() - 1.0;
  f->iterations += iterate(image, max_iterations);
  f->refined = refinedContour(image);
  f->m = computeMoments(f->refined);
  if (!f->m.valid)
    f->m = computeMoments(contour_);
  f->on_border = 0;
  for (const auto& p : contour_)
    if (p.x() <= 0.5 || p.y() <= 0.5 || p.x() >= w - 0.5 || p.y() >= h - 0.5)
      ++f->on_border;
  if (!f->m.valid || f->m.m00 < params_.min_area_px2)
    return LostReason::AreaCollapse;
  if (selfIntersects())
    return LostReason::SelfIntersection;
  if (interiorMatch(image, &f->mean_eps, &f->interior) < f->match_needed)
    return LostReason::ColourMismatch;
  if (f->on_border > contour_.size() / 2)
    return LostReason::LeftImage;
  return LostReason::None;
}

template <class Px>
bool Snake::followTarget(const Px& image, Frame* f)
{
  f->reason = attempt(image, params_.max_iterations, f);
  // a contour that could not follow (it crossed itself or collapsed): restart it from the colour search
  if (f->reason == LostReason::SelfIntersection || f->reason == LostReason::AreaCollapse)
    return false;
  // identity: in one frame the target's area and position change only so much; a contour that
  // jumped (onto another plate, say) is not the target, whatever its colour
  if (f->reason == LostReason::None && !sameBlob(f->was_tracking ? last_good_ : candidate_, f->m, f->motion))
  {
    f->reason = LostReason::Identity;
    return false;
  }
  return true;
}

template <class Px>
bool Snake::searchTarget(const Px& image, Frame* f)
{
  // the search: near the last target on the frame the track fails; over the whole image only once
  // it has been declared lost (a confident track never jumps to another blob in the same frame)
  const bool whole_image = !f->was_tracking;
  if (!reacquire(image, whole_image))
  {
    const bool was_at_border = have_good_ && (last_good_box_.x <= 1 || last_good_box_.y <= 1 ||
                                              last_good_box_.x + last_good_box_.w >= image.width() - 2 ||
                                              last_good_box_.y + last_good_box_.h >= image.height() - 2);
    if (f->reason == LostReason::None)
      f->reason = was_at_border ? LostReason::LeftImage : LostReason::ColourMismatch;
    tracking_ = acquiring_ = false;
    if (have_good_)
      ++frames_lost_;
    return false;
  }
  f->searched = true;
  std::fill(steps_.begin(), steps_.end(), params_.pressure_step_px);
  const LostReason why_lost = f->reason;
  f->reason = attempt(image, params_.reacquire_iterations, f);
  if (f->reason == LostReason::None && f->was_tracking && !matchesLastTarget(f->m))
    f->reason = why_lost != LostReason::None ? why_lost : LostReason::Identity;  // not the target: lost this frame
  return true;
}

bool Snake::confirmed(const Frame& f)
{
  // a good contour: the target, or a candidate that must still prove it is
  if (!have_good_ || f.was_tracking)
    return true;
  if (f.searched && matchesLastTarget(f.m))
    return true;  // the last known target again, where and as large as it was
  // a new candidate, or one followed from the last frame: confirmed after confirm_frames frames
  confirm_count_ = f.searched ? 1 : (f.was_acquiring ? confirm_count_ + 1 : 1);
  return confirm_count_ >= params_.confirm_frames;
}

SnakeResult Snake::acceptTarget(Frame* f)
{
  const ContourMoments& m = f->m;
  const bool reacquired = !f->was_tracking;
  tracking_ = true;
  acquiring_ = false;
  confirm_count_ = 0;
  frames_lost_ = 0;
  SnakeResult r;
  r.iterations = f->iterations;
  r.status = SnakeStatus::Tracking;
  r.reason = LostReason::None;
  r.contour.swap(f->refined);
  r.moments = m;
  r.colour_match = f->mean_eps;
  if (f->on_border > 0)
    r.flags |= kFlagTouchesBorder | kFlagPartial;
  const double rect = m.m00 / std::max(1e-9, 4.0 * m.l * m.h);
  if (rect < params_.partial_rectangularity ||
      (mean_area_ > 0 && f->was_tracking && m.m00 < (1.0 - params_.partial_area_drop) * mean_area_))
    r.flags |= kFlagPartial;
  if (reacquired && have_good_)
    r.flags |= kFlagReacquired;
  // velocity for the next frame's prediction (only between consecutive tracked frames)
  have_velocity_ = have_good_ && f->was_tracking && !f->searched;
  velocity_ = have_velocity_ ? Eigen::Vector2d(m.xc - last_good_.xc, m.yc - last_good_.yc) : Eigen::Vector2d::Zero();
  // follow slow lighting changes: the model's S and V means drift towards the matched interior
  // colour (never the hue: it names the target), only on clean frames
  if (params_.adapt_rate > 0 && !(r.flags & kFlagPartial) && f->mean_eps < 0.7)
  {
    model_.mean.s += params_.adapt_rate * (f->interior.s - model_.mean.s);
    model_.mean.v += params_.adapt_rate * (f->interior.v - model_.mean.v);
  }
  if (!(r.flags & kFlagPartial))
    mean_area_ = mean_area_ > 0 && f->was_tracking ? 0.8 * mean_area_ + 0.2 * m.m00 : m.m00;
  last_good_ = m;
  have_good_ = true;
  double minx = 1e9, miny = 1e9, maxx = -1e9, maxy = -1e9;
  for (const auto& p : contour_)
  {
    minx = std::min(minx, p.x());
    maxx = std::max(maxx, p.x());
    miny = std::min(miny, p.y());
    maxy = std::max(maxy, p.y());
  }
  last_good_box_ = Roi{ static_cast<int>(minx), static_cast<int>(miny), static_cast<int>(maxx - minx) + 1,
                        static_cast<int>(maxy - miny) + 1 };
  return r;
}

}  // namespace convoy_tracking
