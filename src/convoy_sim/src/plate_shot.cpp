#include <convoy_sim/plate_shot.h>
#include <convoy_sim/renderer.h>

#include <algorithm>

namespace convoy_sim
{
Eigen::Isometry3d plateFacingCamera(double distance_m, double yaw, double pitch, double roll, double right_m,
                                    double down_m)
{
  Eigen::Matrix3d R0;
  // columns: x_P -> optical +z (away from the camera), y_P -> optical -x (image left), z_P -> optical -y (up)
  R0 << 0, -1, 0,  //
      0, 0, -1,    //
      1, 0, 0;
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = R0 *
               (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  T.translation() = Eigen::Vector3d(right_m, down_m, distance_m);
  return T;
}

void plateShotScene(const PlateShot& shot, Scene* scene, FrameInput* frame)
{
  Scene s;
  s.plate = shot.plate;
  s.obstacles = shot.obstacles;
  s.noise_seed = shot.seed;
  s.backdrop.textured = shot.background != PlateShot::Background::Plain;
  // a small room whose far wall (x = 5 m) fills the view, so the distractors are in the picture
  s.backdrop.min_x = -2.0;
  s.backdrop.max_x = 5.0;
  s.backdrop.min_y = -4.0;
  s.backdrop.max_y = 4.0;
  if (shot.background == PlateShot::Background::Distractors)
  {
    s.backdrop.patches = makeDistractors(s.backdrop, shot.plate.colour, shot.distractors, shot.seed);
    const double half_view = 0.9 * s.backdrop.max_x * 0.5 * shot.camera.width / shot.camera.fx;
    for (auto& p : s.backdrop.patches)
    {
      // move every patch onto the far wall, spread over the visible span
      const double lo = (p.wall % 2 == 0) ? s.backdrop.min_y : s.backdrop.min_x;
      const double hi = (p.wall % 2 == 0) ? s.backdrop.max_y : s.backdrop.max_x;
      const double w = std::min(p.s1 - p.s0, half_view);
      const double centre = -half_view + 2.0 * half_view * ((0.5 * (p.s0 + p.s1) - lo) / (hi - lo));
      p.wall = 0;
      p.s0 = centre - 0.5 * w;
      p.s1 = centre + 0.5 * w;
    }
  }
  // camera at (0, 0, h) looking along world +x: optical z = world x, optical x = -world y, optical y = -world z
  Eigen::Isometry3d T_wc = Eigen::Isometry3d::Identity();
  T_wc.linear() << 0, 0, 1,  //
      -1, 0, 0,              //
      0, -1, 0;
  T_wc.translation() = Eigen::Vector3d(0.0, 0.0, shot.camera_height_m);
  FrameInput f;
  f.T_world_camera = T_wc;
  f.T_world_plate = T_wc * shot.T_camera_plate;
  f.gain = shot.gain;
  f.noise_std = shot.noise_std;
  f.frame_index = shot.frame_index;
  if (scene)
    *scene = s;
  if (frame)
    *frame = f;
}

RgbaImage renderPlateShot(const PlateShot& shot, PlateGroundTruth* truth)
{
  Scene scene;
  FrameInput frame;
  plateShotScene(shot, &scene, &frame);
  Renderer r(shot.camera, scene);
  RgbaImage img;
  img.width = shot.camera.width;
  img.height = shot.camera.height;
  img.step = 4u * static_cast<std::size_t>(img.width);
  img.data.resize(img.step * img.height);
  const PlateGroundTruth gt = r.render(frame, img.data.data(), img.width, img.height, img.step);
  if (truth)
    *truth = gt;
  return img;
}

}  // namespace convoy_sim
