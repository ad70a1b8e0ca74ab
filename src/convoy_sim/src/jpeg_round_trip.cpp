#include "jpeg_round_trip.h"

#include <cstdio>
#include <cstdlib>
#include <csetjmp>
#include <stdexcept>
#include <string>

#include <jpeglib.h>

namespace convoy_sim
{
namespace detail
{
namespace
{
struct ErrorManager
{
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onError(j_common_ptr cinfo)
{
  ErrorManager* e = reinterpret_cast<ErrorManager*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}
}  // namespace

void JpegRoundTrip::apply(std::uint8_t* data, int width, int height, std::size_t step, int quality)
{
  if (compressed_.size() < static_cast<std::size_t>(width) * height * 4 + 65536)
    compressed_.resize(static_cast<std::size_t>(width) * height * 4 + 65536);
  buffer_ = compressed_.data();
  size_ = compressed_.size();

  ErrorManager err;
  jpeg_compress_struct c;
  c.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = onError;
  if (setjmp(err.jump))
  {
    jpeg_destroy_compress(&c);
    throw std::runtime_error(std::string("render: JPEG compression failed: ") + err.message);
  }
  jpeg_create_compress(&c);
  jpeg_mem_dest(&c, &buffer_, &size_);  // our buffer; libjpeg allocates a larger one only if it overflows
  c.image_width = static_cast<JDIMENSION>(width);
  c.image_height = static_cast<JDIMENSION>(height);
  c.input_components = 4;
  c.in_color_space = JCS_EXT_RGBA;
  jpeg_set_defaults(&c);
  jpeg_set_quality(&c, quality, TRUE);
  c.dct_method = JDCT_ISLOW;
  jpeg_start_compress(&c, TRUE);
  while (c.next_scanline < c.image_height)
  {
    JSAMPROW row = data + static_cast<std::size_t>(c.next_scanline) * step;
    jpeg_write_scanlines(&c, &row, 1);
  }
  jpeg_finish_compress(&c);
  jpeg_destroy_compress(&c);

  jpeg_decompress_struct d;
  d.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = onError;
  if (setjmp(err.jump))
  {
    jpeg_destroy_decompress(&d);
    if (buffer_ != compressed_.data())
      std::free(buffer_);
    throw std::runtime_error(std::string("render: JPEG decompression failed: ") + err.message);
  }
  jpeg_create_decompress(&d);
  jpeg_mem_src(&d, buffer_, size_);
  jpeg_read_header(&d, TRUE);
  d.out_color_space = JCS_EXT_RGBA;
  d.dct_method = JDCT_ISLOW;
  d.do_fancy_upsampling = TRUE;
  jpeg_start_decompress(&d);
  while (d.output_scanline < d.output_height)
  {
    JSAMPROW row = data + static_cast<std::size_t>(d.output_scanline) * step;
    jpeg_read_scanlines(&d, &row, 1);
  }
  jpeg_finish_decompress(&d);
  jpeg_destroy_decompress(&d);
  if (buffer_ != compressed_.data())
    std::free(buffer_);
}

}  // namespace detail
}  // namespace convoy_sim
