// libFuzzer harness: the sensor_msgs/Image view the tracker reads every frame through (ImageView::set,
// image_view.h), with arbitrary buffers, sizes, steps and encodings.
// Invariants: set() either fails with an error and an empty view, or gives a width x height view on
// the caller's own buffer (no copy) whose every pixel reads as the encoding's conversion of the
// source bytes; it never reads outside the buffer (AddressSanitizer). The last row may be shorter
// than the step (step * (height - 1) + width * bpp bytes suffice). Two views in a row through one
// object must both hold.
#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "convoy_fuzz.h"
#include "convoy_tracking/image_view.h"

using convoy_tracking::ImageView;

namespace
{
vpRGBa expected(const std::uint8_t* px, const std::string& e)
{
  if (e == "rgba8")
    return vpRGBa(px[0], px[1], px[2], px[3]);
  if (e == "bgra8")
    return vpRGBa(px[2], px[1], px[0], px[3]);
  if (e == "rgb8")
    return vpRGBa(px[0], px[1], px[2], 255);
  if (e == "bgr8")
    return vpRGBa(px[2], px[1], px[0], 255);
  return vpRGBa(px[0], px[0], px[0], 255);  // mono8, 8UC1
}

bool isYuv(const std::string& e)
{
  return e == "yuv422" || e == "yuv422_yuy2";
}

void convertOnce(FuzzedDataProvider& in, ImageView& view)
{
  static const char* kEncodings[] = { "rgba8",  "bgra8",       "rgb8",  "bgr8",        "mono8", "8UC1",
                                      "yuv422", "yuv422_yuy2", "rgb16", "bayer_rggb8", "" };
  std::string enc = in.PickValueInArray(kEncodings);
  if (in.ConsumeIntegralInRange<int>(0, 31) == 0)
    enc = in.ConsumeRandomLengthString(10);
  const unsigned bpp = ImageView::bytesPerPixel(enc);
  // sizes near real ones, sometimes anything the message's uint32 fields hold
  unsigned width = in.ConsumeIntegralInRange<unsigned>(0, 40), height = in.ConsumeIntegralInRange<unsigned>(0, 40);
  if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
    width = in.ConsumeIntegral<std::uint32_t>();
  if (in.ConsumeIntegralInRange<int>(0, 15) == 0)
    height = in.ConsumeIntegral<std::uint32_t>();
  std::size_t step = static_cast<std::size_t>(width) * (bpp ? bpp : 1) + in.ConsumeIntegralInRange<unsigned>(0, 3);
  const int step_kind = in.ConsumeIntegralInRange<int>(0, 15);
  if (step_kind == 0)
    step = in.ConsumeIntegral<std::uint32_t>();  // what a message can carry
  else if (step_kind == 1)
    step = in.ConsumeIntegral<std::size_t>();  // what the API takes
  else if (step_kind == 2 && step > 0)
    step -= 1;
  // the buffer: exactly what the message's data holds (sized to the claim, or short of it)
  std::size_t want = in.ConsumeIntegralInRange<std::size_t>(0, 40 * 40 * 4 + 200);
  if (in.ConsumeBool() && height > 0 && step > 0 && step <= 1 << 20 && height <= 1 << 12)
    want = std::min<std::size_t>(step * height, 1 << 20) - (in.ConsumeBool() ? 1 : 0);
  std::vector<std::uint8_t> buf = in.ConsumeBytes<std::uint8_t>(want);
  buf.resize(want, 0x5a);
  // a buffer of exactly its size, so AddressSanitizer sees any read past its end
  std::unique_ptr<std::uint8_t[]> exact(new std::uint8_t[buf.size() + (buf.empty() ? 1 : 0)]);
  std::copy(buf.begin(), buf.end(), exact.get());
  const std::uint8_t* data = buf.empty() && in.ConsumeBool() ? nullptr : exact.get();

  const bool ok = view.set(data, buf.size(), width, height, step, enc);
  const unsigned __int128 need = height > 0 ? static_cast<unsigned __int128>(step) * (height - 1) +
                                                  static_cast<unsigned __int128>(width) * bpp
                                            : 0;
  const bool should = width > 0 && height > 0 && data != nullptr && !buf.empty() && bpp > 0 &&
                      step >= static_cast<std::size_t>(width) * bpp && need <= buf.size() &&
                      !(isYuv(enc) && width % 2 != 0);
  FUZZ_CHECK(ok == should, "set(%zu bytes, %u x %u, step %zu, '%s') returned %d (error '%s')", buf.size(), width,
             height, step, enc.c_str(), ok, view.error().c_str());
  if (!ok)
  {
    FUZZ_CHECK(!view.error().empty(), "failed set() without an error");
    FUZZ_CHECK(!view.valid() && view.width() == 0 && view.height() == 0, "failed set() left a view");
    FUZZ_CHECK(view.rgbaImage() == nullptr && view.monoImage() == nullptr, "failed set() left a vpImage");
    return;
  }
  FUZZ_CHECK(view.error().empty(), "successful set() with error '%s'", view.error().c_str());
  FUZZ_CHECK(view.width() == width && view.height() == height, "view %ux%u for %ux%u", view.width(), view.height(),
             width, height);
  FUZZ_CHECK(view.zeroCopy() && view.pixelAddress() == data, "view not on the caller's buffer");
  if (const vpImage<vpRGBa>* img = view.rgbaImage())
    FUZZ_CHECK(
        img->bitmap == reinterpret_cast<const vpRGBa*>(data) && img->getWidth() == width && img->getHeight() == height,
        "vpImage<vpRGBa> not a %ux%u wrap of the buffer", width, height);
  if (isYuv(enc))
  {
    // chroma is shared by pixel pairs: only check every read stays in range (ASan checks the bounds)
    for (unsigned y = 0; y < height; ++y)
      for (unsigned x = 0; x < width; ++x)
      {
        double rgb[3];
        view.rgbAt(x, y, rgb);
        for (double c : rgb)
          FUZZ_CHECK(c >= 0.0 && c <= 255.0, "yuv pixel (%u, %u) channel %g", x, y, c);
      }
    return;
  }
  for (unsigned y = 0; y < height; ++y)
    for (unsigned x = 0; x < width; ++x)
    {
      const vpRGBa want_px = expected(data + y * step + x * bpp, enc);
      double rgb[3];
      view.rgbAt(x, y, rgb);
      FUZZ_CHECK(rgb[0] == want_px.R && rgb[1] == want_px.G && rgb[2] == want_px.B, "pixel (%u, %u) of '%s'", x, y,
                 enc.c_str());
    }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  FuzzedDataProvider in(data, size);
  ImageView view;
  convertOnce(in, view);
  if (in.remaining_bytes() > 0)
    convertOnce(in, view);
  return 0;
}
