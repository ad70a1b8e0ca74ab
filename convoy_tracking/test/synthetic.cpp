#include "synthetic.h"

#include "convoy_tracking/image_encode.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

namespace convoy_tracking_test
{
std::vector<Eigen::Vector2d> rectangle(const Eigen::Vector2d& c, double w, double h, double a)
{
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
  return { c - 0.5 * w * u - 0.5 * h * v, c + 0.5 * w * u - 0.5 * h * v, c + 0.5 * w * u + 0.5 * h * v,
           c - 0.5 * w * u + 0.5 * h * v };
}

namespace
{
bool inside(const std::vector<Eigen::Vector2d>& p, double x, double y)
{
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if (((p[i].y() > y) != (p[j].y() > y)) &&
        (x < (p[j].x() - p[i].x()) * (y - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x()))
      in = !in;
  return in;
}
}  // namespace

void fillPolygon(vpImage<vpRGBa>& img, const std::vector<Eigen::Vector2d>& poly, const Colour& fg)
{
  double minx = 1e9, maxx = -1e9, miny = 1e9, maxy = -1e9;
  for (const auto& p : poly)
  {
    minx = std::min(minx, p.x());
    maxx = std::max(maxx, p.x());
    miny = std::min(miny, p.y());
    maxy = std::max(maxy, p.y());
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(minx)) - 1);
  const int x1 = std::min(static_cast<int>(img.getWidth()) - 1, static_cast<int>(std::ceil(maxx)) + 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(miny)) - 1);
  const int y1 = std::min(static_cast<int>(img.getHeight()) - 1, static_cast<int>(std::ceil(maxy)) + 1);
  const int ss = 4;
  // convex polygons: a pixel whose centre is over 0.75 px inside every edge is fully covered, one
  // over 0.75 px outside any edge is not covered (only the edge pixels are supersampled)
  const double sa = [&] {
    double a = 0;
    for (size_t i = 0; i < poly.size(); ++i)
      a += poly[i].x() * poly[(i + 1) % poly.size()].y() - poly[(i + 1) % poly.size()].x() * poly[i].y();
    return a;
  }();
  bool convex = true;
  for (size_t i = 0; i < poly.size() && convex; ++i)
  {
    const Eigen::Vector2d e1 = poly[(i + 1) % poly.size()] - poly[i],
                          e2 = poly[(i + 2) % poly.size()] - poly[(i + 1) % poly.size()];
    convex = (e1.x() * e2.y() - e1.y() * e2.x()) * sa >= 0;
  }
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
    {
      if (convex)
      {
        double dmin = 1e9;
        for (size_t i = 0; i < poly.size(); ++i)
        {
          const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
          const double d = (e.x() * (y - poly[i].y()) - e.y() * (x - poly[i].x())) / e.norm() * (sa > 0 ? 1 : -1);
          dmin = std::min(dmin, d);
        }
        if (dmin < -0.75)
          continue;
        if (dmin > 0.75)
        {
          vpRGBa& c = img[y][x];
          c.R = static_cast<unsigned char>(fg[0]);
          c.G = static_cast<unsigned char>(fg[1]);
          c.B = static_cast<unsigned char>(fg[2]);
          continue;
        }
      }
      int hits = 0;
      // pixel (x, y) covers [x - 0.5, x + 0.5] x [y - 0.5, y + 0.5]
      for (int j = 0; j < ss; ++j)
        for (int i = 0; i < ss; ++i)
          hits += inside(poly, x - 0.5 + (i + 0.5) / ss, y - 0.5 + (j + 0.5) / ss) ? 1 : 0;
      if (hits == 0)
        continue;
      const double a = static_cast<double>(hits) / (ss * ss);
      vpRGBa& c = img[y][x];
      c.R = static_cast<unsigned char>(std::lround(a * fg[0] + (1 - a) * c.R));
      c.G = static_cast<unsigned char>(std::lround(a * fg[1] + (1 - a) * c.G));
      c.B = static_cast<unsigned char>(std::lround(a * fg[2] + (1 - a) * c.B));
    }
}

vpImage<vpRGBa> plainImage(unsigned w, unsigned h, const Colour& bg)
{
  vpImage<vpRGBa> img(h, w,
                      vpRGBa(static_cast<unsigned char>(bg[0]), static_cast<unsigned char>(bg[1]),
                             static_cast<unsigned char>(bg[2]), 255));
  return img;
}

void applyGainNoise(vpImage<vpRGBa>& img, double gain, double noise_std, unsigned seed)
{
  // a table of N(0, 1) samples (fixed seed) read at pseudo-random offsets: fast and reproducible
  static const std::vector<double> table = [] {
    std::mt19937 rng(12345);
    std::normal_distribution<double> n(0.0, 1.0);
    std::vector<double> t(1 << 16);
    for (auto& v : t)
      v = n(rng);
    return t;
  }();
  std::uint32_t state = seed * 2654435761u + 1u;
  auto next = [&]() {
    state = state * 1664525u + 1013904223u;
    return table[state >> 16];
  };
  auto f = [&](unsigned char v) {
    const double x = v * gain + (noise_std > 0 ? noise_std * next() : 0.0);
    return static_cast<unsigned char>(std::min(255.0, std::max(0.0, std::round(x))));
  };
  for (unsigned i = 0; i < img.getSize(); ++i)
  {
    vpRGBa& c = img.bitmap[i];
    c.R = f(c.R);
    c.G = f(c.G);
    c.B = f(c.B);
  }
}

vpImage<vpRGBa> targetImage(unsigned w, unsigned h, const Eigen::Vector2d& c, double pw, double ph, double angle,
                            double border, double gain, double noise, unsigned seed)
{
  vpImage<vpRGBa> img = plainImage(w, h, kGrey);
  if (border > 0)
    fillPolygon(img, rectangle(c, pw + 2 * border, ph + 2 * border, angle), kGreen);
  fillPolygon(img, rectangle(c, pw, ph, angle), kPink);
  if (gain != 1.0 || noise > 0)
    applyGainNoise(img, gain, noise, seed);
  return img;
}

std::vector<std::uint8_t> encodeAs(const vpImage<vpRGBa>& img, const std::string& e, std::size_t padding,
                                   std::size_t* step)
{
  return convoy_tracking::encodeRgba8(reinterpret_cast<const std::uint8_t*>(img.bitmap), img.getWidth(),
                                      img.getHeight(), img.getWidth() * 4, e, padding, step);
}

}  // namespace convoy_tracking_test
