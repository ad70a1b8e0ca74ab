// ImageView and the per-layout pixel readers: every encoding read in place (no copy, any row step),
// ViSP types where the layout is one, yuv422 decoded as OpenCV / cv_bridge decode it, rejections.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "convoy_tracking/image_view.h"
#include "convoy_tracking/pixel_access.h"
#include "synthetic.h"

using namespace convoy_tracking;
using convoy_tracking_test::encodeAs;

namespace
{
const std::vector<std::string> kEightBitRgb{ "rgba8", "bgra8", "rgb8", "bgr8" };
/// How far a decoded yuv422 value may be from OpenCV's (its fixed-point rounding against our doubles), levels.
const double kYuvTolLevels = 1.0;

/// A 6 x 4 image with a distinct colour per pixel.
vpImage<vpRGBa> pattern()
{
  vpImage<vpRGBa> img(4, 6);
  for (unsigned y = 0; y < 4; ++y)
    for (unsigned x = 0; x < 6; ++x)
      img[y][x] = vpRGBa(static_cast<unsigned char>(10 + 40 * x), static_cast<unsigned char>(200 - 30 * y),
                         static_cast<unsigned char>(7 * x + 13 * y), 255);
  return img;
}
}  // namespace

TEST(ImageView, EveryRgbLayoutReadsThePixelsInPlaceAtAnyStep)
{
  const vpImage<vpRGBa> src = pattern();
  for (const std::string& e : kEightBitRgb)
    for (const std::size_t padding : { 0u, 12u })
    {
      std::size_t step = 0;
      const std::vector<std::uint8_t> buf = encodeAs(src, e, padding, &step);
      ImageView v;
      ASSERT_TRUE(v.set(buf.data(), buf.size(), 6, 4, step, e)) << e << ": " << v.error();
      EXPECT_TRUE(v.zeroCopy()) << e;
      EXPECT_EQ(v.pixelAddress(), static_cast<const void*>(buf.data()))
          << e << ": the view must read the buffer itself";
      EXPECT_EQ(v.step(), step);
      for (unsigned y = 0; y < 4; ++y)
        for (unsigned x = 0; x < 6; ++x)
        {
          double rgb[3];
          v.rgbAt(x, y, rgb);
          EXPECT_EQ(rgb[0], src[y][x].R) << e << " padding " << padding << " at " << x << "," << y;
          EXPECT_EQ(rgb[1], src[y][x].G) << e << " padding " << padding << " at " << x << "," << y;
          EXPECT_EQ(rgb[2], src[y][x].B) << e << " padding " << padding << " at " << x << "," << y;
        }
    }
}

TEST(ImageView, ViSPImageWrapsTheBufferWhereTheLayoutIsOne)
{
  const vpImage<vpRGBa> src = pattern();
  std::size_t step = 0;
  std::vector<std::uint8_t> rgba = encodeAs(src, "rgba8", 0, &step);
  ImageView v;
  ASSERT_TRUE(v.set(rgba.data(), rgba.size(), 6, 4, step, "rgba8"));
  ASSERT_NE(v.rgbaImage(), nullptr);
  EXPECT_EQ(static_cast<const void*>(v.rgbaImage()->bitmap), static_cast<const void*>(rgba.data())) << "no copy";
  EXPECT_EQ((*v.rgbaImage())[2][3].R, src[2][3].R);
  EXPECT_EQ(v.monoImage(), nullptr);
  // bgra8: the same 4-byte vpRGBa layout (R and B swapped by the reader)
  std::vector<std::uint8_t> bgra = encodeAs(src, "bgra8", 0, &step);
  ASSERT_TRUE(v.set(bgra.data(), bgra.size(), 6, 4, step, "bgra8"));
  ASSERT_NE(v.rgbaImage(), nullptr);
  EXPECT_EQ(static_cast<const void*>(v.rgbaImage()->bitmap), static_cast<const void*>(bgra.data()));
  // mono8 -> vpImage<unsigned char>
  std::vector<std::uint8_t> mono = encodeAs(src, "mono8", 0, &step);
  ASSERT_TRUE(v.set(mono.data(), mono.size(), 6, 4, step, "mono8"));
  ASSERT_NE(v.monoImage(), nullptr);
  EXPECT_EQ(static_cast<const void*>(v.monoImage()->bitmap), static_cast<const void*>(mono.data()));
  EXPECT_EQ(v.rgbaImage(), nullptr) << "the previous view's wrapper is gone";
  double rgb[3];
  v.rgbAt(5, 3, rgb);
  EXPECT_EQ(rgb[0], mono[3 * 6 + 5]);
  EXPECT_EQ(rgb[2], mono[3 * 6 + 5]);
  // no vpImage pixel type: rgb8, padded rows, yuv422
  std::vector<std::uint8_t> rgb8 = encodeAs(src, "rgb8", 0, &step);
  ASSERT_TRUE(v.set(rgb8.data(), rgb8.size(), 6, 4, step, "rgb8"));
  EXPECT_EQ(v.rgbaImage(), nullptr);
  EXPECT_NE(v.describe().find("in place"), std::string::npos) << v.describe();
  std::vector<std::uint8_t> padded = encodeAs(src, "rgba8", 8, &step);
  ASSERT_TRUE(v.set(padded.data(), padded.size(), 6, 4, step, "rgba8"));
  EXPECT_EQ(v.rgbaImage(), nullptr) << "a padded step is no vpImage: read through the step";
  // a ViSP image itself
  ASSERT_TRUE(v.set(src));
  EXPECT_EQ(v.pixelAddress(), static_cast<const void*>(src.bitmap));
}

TEST(ImageView, Yuv422DecodesAsOpenCVDoes)
{
  // every Y, U, V byte pattern over a 16 x 8 image, both byte orders, decoded against cv::cvtColor
  const int w = 16, h = 8;
  for (const bool uyvy : { true, false })
    for (const std::size_t padding : { 0u, 6u })
    {
      const std::size_t step = 2 * w + padding;
      std::vector<std::uint8_t> buf(step * h, 0);
      for (int y = 0; y < h; ++y)
        for (int i = 0; i < 2 * w; ++i)
          buf[y * step + i] = static_cast<std::uint8_t>((37 * i + 91 * y + 5) % 256);
      cv::Mat packed(h, w, CV_8UC2, buf.data(), step), ref;
      cv::cvtColor(packed, ref, uyvy ? cv::COLOR_YUV2RGB_UYVY : cv::COLOR_YUV2RGB_YUYV);
      const std::string e = uyvy ? "yuv422" : "yuv422_yuy2";
      ImageView v;
      ASSERT_TRUE(v.set(buf.data(), buf.size(), w, h, step, e)) << v.error();
      EXPECT_EQ(v.pixelAddress(), static_cast<const void*>(buf.data()));
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
          double rgb[3];
          v.rgbAt(x, y, rgb);
          const cv::Vec3b r = ref.at<cv::Vec3b>(y, x);
          for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(rgb[c], r[c], kYuvTolLevels) << e << " at " << x << "," << y << " channel " << c;
        }
    }
}

TEST(ImageView, RejectsWhatItCannotRead)
{
  std::vector<std::uint8_t> buf(64, 0);
  ImageView v;
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 0, 0, 0, "rgba8"));
  EXPECT_NE(v.error().find("empty"), std::string::npos) << v.error();
  EXPECT_FALSE(v.valid());
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 2, 2, 8, "bayer_rggb8"));
  EXPECT_NE(v.error().find("unknown encoding"), std::string::npos) << v.error();
  EXPECT_NE(v.error().find("debayer"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 2, 2, 8, "16UC1"));
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 2, 8, "rgba8"));
  EXPECT_NE(v.error().find("step"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 8, 16, "rgba8"));
  EXPECT_NE(v.error().find("shorter"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 3, 2, 8, "yuv422"));
  EXPECT_NE(v.error().find("even width"), std::string::npos) << v.error();
  EXPECT_FALSE(v.valid());
  EXPECT_EQ(v.rgbaImage(), nullptr);
  // a good image after a bad one
  EXPECT_TRUE(v.set(buf.data(), buf.size(), 4, 4, 16, "rgba8")) << v.error();
}

TEST(ImageView, RejectsAStepTimesHeightThatWrapsAround)
{
  // found by fuzz_image_view: step * height overflowed size_t, the check passed, and the rows were
  // read 2^62 bytes past the buffer
  std::vector<std::uint8_t> buf(64, 0);
  ImageView v;
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 4, std::size_t{ 1 } << 62, "rgba8"));
  EXPECT_NE(v.error().find("shorter"), std::string::npos) << v.error();
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 4, 5, (~std::size_t{ 0 }) / 4 + 2, "rgba8"));
  EXPECT_NE(v.error().find("shorter"), std::string::npos) << v.error();
  EXPECT_FALSE(v.valid());
  EXPECT_EQ(v.width(), 0u);
  EXPECT_EQ(v.rgbaImage(), nullptr);
}

TEST(ImageView, RejectedFrameAfterAGoodOneLeavesAnEmptyView)
{
  std::vector<std::uint8_t> buf(4 * 6 * 4, 7);
  ImageView v;
  ASSERT_TRUE(v.set(buf.data(), buf.size(), 6, 4, 24, "rgba8")) << v.error();
  ASSERT_NE(v.rgbaImage(), nullptr);
  EXPECT_FALSE(v.set(buf.data(), buf.size(), 6, 4, 24, "bayer_rggb8"));
  EXPECT_EQ(v.width(), 0u);
  EXPECT_EQ(v.height(), 0u);
  EXPECT_EQ(v.rgbaImage(), nullptr);
  EXPECT_EQ(v.monoImage(), nullptr);
  ASSERT_TRUE(v.set(buf.data(), buf.size(), 6, 4, 24, "rgba8")) << v.error();  // and usable again
  ASSERT_NE(v.rgbaImage(), nullptr);
  EXPECT_EQ((*v.rgbaImage())[3][5].R, 7);
}

TEST(ImageView, BytesPerPixel)
{
  EXPECT_EQ(ImageView::bytesPerPixel("rgba8"), 4u);
  EXPECT_EQ(ImageView::bytesPerPixel("bgra8"), 4u);
  EXPECT_EQ(ImageView::bytesPerPixel("rgb8"), 3u);
  EXPECT_EQ(ImageView::bytesPerPixel("bgr8"), 3u);
  EXPECT_EQ(ImageView::bytesPerPixel("mono8"), 1u);
  EXPECT_EQ(ImageView::bytesPerPixel("yuv422"), 2u);
  EXPECT_EQ(ImageView::bytesPerPixel("yuv422_yuy2"), 2u);
  EXPECT_EQ(ImageView::bytesPerPixel("mono16"), 0u);
}

TEST(PixelAccess, PutRgbRoundTripsThroughTheReader)
{
  const std::uint8_t colour[3] = { 255, 255, 0 };
  for (const std::string& e : kEightBitRgb)
  {
    std::vector<std::uint8_t> buf(4 * 4 * 4 + 16, 0);
    PixelFormat f;
    ASSERT_TRUE(ImageView::parseEncoding(e, &f));
    const std::size_t step = 4 * pixels::bytesPerPixel(f) + 4;
    pixels::putRgb(buf.data(), step, f, 2, 1, colour);
    ImageView v;
    ASSERT_TRUE(v.set(buf.data(), buf.size(), 4, 3, step, e)) << v.error();
    double rgb[3];
    v.rgbAt(2, 1, rgb);
    EXPECT_EQ(rgb[0], 255) << e;
    EXPECT_EQ(rgb[1], 255) << e;
    EXPECT_EQ(rgb[2], 0) << e;
    v.rgbAt(1, 1, rgb);
    EXPECT_EQ(rgb[0], 0) << e << ": only that pixel";
  }
  // yuv422: the colour comes back within the BT.601 rounding
  for (const std::string e : { "yuv422", "yuv422_yuy2" })
  {
    std::vector<std::uint8_t> buf(4 * 2 * 2, 128);
    PixelFormat f;
    ASSERT_TRUE(ImageView::parseEncoding(e, &f));
    pixels::putRgb(buf.data(), 8, f, 1, 0, colour);
    ImageView v;
    ASSERT_TRUE(v.set(buf.data(), buf.size(), 4, 2, 8, e));
    double rgb[3];
    v.rgbAt(1, 0, rgb);
    EXPECT_NEAR(rgb[0], 255, 3) << e;
    EXPECT_NEAR(rgb[1], 255, 3) << e;
    EXPECT_NEAR(rgb[2], 0, 3) << e;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
