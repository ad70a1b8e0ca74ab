#include "counter_noise.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace convoy_sim
{
namespace detail
{
const float* gaussTable()
{
  static const std::vector<float> table = [] {
    std::vector<float> t(65536);
    for (int i = 0; i < 65536; ++i)
    {
      const double p = (i + 0.5) / 65536.0;
      // Newton on Phi(z) = p from a logistic start; Phi(z) = 0.5 erfc(-z / sqrt 2).
      double z = std::log(p / (1.0 - p)) / 1.702;
      for (int k = 0; k < 40; ++k)
      {
        const double f = 0.5 * std::erfc(-z / std::sqrt(2.0)) - p;
        const double d = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
        const double step = f / std::max(d, 1e-300);
        z -= std::max(-1.0, std::min(1.0, step));
        if (std::fabs(step) < 1e-13)
          break;
      }
      t[i] = static_cast<float>(z);
    }
    return t;
  }();
  return table.data();
}

}  // namespace detail
}  // namespace convoy_sim
