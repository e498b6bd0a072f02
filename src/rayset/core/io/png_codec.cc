// PNG through libpng (image_codecs.h).
#include <algorithm>
#include <bit>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include <png.h>
#include <zlib.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_codecs.h"

namespace rayset {
namespace {

// libpng reports an error through a callback that must not return: it keeps the message and
// jumps back to the setjmp of the decoding or encoding step. Everything those steps change
// lives in this struct (not in their locals, whose values a longjmp leaves undefined), and
// only C frames of libpng lie between.
struct PngCall {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::vector<png_bytep> rows;
  const std::string* input = nullptr;
  std::size_t read_offset = 0;
  std::string output;
  char message[200] = "";
};

void OnPngError(png_structp png, png_const_charp message) {
  auto* call = static_cast<PngCall*>(png_get_error_ptr(png));
  std::snprintf(call->message, sizeof call->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings (an odd colour profile, a known-incorrect sRGB chunk) do not change the pixels.
void OnPngWarning(png_structp, png_const_charp) {}

void ReadBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* call = static_cast<PngCall*>(png_get_io_ptr(png));
  if (call->input->size() - call->read_offset < size) png_error(png, "the file ends early");
  std::memcpy(data, call->input->data() + call->read_offset, size);
  call->read_offset += size;
}

void WriteBytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<PngCall*>(png_get_io_ptr(png))->output.append(reinterpret_cast<char*>(data), size);
}

void FlushNothing(png_structp) {}

void PointRows(const cv::Mat& image, PngCall* call) {
  call->rows.resize(image.rows);
  // libpng's row type is not const; encoding only reads the rows.
  for (int y = 0; y < image.rows; ++y) call->rows[y] = const_cast<png_bytep>(image.ptr(y));
}

// The conversions of cv::imread: palette and low bit depths expanded, alpha dropped, 16 bits
// cut to the high byte unless the file's depth is asked for, grey and colour converted.
bool Decode(PixelRequest request, cv::Mat* image, PngCall* call) {
  if (setjmp(png_jmpbuf(call->png))) return false;
  png_set_read_fn(call->png, call, ReadBytes);
  png_read_info(call->png, call->info);
  const int bit_depth = png_get_bit_depth(call->png, call->info);
  const int color_type = png_get_color_type(call->png, call->info);
  const bool colour = (color_type & PNG_COLOR_MASK_COLOR) != 0;
  const bool keep_16 = bit_depth == 16 && request == PixelRequest::kGrayAnyDepth;
  if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(call->png);
  if (!colour && bit_depth < 8) png_set_expand_gray_1_2_4_to_8(call->png);
  png_set_strip_alpha(call->png);
  if (bit_depth == 16 && !keep_16) png_set_strip_16(call->png);
  if (keep_16 && std::endian::native == std::endian::little) png_set_swap(call->png);
  if (request == PixelRequest::kRgb8 && !colour) png_set_gray_to_rgb(call->png);
  if (request != PixelRequest::kRgb8 && colour) png_set_rgb_to_gray(call->png, 1, 0.299, 0.587);
  png_set_interlace_handling(call->png);
  png_read_update_info(call->png, call->info);
  const int channels = request == PixelRequest::kRgb8 ? 3 : 1;
  image->create(int(png_get_image_height(call->png, call->info)),
                int(png_get_image_width(call->png, call->info)),
                CV_MAKETYPE(keep_16 ? CV_16U : CV_8U, channels));
  if (png_get_rowbytes(call->png, call->info) != image->cols * image->elemSize())
    png_error(call->png, "unexpected row size after conversion");
  PointRows(*image, call);
  png_read_image(call->png, call->rows.data());
  png_read_end(call->png, nullptr);
  return true;
}

bool Encode(const cv::Mat& image, PngCall* call) {
  if (setjmp(png_jmpbuf(call->png))) return false;
  png_set_write_fn(call->png, call, WriteBytes, FlushNothing);
  // OpenCV's defaults, chosen for speed: zlib level 1, the Sub filter, run-length matching.
  png_set_filter(call->png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_compression_level(call->png, Z_BEST_SPEED);
  png_set_compression_strategy(call->png, Z_RLE);
  png_set_IHDR(call->png, call->info, png_uint_32(image.cols), png_uint_32(image.rows),
               image.depth() == CV_16U ? 16 : 8,
               image.channels() == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(call->png, call->info);
  if (image.depth() == CV_16U && std::endian::native == std::endian::little)
    png_set_swap(call->png);
  PointRows(image, call);
  png_write_image(call->png, call->rows.data());
  png_write_end(call->png, call->info);
  return true;
}

}  // namespace

cv::Mat DecodePng(const std::string& bytes, PixelRequest request) {
  CheckInput(
      bytes.size() >= 8 && png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) == 0,
      "not a PNG (no PNG signature)");
  PngCall call;
  call.input = &bytes;
  call.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &call, OnPngError, OnPngWarning);
  if (call.png != nullptr) call.info = png_create_info_struct(call.png);
  cv::Mat image;
  const bool decoded = call.info != nullptr && Decode(request, &image, &call);
  png_destroy_read_struct(&call.png, &call.info, nullptr);
  CheckInput(decoded, "not a readable PNG ({})", call.message);
  return image;
}

std::string EncodePng(const cv::Mat& image) {
  CheckInput((image.depth() == CV_8U || image.depth() == CV_16U) &&
                 (image.channels() == 1 || image.channels() == 3) && !image.empty(),
             "PNGs are encoded from non-empty 8- or 16-bit images with 1 or 3 channels");
  PngCall call;
  call.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &call, OnPngError, OnPngWarning);
  if (call.png != nullptr) call.info = png_create_info_struct(call.png);
  const bool encoded = call.info != nullptr && Encode(image, &call);
  png_destroy_write_struct(&call.png, &call.info);
  if (!encoded) throw Error(fmt::format("cannot encode a PNG ({})", call.message));
  return std::move(call.output);
}

}  // namespace rayset
