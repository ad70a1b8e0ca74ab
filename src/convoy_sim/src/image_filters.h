// Small separable filters on planar float rows (private to convoy_sim_render): the optics' defocus,
// the analog video low-pass, the static scene's motion blur along the rows. Borders are clamped
// (the edge pixel repeats), the weights sum to 1.
#pragma once

#include <utility>
#include <vector>

namespace convoy_sim
{
namespace detail
{
/// A symmetric 1-D kernel: weights w[0..2R], centre w[R].
struct Kernel
{
  std::vector<float> w;
  int radius = 0;
  bool identity() const { return radius == 0; }
};

/// Sampled Gaussian of standard deviation sigma (px), truncated at ceil(3 sigma), normalised.
/// sigma <= 0: the identity.
Kernel gaussianKernel(double sigma);
/// A box `length` px long centred on the pixel (fractional ends weighted by their overlap with each
/// pixel), normalised. length <= 1e-3: the identity.
Kernel boxKernel(double length);

/// A kernel remembered with its parameter: rebuilt only when that changes (no allocation per frame).
class CachedKernel
{
public:
  const Kernel& gaussian(double sigma)
  {
    if (!valid_ || sigma != param_ || !gaussian_)
      set(gaussianKernel(sigma), sigma, true);
    return kernel_;
  }
  const Kernel& box(double length)
  {
    if (!valid_ || length != param_ || gaussian_)
      set(boxKernel(length), length, false);
    return kernel_;
  }

private:
  void set(Kernel k, double param, bool gaussian)
  {
    kernel_ = std::move(k);
    param_ = param;
    gaussian_ = gaussian;
    valid_ = true;
  }
  Kernel kernel_;
  double param_ = 0.0;
  bool gaussian_ = false, valid_ = false;
};

/// out[u] = sum_k w[k] in[clamp(u + k - R, 0, n - 1)], u in [0, n). in and out must not overlap.
void convolveRow(const float* in, float* out, int n, const Kernel& k);
/// out[u] = sum_k w[k] rows[k][u], u in [0, n): one output row of a vertical pass from the 2R + 1
/// input rows around it (the caller clamps at the image's top and bottom).
void combineRows(const float* const* rows, float* out, int n, const Kernel& k);

}  // namespace detail
}  // namespace convoy_sim
