// rgba8 pixels re-encoded in another sensor_msgs layout (ROS-free): the inverse of the readers of
// pixel_access.h, for test images, the benchmark and the test image publisher (the tracker itself
// never converts a frame).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace convoy_tracking
{
/// The w x h rgba8 image at `rgba` (rows `rgba_step` bytes apart) in `encoding`: rgba8, bgra8, rgb8,
/// bgr8, mono8 (the integer mean (R + G + B) / 3), yuv422 (UYVY) or yuv422_yuy2 (YUYV) (ITU-R BT.601
/// video range, a pixel pair's chroma the mean of its two pixels'), each row followed by `padding`
/// bytes (zero). *step receives the row step. An unknown encoding or an odd width for yuv422 returns
/// an empty vector and sets *error.
std::vector<std::uint8_t> encodeRgba8(const std::uint8_t* rgba, unsigned w, unsigned h, std::size_t rgba_step,
                                      const std::string& encoding, std::size_t padding, std::size_t* step,
                                      std::string* error = nullptr);

}  // namespace convoy_tracking
