// HSV colour model of the target and the colour distance eps of thesis Eq 3.4.
// ROS-free (ViSP image types + std only).
#pragma once

#include <array>
#include <string>

#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

namespace convoy_tracking
{
/// A colour in HSV: hue in degrees [0, 360), saturation and value in [0, 1].
struct Hsv
{
  double h = 0.0;
  double s = 0.0;
  double v = 0.0;
};

/// RGB (0..255 each) to HSV (the usual hexcone model). Hue of a grey pixel (s = 0) is 0.
Hsv rgbToHsv(double r, double g, double b);

/// Which channels take part in eps (Sec 3.1): "hue only" = low hue gain, infinite S and V gains;
/// "value only" for grey images = infinite H and S gains.
enum class ColourMode
{
  Hsv = 0,
  HueOnly = 1,
  ValueOnly = 2
};

/// Parse "hsv" / "hue" / "value"; returns false on anything else.
bool parseColourMode(const std::string& text, ColourMode* mode);
std::string colourModeName(ColourMode mode);

/// An axis-aligned region of interest in pixels: top-left (x, y), width, height.
struct Roi
{
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
};

/// Target colour statistics (tau_i, sigma_i of Eq 3.4) and the gains k_i.
struct ColourModel
{
  Hsv mean;                    ///< tau: circular mean hue (deg), mean S, mean V
  Hsv sigma;                   ///< sigma: circular std of hue (deg), std S, std V (each >= its floor)
  std::array<double, 3> gains{ { 3.0, 3.0, 3.0 } };  ///< k_H, k_S, k_V (> 0); mode decides which are infinite
  ColourMode mode = ColourMode::Hsv;
  /// In the hue-using modes a pixel with S below this has an undefined hue and counts as a
  /// hue mismatch of 90 deg (grey, white and black never look like the target).
  double min_saturation = 0.12;
  bool valid = false;

  /// eps of Eq 3.4 for one colour (already locally averaged). Channels with an infinite gain
  /// (by mode) contribute nothing. The hue difference is wrapped to [-180, 180].
  double eps(const Hsv& p) const;
  double eps(double r, double g, double b) const { return eps(rgbToHsv(r, g, b)); }
};

/// Floors on sigma so a uniform (noise-free) patch still gives a usable model.
struct SigmaFloor
{
  double hue_deg = 3.0;
  double sat = 0.03;
  double val = 0.03;
};

/// Learns the model from the pixels of `roi` (must be inside the image and non-empty; returns false
/// and sets *error otherwise). Hue: circular mean atan2(mean sin, mean cos) and circular std
/// sqrt(-2 ln R) over pixels with S >= min_saturation (all pixels if none); S, V: mean / std.
bool learnColourModel(const vpImage<vpRGBa>& image, const Roi& roi, ColourMode mode, const std::array<double, 3>& gains,
                      const SigmaFloor& floor, ColourModel* model, std::string* error);

/// A model from given statistics (e.g. parameters: the scenario's target colour).
ColourModel makeColourModel(const Hsv& mean, const Hsv& sigma, ColourMode mode, const std::array<double, 3>& gains,
                            const SigmaFloor& floor);

}  // namespace convoy_tracking
