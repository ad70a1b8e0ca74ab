#include <convoy_sim/render_scene.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace convoy_sim
{
namespace
{
void require(bool ok, const char* field, double value, const char* range)  // no string unless it fails
{
  if (!ok)
  {
    std::ostringstream os;
    os << field << ": must be " << range << ", got " << value;
    throw std::invalid_argument(os.str());
  }
}

void requireColour(const Rgb& c, const char* field)
{
  for (float v : { c.r, c.g, c.b })
    require(std::isfinite(v) && v >= 0.f && v <= 255.f, field, v, "a colour channel in [0, 255]");
}

std::uint64_t splitmix(std::uint64_t& s)
{
  std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
double uniform(std::uint64_t& s)
{
  return (splitmix(s) >> 11) * (1.0 / 9007199254740992.0);
}

Rgb fromHsv(double h_deg, double s, double v)
{
  h_deg = std::fmod(std::fmod(h_deg, 360.0) + 360.0, 360.0);
  const double c = v * s;
  const double x = c * (1.0 - std::fabs(std::fmod(h_deg / 60.0, 2.0) - 1.0));
  const double m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h_deg / 60.0))
  {
    case 0:
      r = c;
      g = x;
      break;
    case 1:
      r = x;
      g = c;
      break;
    case 2:
      g = c;
      b = x;
      break;
    case 3:
      g = x;
      b = c;
      break;
    case 4:
      r = x;
      b = c;
      break;
    default:
      r = c;
      b = x;
      break;
  }
  return { static_cast<float>(255.0 * (r + m)), static_cast<float>(255.0 * (g + m)),
           static_cast<float>(255.0 * (b + m)) };
}
}  // namespace

void PlateSpec::validate() const
{
  require(std::isfinite(width_m) && width_m > 0.0 && width_m <= 10.0, "target.width", width_m, "in (0, 10] m");
  require(std::isfinite(height_m) && height_m > 0.0 && height_m <= 10.0, "target.height", height_m, "in (0, 10] m");
  require(std::isfinite(border_m) && border_m >= 0.0 && border_m <= 10.0, "target.border", border_m, "in [0, 10] m");
  requireColour(colour, "target.colour");
  requireColour(border_colour, "target.border_colour");
  requireColour(back_colour, "target.back_colour");
  require(std::isfinite(gloss_strength) && gloss_strength >= 0.0 && gloss_strength <= 1000.0, "target.gloss_strength",
          gloss_strength, "in [0, 1000] grey levels");
  require(std::isfinite(gloss_exponent) && gloss_exponent >= 1.0 && gloss_exponent <= 10000.0, "target.gloss_exponent",
          gloss_exponent, "in [1, 10000]");
  require(std::isfinite(gloss_distance_m) && gloss_distance_m > 0.0 && gloss_distance_m <= 1000.0,
          "target.gloss_distance_m", gloss_distance_m, "in (0, 1000] m");
}

void BoxObstacle::validate() const
{
  require(std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw) && std::isfinite(z_min), "obstacle.x/y/yaw/z_min",
          std::isfinite(x) ? (std::isfinite(y) ? yaw : y) : x, "finite");
  require(std::isfinite(size_x) && size_x > 0.0, "obstacle.size_x", size_x, "> 0 m");
  require(std::isfinite(size_y) && size_y > 0.0, "obstacle.size_y", size_y, "> 0 m");
  require(std::isfinite(height) && height > 0.0, "obstacle.height", height, "> 0 m");
  requireColour(colour, "obstacle.colour");
}

void Backdrop::validate() const
{
  requireColour(plain_colour, "background.plain_colour");
  require(std::isfinite(min_x) && std::isfinite(max_x) && max_x > min_x, "background.max_x", max_x, "> min_x");
  require(std::isfinite(min_y) && std::isfinite(max_y) && max_y > min_y, "background.max_y", max_y, "> min_y");
  require(std::isfinite(wall_height) && wall_height > 0.0, "background.wall_height", wall_height, "> 0 m");
  require(std::isfinite(tile_m) && tile_m > 0.0, "background.tile_m", tile_m, "> 0 m");
  for (const auto& p : patches)
  {
    require(p.wall >= 0 && p.wall <= 3, "background.patch.wall", p.wall, "0..3");
    requireColour(p.colour, "background.patch.colour");
  }
}

void Scene::validate() const
{
  plate.validate();
  backdrop.validate();
  for (const auto& o : obstacles)
    o.validate();
  if (!lamp.allFinite())
    throw std::invalid_argument("lamp: must be finite");
}

double hueDeg(const Rgb& c)
{
  const double r = c.r, g = c.g, b = c.b;
  const double mx = std::max({ r, g, b }), mn = std::min({ r, g, b });
  const double d = mx - mn;
  if (d <= 0.0)
    return 0.0;
  double h;
  if (mx == r)
    h = 60.0 * std::fmod((g - b) / d, 6.0);
  else if (mx == g)
    h = 60.0 * ((b - r) / d + 2.0);
  else
    h = 60.0 * ((r - g) / d + 4.0);
  return h < 0.0 ? h + 360.0 : h;
}

std::vector<WallPatch> makeDistractors(const Backdrop& room, const Rgb& target_colour, int count, std::uint64_t seed)
{
  std::vector<WallPatch> out;
  if (count <= 0)
    return out;
  std::uint64_t s = seed * 0x2545F4914F6CDD1Dull + 12345u;
  const double th = hueDeg(target_colour);
  // Hue family of the target (same saturation/value class, hue 25..40 deg off) alternating with others.
  const double offsets_family[] = { +32.0, -28.0, +40.0, -38.0 };
  const double unrelated_hues[] = { 215.0, 52.0, 25.0, 185.0, 270.0, 100.0 };
  int n_family = 0, n_other = 0;
  for (int k = 0; k < count; ++k)
  {
    WallPatch p;
    // walls in turn; along each wall, stratified so the patches spread out
    p.wall = k % 4;
    const int per_wall = (count + 3) / 4, slot = k / 4;
    const double lo = (p.wall % 2 == 0) ? room.min_y : room.min_x;
    const double hi = (p.wall % 2 == 0) ? room.max_y : room.max_x;
    const double w = 0.4 + 1.0 * uniform(s);
    const double h = 0.3 + 0.7 * uniform(s);
    const double span = std::max(0.0, hi - lo - 0.6 - w);
    p.s0 = lo + 0.3 + span * (slot + uniform(s)) / per_wall;
    p.s1 = p.s0 + w;
    p.z0 = 0.15 + 0.6 * uniform(s);
    p.z1 = p.z0 + h;
    // alternate hue-family / unrelated, shifted each round of walls so every wall gets both
    if ((k + k / 4) % 2 == 0)
      p.colour = fromHsv(th + offsets_family[(n_family++) % 4], 0.7 + 0.15 * uniform(s), 0.75 + 0.2 * uniform(s));
    else
      p.colour = fromHsv(unrelated_hues[(n_other++) % 6], 0.6 + 0.3 * uniform(s), 0.6 + 0.3 * uniform(s));
    p.stripes = (k % 3 == 2);
    out.push_back(p);
  }
  return out;
}

}  // namespace convoy_sim
