// What the simulated camera sees: the target plate, obstacle boxes and a lab-like room
// (ROS-free: Eigen + std). All lengths in metres, colours sRGB 0..255.
//
// World frame: REP-103 (x, y on the ground, z up, the ground is z = 0).
//
// Plate frame P (origin at the centre of the inner plate): x_P is the plate's normal pointing AWAY
// from its coloured face (for the leader's plate: the leader's forward axis, so the coloured face
// looks backwards at the follower), y_P along the plate's width (the leader's left), z_P up.
// The coloured face is the plane x_P = 0 seen from x_P < 0. The inner plate spans
// |y_P| <= width/2, |z_P| <= height/2; the border extends `border` further on every side.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace convoy_sim
{
struct Rgb
{
  float r = 0.f;
  float g = 0.f;
  float b = 0.f;
};

struct PlateSpec
{
  double width_m = 0.09;                   ///< inner plate, horizontal side (along y_P)
  double height_m = 0.06;                  ///< inner plate, vertical side L (along z_P); gamma / f = 50.067 / 835.235
  double border_m = 0.015;                 ///< border of a distinct hue around the inner plate (0: no border)
  Rgb colour{ 230.f, 40.f, 140.f };        ///< target colour
  Rgb border_colour{ 30.f, 170.f, 60.f };  ///< border colour
  Rgb back_colour{ 70.f, 70.f, 75.f };     ///< what the plate's back (x_P > 0 side) looks like
  /// Gloss of the coloured face (glare, docs/sensing.md): the lamp's specular reflection adds
  /// gloss_strength * (gloss_distance_m / r)^2 * max(0, n.h)^gloss_exponent grey levels to every
  /// channel (Blinn-Phong; n the face's normal, h the half vector of the directions to the lamp and
  /// to the camera; r the lamp's distance from the plate's centre: a point lamp's irradiance). 0: matte.
  double gloss_strength = 0.0;    ///< grey levels at the highlight's peak with the lamp gloss_distance_m away, >= 0
  double gloss_exponent = 20.0;   ///< Blinn-Phong exponent (larger: a smaller, sharper highlight), >= 1
  double gloss_distance_m = 2.5;  ///< the lamp distance at which the peak is gloss_strength, m, > 0
  /// Throws std::invalid_argument naming the field, its value and the allowed range.
  void validate() const;
};

/// A box standing on the ground; (x, y) its centre in the world, yaw about z. Opaque, occludes.
struct BoxObstacle
{
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  double size_x = 1.0;
  double size_y = 1.0;
  double height = 1.0;
  double z_min = 0.0;                ///< bottom of the box (0: standing on the ground)
  Rgb colour{ 176.f, 132.f, 84.f };  ///< cardboard brown
  void validate() const;
};

/// A coloured rectangle painted on one wall of the room (a poster / distractor patch).
struct WallPatch
{
  int wall = 0;     ///< 0: x = max_x, 1: y = max_y, 2: x = min_x, 3: y = min_y
  double s0 = 0.0;  ///< along the wall (world y for walls 0/2, world x for walls 1/3), m
  double s1 = 1.0;
  double z0 = 0.2;  ///< height range, m
  double z1 = 1.0;
  Rgb colour{ 200.f, 60.f, 200.f };
  bool stripes = false;  ///< horizontal stripes of a darker shade (texture inside the patch)
};

/// The room around the scene: a tiled floor, painted walls with skirting and seams, a ceiling.
struct Backdrop
{
  /// false: every background pixel is `plain_colour` (the simplest test background).
  bool textured = true;
  Rgb plain_colour{ 128.f, 128.f, 128.f };
  double min_x = -6.0;  ///< room walls in the world frame, m
  double max_x = 12.0;
  double min_y = -8.0;
  double max_y = 10.0;
  double wall_height = 3.0;        ///< m
  double tile_m = 0.6;             ///< floor tile size, m
  std::vector<WallPatch> patches;  ///< distractors (see makeDistractors)
  void validate() const;
};

struct Scene
{
  PlateSpec plate;
  std::vector<BoxObstacle> obstacles;  ///< static obstacles
  Backdrop backdrop;
  std::uint64_t noise_seed = 1;  ///< sensor noise: the noise of frame k depends only on (seed, k)
  /// The lamp whose reflection is the plates' glare (a point light in the world, m); used only when
  /// plate.gloss_strength > 0.
  Eigen::Vector3d lamp{ 0.75, 0.0, 2.5 };
  void validate() const;
};

/// Distractor patches for the room's walls, deterministic in `seed`: `count` patches, cycling
/// through colours in the target's hue family but not its hue (target hue +-25..40 deg, same
/// saturation/value class) and unrelated colours (blue, yellow, orange, cyan, the border's hue
/// shifted). Placed at heights the camera sees (0.1 .. 1.6 m).
std::vector<WallPatch> makeDistractors(const Backdrop& room, const Rgb& target_colour, int count, std::uint64_t seed);

/// Hue of an sRGB colour in degrees [0, 360) (HSV hexcone), for tests and distractor design.
double hueDeg(const Rgb& c);

}  // namespace convoy_sim
