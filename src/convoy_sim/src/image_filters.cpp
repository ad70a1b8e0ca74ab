#include "image_filters.h"

#include <algorithm>
#include <cmath>

namespace convoy_sim
{
namespace detail
{
Kernel gaussianKernel(double sigma)
{
  Kernel k;
  if (!(sigma > 0.0))
  {
    k.w = { 1.f };
    return k;
  }
  k.radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  std::vector<double> w(2 * k.radius + 1);
  double sum = 0.0;
  for (int i = -k.radius; i <= k.radius; ++i)
    sum += w[i + k.radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double x : w)
    k.w.push_back(static_cast<float>(x / sum));
  return k;
}

Kernel boxKernel(double length)
{
  Kernel k;
  if (!(length > 1e-3))
  {
    k.w = { 1.f };
    return k;
  }
  const double half = 0.5 * length;
  k.radius = static_cast<int>(std::ceil(half - 0.5));
  for (int i = -k.radius; i <= k.radius; ++i)
  {
    // overlap of pixel [i - 1/2, i + 1/2] with the box [-half, half], per unit of box length
    const double lo = std::max(i - 0.5, -half), hi = std::min(i + 0.5, half);
    k.w.push_back(static_cast<float>(std::max(0.0, hi - lo) / length));
  }
  return k;
}

void convolveRow(const float* in, float* out, int n, const Kernel& k)
{
  const int R = k.radius;
  const float* w = k.w.data();
  if (R == 0)
  {
    std::copy(in, in + n, out);
    return;
  }
  auto at = [&](int u) { return in[std::min(n - 1, std::max(0, u))]; };
  const int a = std::min(R, n), e = std::max(a, n - R);
  for (int u = 0; u < a; ++u)
  {
    float s = 0.f;
    for (int j = -R; j <= R; ++j)
      s += w[j + R] * at(u + j);
    out[u] = s;
  }
  // interior: no clamping, contiguous loads at fixed offsets (vectorises)
  for (int u = a; u < e; ++u)
    out[u] = 0.f;
  for (int j = -R; j <= R; ++j)
  {
    const float wj = w[j + R];
    const float* src = in + j;
    for (int u = a; u < e; ++u)
      out[u] += wj * src[u];
  }
  for (int u = e; u < n; ++u)
  {
    float s = 0.f;
    for (int j = -R; j <= R; ++j)
      s += w[j + R] * at(u + j);
    out[u] = s;
  }
}

void combineRows(const float* const* rows, float* out, int n, const Kernel& k)
{
  const int taps = 2 * k.radius + 1;
  const float w0 = k.w[0];
  const float* r0 = rows[0];
  for (int u = 0; u < n; ++u)
    out[u] = w0 * r0[u];
  for (int j = 1; j < taps; ++j)
  {
    const float wj = k.w[j];
    const float* r = rows[j];
    for (int u = 0; u < n; ++u)
      out[u] += wj * r[u];
  }
}

}  // namespace detail
}  // namespace convoy_sim
