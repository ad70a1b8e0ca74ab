// The room as the camera sees it (private to convoy_sim_render): for every pixel, the surface its
// centre ray hits first (floor, wall, ceiling) with its colour and depth, delivered a row at a time.
// The values are the reference renderer's, bit for bit (test_render_reference).
//
// Level camera (optical x horizontal, optical y vertical: every camera on a vehicle on the ground):
// the ray's horizontal direction depends only on the column and its vertical component only on
// the row. So per column: which wall, how far, and the rows where ceiling, wall and floor begin
// (each of the reference's per-pixel tests is monotone down a column: a binary search finds the
// row exactly). Per row: the floor and ceiling distances. Then the texture is filled in runs of
// one colour: every decision of the texture (cell, line, band, patch edge) is a monotone function
// of the position along a floor row or down a wall column, so two pixels with equal decisions
// have every pixel between them equal to them; the ends of a run are found by probing the exact
// per-pixel decisions (room_texture.h, RunKey). Walls are run down the columns and kept as
// segments, the floor along the rows; rows are written left to right.
// Any other pose: the reference's computation per pixel (the same texture functions).
#pragma once

#include <convoy_sim/render_camera.h>
#include <convoy_sim/render_scene.h>

#include "radiance_layer.h"
#include "room_texture.h"

#include <Eigen/Geometry>
#include <vector>

namespace convoy_sim
{
namespace detail
{
class RoomRasterizer
{
public:
  RoomRasterizer(const PinholeCamera& camera, const Backdrop& room);

  /// Receives each row of the room, top to bottom; may draw into it (it is rewritten for the next).
  struct RowSink
  {
    virtual ~RowSink() = default;
    virtual void row(int v, RowView& row) = 0;
  };
  /// The room seen from T_world_camera, a row at a time into `sink`.
  void render(const Eigen::Isometry3d& T_world_camera, RowSink& sink);

  /// Moves the principal point's row (px) for the frames that follow (a level camera standing in for
  /// a slightly pitched one, FrameInput::level_static_scene); the constructor's camera has its own.
  void setPrincipalRow(double cy);
  double principalRow() const { return camera_.cy; }

  /// True when the fast separable path applies to this pose.
  static bool isLevel(const Eigen::Matrix3d& R_world_camera);

private:
  void renderLevel(const Eigen::Isometry3d& T, RowView& row, RowSink& sink);
  void renderGeneral(const Eigen::Isometry3d& T, RowView& row, RowSink& sink);

  PinholeCamera camera_;
  Backdrop room_;
  RoomTexture texture_;
  std::vector<double> xs_, ys_;  ///< (u - cx) / fx per column, (v - cy) / fy per row
  // level path, per column: ray direction (x, y), dx^2 + dy^2, the wall hit and its data
  std::vector<double> col_dx_, col_dy_, col_dxy2_, col_tw_, col_wall_den_;
  std::vector<double> col_fp_lo_, col_fp_hi_;      ///< bounds of the wall footprint over the column's rows
  std::vector<int> col_floor_row_, col_wall_row_;  ///< first row of floor, of wall (height when none)
  std::vector<int> col_top_;                       ///< first row below the ceiling (wall or floor)
  struct Segment  ///< rows of one wall colour in a column, from the row it starts at on
  {
    int column;
    int next;  ///< the next segment starting at the same row (-1: none)
    Rgb colour;
  };
  std::vector<Segment> segments_;
  std::vector<int> row_first_segment_;                        ///< per row: the first segment starting there (-1: none)
  std::vector<float> wall_r_, wall_g_, wall_b_, wall_depth_;  ///< each column's wall at the current row
  std::vector<double> row_dz_, row_tg_, row_tc_;              ///< per row: ray z, floor and ceiling distance
  std::vector<int> row_floor_count_, row_floor_first_, row_floor_last_;  ///< per row: floor columns
  std::vector<int> col_wall_;
  std::vector<RoomTexture::WallColumn> col_line_;
  std::vector<int> patch_ids_;
  RadianceRow row_;  ///< the row being drawn
};

}  // namespace detail
}  // namespace convoy_sim
