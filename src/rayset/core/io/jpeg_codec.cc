// JPEG through libjpeg (image_codecs.h).
#include <csetjmp>
#include <cstdio>
#include <cstdlib>

// jpeglib.h needs size_t and FILE declared before it.
#include <jpeglib.h>

#include "rayset/core/error.h"
#include "rayset/core/io/image_codecs.h"

namespace rayset {
namespace {

constexpr int kJpegQuality = 95;

// libjpeg reports errors through error_exit, which must not return: it keeps the message and
// jumps back to the setjmp of the decoding or encoding step. Everything those steps change
// lives in this struct or in what it points to, and only C frames of libjpeg lie between. A
// warning (corrupt data, a file that ends early: libjpeg then invents the rest) fails the
// decoding as well.
struct JpegErrors {
  jpeg_error_mgr manager;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX] = "";
};

void OnJpegError(j_common_ptr info) {
  auto* errors = reinterpret_cast<JpegErrors*>(info->err);
  errors->manager.format_message(info, errors->message);
  std::longjmp(errors->jump, 1);
}

void OnJpegMessage(j_common_ptr info, int level) {
  if (level < 0) OnJpegError(info);  // a warning: corrupt data
}

jpeg_error_mgr* SetUpErrors(JpegErrors* errors) {
  jpeg_std_error(&errors->manager);
  errors->manager.error_exit = OnJpegError;
  errors->manager.emit_message = OnJpegMessage;
  return &errors->manager;
}

struct JpegDecode {
  jpeg_decompress_struct info;
  JpegErrors errors;
};

bool Decode(const std::string& bytes, PixelRequest request, cv::Mat* image, JpegDecode* call) {
  if (setjmp(call->errors.jump)) return false;
  jpeg_mem_src(&call->info, reinterpret_cast<const unsigned char*>(bytes.data()),
               static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&call->info, TRUE);
  if (call->info.jpeg_color_space == JCS_CMYK || call->info.jpeg_color_space == JCS_YCCK) {
    std::snprintf(call->errors.message, sizeof call->errors.message,
                  "CMYK JPEGs are not read; convert it to RGB");
    return false;
  }
  // As cv::imread: libjpeg's own colour conversion (grey is the Y channel), default DCT.
  const bool rgb = request == PixelRequest::kRgb8;
  call->info.out_color_space = rgb ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_start_decompress(&call->info);
  image->create(int(call->info.output_height), int(call->info.output_width),
                rgb ? CV_8UC3 : CV_8UC1);
  while (call->info.output_scanline < call->info.output_height) {
    JSAMPROW row = image->ptr(int(call->info.output_scanline));
    jpeg_read_scanlines(&call->info, &row, 1);
  }
  jpeg_finish_decompress(&call->info);
  return true;
}

struct JpegEncode {
  jpeg_compress_struct info;
  JpegErrors errors;
  unsigned char* buffer = nullptr;
  unsigned long size = 0;
};

bool Encode(const cv::Mat& image, JpegEncode* call) {
  if (setjmp(call->errors.jump)) return false;
  jpeg_mem_dest(&call->info, &call->buffer, &call->size);
  call->info.image_width = JDIMENSION(image.cols);
  call->info.image_height = JDIMENSION(image.rows);
  call->info.input_components = image.channels();
  call->info.in_color_space = image.channels() == 3 ? JCS_RGB : JCS_GRAYSCALE;
  jpeg_set_defaults(&call->info);
  jpeg_set_quality(&call->info, kJpegQuality, TRUE);
  jpeg_start_compress(&call->info, TRUE);
  while (call->info.next_scanline < call->info.image_height) {
    // libjpeg's row type is not const; compression only reads the rows.
    JSAMPROW row = const_cast<JSAMPROW>(image.ptr(int(call->info.next_scanline)));
    jpeg_write_scanlines(&call->info, &row, 1);
  }
  jpeg_finish_compress(&call->info);
  return true;
}

}  // namespace

cv::Mat DecodeJpeg(const std::string& bytes, PixelRequest request) {
  JpegDecode call;
  call.info.err = SetUpErrors(&call.errors);
  jpeg_create_decompress(&call.info);
  cv::Mat image;
  const bool decoded = Decode(bytes, request, &image, &call);
  jpeg_destroy_decompress(&call.info);
  CheckInput(decoded, "not a readable JPEG ({})", call.errors.message);
  return image;
}

std::string EncodeJpeg(const cv::Mat& image) {
  CheckInput(
      image.depth() == CV_8U && (image.channels() == 1 || image.channels() == 3) && !image.empty(),
      "JPEGs are encoded from non-empty 8-bit images with 1 or 3 channels");
  JpegEncode call;
  call.info.err = SetUpErrors(&call.errors);
  jpeg_create_compress(&call.info);
  const bool encoded = Encode(image, &call);
  jpeg_destroy_compress(&call.info);
  std::string bytes;
  if (encoded) bytes.assign(reinterpret_cast<const char*>(call.buffer), call.size);
  std::free(call.buffer);
  if (!encoded) throw Error(fmt::format("cannot encode a JPEG ({})", call.errors.message));
  return bytes;
}

}  // namespace rayset
