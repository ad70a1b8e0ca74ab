// The optics' and the analog video's filters (src/image_filters.h, docs/sensing.md) against analytic answers.
#include "../src/image_filters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

using convoy_sim::detail::boxKernel;
using convoy_sim::detail::convolveRow;
using convoy_sim::detail::gaussianKernel;
using convoy_sim::detail::Kernel;

namespace
{
double sum(const Kernel& k)
{
  return std::accumulate(k.w.begin(), k.w.end(), 0.0);
}
double variance(const Kernel& k)
{
  double v = 0.0;
  for (int i = -k.radius; i <= k.radius; ++i)
    v += k.w[static_cast<std::size_t>(i + k.radius)] * i * i;
  return v;
}
}  // namespace

TEST(ImageFilters, ZeroWidthIsTheIdentity)
{
  EXPECT_TRUE(gaussianKernel(0.0).identity());
  EXPECT_TRUE(gaussianKernel(-1.0).identity());
  EXPECT_TRUE(boxKernel(0.0).identity());
}

TEST(ImageFilters, GaussianIsNormalisedWithItsSigma)
{
  for (double sigma : { 0.6, 0.8, 1.5, 3.0 })
  {
    const Kernel k = gaussianKernel(sigma);
    EXPECT_EQ(k.radius, static_cast<int>(std::ceil(3.0 * sigma))) << sigma;
    ASSERT_EQ(k.w.size(), static_cast<std::size_t>(2 * k.radius + 1));
    EXPECT_NEAR(sum(k), 1.0, 1e-6) << sigma;
    // a sampled Gaussian cut at 3 sigma: its variance is sigma^2 within a few per cent (sigma >= 0.6)
    EXPECT_NEAR(std::sqrt(variance(k)), sigma, 0.04 * sigma) << sigma;
    for (int i = 0; i < k.radius; ++i)
      EXPECT_EQ(k.w[static_cast<std::size_t>(i)], k.w[static_cast<std::size_t>(2 * k.radius - i)]) << "symmetric";
  }
}

TEST(ImageFilters, BoxWeighsItsFractionalEnds)
{
  const Kernel three = boxKernel(3.0);
  ASSERT_EQ(three.radius, 1);
  for (float w : three.w)
    EXPECT_NEAR(w, 1.0 / 3.0, 1e-6);
  // 2 px centred on a pixel: the pixel whole, half of each neighbour
  const Kernel two = boxKernel(2.0);
  ASSERT_EQ(two.radius, 1);
  EXPECT_NEAR(two.w[0], 0.25, 1e-6);
  EXPECT_NEAR(two.w[1], 0.5, 1e-6);
  EXPECT_NEAR(two.w[2], 0.25, 1e-6);
}

TEST(ImageFilters, ConvolveKeepsAConstantRowAndBlursAnEdge)
{
  const Kernel k = gaussianKernel(1.0);
  std::vector<float> flat(40, 100.f), out(40);
  convolveRow(flat.data(), out.data(), 40, k);
  for (float v : out)
    EXPECT_NEAR(v, 100.f, 1e-3) << "borders clamp: a constant stays constant";
  std::vector<float> edge(40, 0.f);
  for (int i = 20; i < 40; ++i)
    edge[static_cast<std::size_t>(i)] = 1.f;
  convolveRow(edge.data(), out.data(), 40, k);
  // the edge between pixels 19 and 20: the blurred step is the normal CDF of the distance, symmetric
  EXPECT_NEAR(out[19] + out[20], 1.0, 1e-5);
  EXPECT_NEAR(out[20], 0.5 + 0.5 * std::erf(0.5 / std::sqrt(2.0)), 0.02);
  EXPECT_NEAR(out[0], 0.0, 1e-6);
  EXPECT_NEAR(out[39], 1.0, 1e-6);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
