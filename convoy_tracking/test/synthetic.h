// Synthetic test images: filled polygons drawn with 4x4 supersampling (anti-aliased edges) on a plain
// background, optional Gaussian noise with a fixed seed.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace convoy_tracking_test
{
using Colour = std::array<double, 3>;

/// Rectangle corners (W x H, centre c, rotated by angle rad from +x towards +y), pixel coordinates.
std::vector<Eigen::Vector2d> rectangle(const Eigen::Vector2d& c, double w, double h, double angle);

/// Fills `poly` (any orientation, convex or not) with colour `fg` over the current image content.
void fillPolygon(vpImage<vpRGBa>& img, const std::vector<Eigen::Vector2d>& poly, const Colour& fg);

/// New image of w x h filled with `bg`.
vpImage<vpRGBa> plainImage(unsigned w, unsigned h, const Colour& bg);

/// Multiplies R, G, B by gain and adds N(0, noise_std) (fixed seed), clamped to 0..255.
void applyGainNoise(vpImage<vpRGBa>& img, double gain, double noise_std, unsigned seed);

const Colour kPink{ { 230, 40, 140 } };
const Colour kGreen{ { 30, 170, 60 } };
const Colour kGrey{ { 110, 110, 110 } };

/// The thesis target: pink plate with a green border on a grey background.
vpImage<vpRGBa> targetImage(unsigned w, unsigned h, const Eigen::Vector2d& c, double pw, double ph, double angle,
                            double border, double gain = 1.0, double noise = 0.0, unsigned seed = 1);

/// The image's pixels in a sensor_msgs encoding (convoy_tracking::encodeRgba8), rows of
/// width * bytes per pixel + `padding` bytes; *step receives the row step.
std::vector<std::uint8_t> encodeAs(const vpImage<vpRGBa>& img, const std::string& encoding, std::size_t padding,
                                   std::size_t* step);

}  // namespace convoy_tracking_test
