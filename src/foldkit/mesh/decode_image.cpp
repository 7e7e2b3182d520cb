// PNG through libpng's simplified API (it converts every PNG colour type and bit depth to RGBA
// and checks CRCs); JPEG through the libjpeg API of libjpeg-turbo with an error handler that
// longjmps out instead of exit(). The header is read and the size checked before any pixel
// buffer is allocated.
#include "foldkit/mesh/decode_image.hpp"

#include <jpeglib.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "foldkit/error.hpp"

namespace foldkit {

namespace {

void check_size(double w, double h, const std::string& what, const std::string& where, const ImageLimits& lim) {
  if (w <= 0 || h <= 0) throw InputError(where, what + " image has no pixels");
  if (w > lim.max_side || h > lim.max_side || w * h > lim.max_pixels)
    throw InputError(where, what + " image of " + std::to_string(static_cast<long long>(w)) + "x" +
                                std::to_string(static_cast<long long>(h)) + " pixels is over the limit (" +
                                std::to_string(lim.max_side) + " a side, " +
                                std::to_string(static_cast<long long>(lim.max_pixels)) + " pixels)");
}

DecodedImage decode_png(const std::string& bytes, const std::string& where, const ImageLimits& lim) {
  png_image img;
  std::memset(&img, 0, sizeof img);
  img.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&img, bytes.data(), bytes.size()))
    throw InputError(where, std::string("corrupt PNG image: ") + img.message);
  try {
    check_size(img.width, img.height, "PNG", where, lim);
  } catch (...) {
    png_image_free(&img);
    throw;
  }
  img.format = PNG_FORMAT_RGBA;
  DecodedImage out;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.mime = "image/png";
  out.rgba.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgba.data(), 0, nullptr)) {
    const std::string msg = img.message;
    png_image_free(&img);
    throw InputError(where, "corrupt PNG image: " + msg);
  }
  png_image_free(&img);
  return out;
}

struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void jpeg_fail(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

void jpeg_quiet(j_common_ptr, int) {}  // corrupt-data warnings: the image decodes anyway

// A progressive JPEG can hold thousands of tiny scans, each a full pass over the image.
void jpeg_scan_limit(j_common_ptr cinfo) {
  auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->is_decompressor && d->input_scan_number > 500) {
    auto* e = reinterpret_cast<JpegError*>(cinfo->err);
    std::snprintf(e->message, sizeof e->message, "more than 500 progressive scans");
    std::longjmp(e->jump, 1);
  }
}

// libjpeg's fatal errors become a longjmp to err.jump (set by the caller), its warnings quiet.
void attach_error_manager(jpeg_decompress_struct& cinfo, JpegError& err) {
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = &jpeg_fail;
  err.mgr.emit_message = &jpeg_quiet;
  err.message[0] = 0;
}

// Decodes into `rgba`, already sized for the w x h image that jpeg_size read (and the caller
// checked against the limits); a header that now says otherwise is an error, before any row
// is written. Plain C state only between setjmp and longjmp: no C++ object is constructed
// there, so jumping out skips no destructor.
bool decode_jpeg_raw(const std::string& bytes, std::vector<std::uint8_t>& rgba, int w, int h, char* message,
                     std::size_t message_size) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  jpeg_progress_mgr progress;
  attach_error_manager(cinfo, err);
  if (setjmp(err.jump)) {
    std::snprintf(message, message_size, "%s", err.message);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  cinfo.mem->max_memory_to_use = 512L << 20;
  progress.progress_monitor = &jpeg_scan_limit;
  cinfo.progress = &progress;
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  if (static_cast<int>(cinfo.image_width) != w || static_cast<int>(cinfo.image_height) != h) {
    std::snprintf(message, message_size, "its size changed");
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  cinfo.out_color_space = JCS_EXT_RGBA;  // libjpeg-turbo converts grey, YCbCr and CMYK
  jpeg_start_decompress(&cinfo);
  if (cinfo.output_components != 4) {
    std::snprintf(message, message_size, "unexpected colour conversion");
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  unsigned char* base = rgba.data();
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW r = base + cinfo.output_scanline * row;
    jpeg_read_scanlines(&cinfo, &r, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

// Reads only the size, so the pixel buffer can be allocated outside the setjmp region.
bool jpeg_size(const std::string& bytes, int& w, int& h, char* message, std::size_t message_size) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  attach_error_manager(cinfo, err);
  if (setjmp(err.jump)) {
    std::snprintf(message, message_size, "%s", err.message);
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_mem_src(&cinfo, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
  jpeg_read_header(&cinfo, TRUE);
  w = static_cast<int>(cinfo.image_width);
  h = static_cast<int>(cinfo.image_height);
  jpeg_destroy_decompress(&cinfo);
  return true;
}

DecodedImage decode_jpeg(const std::string& bytes, const std::string& where, const ImageLimits& lim) {
  char message[JMSG_LENGTH_MAX] = {0};
  int w = 0, h = 0;
  if (!jpeg_size(bytes, w, h, message, sizeof message))
    throw InputError(where, std::string("corrupt JPEG image: ") + message);
  check_size(w, h, "JPEG", where, lim);
  DecodedImage out;
  out.mime = "image/jpeg";
  out.width = w;
  out.height = h;
  out.rgba.assign(static_cast<std::size_t>(w) * h * 4, 0);
  if (!decode_jpeg_raw(bytes, out.rgba, w, h, message, sizeof message))
    throw InputError(where, std::string("corrupt JPEG image: ") + message);
  return out;
}

}  // namespace

std::string sniff_image_mime(const std::string& b) {
  if (b.size() >= 8 && std::memcmp(b.data(), "\x89PNG\r\n\x1a\n", 8) == 0) return "image/png";
  if (b.size() >= 3 && static_cast<unsigned char>(b[0]) == 0xFF && static_cast<unsigned char>(b[1]) == 0xD8 &&
      static_cast<unsigned char>(b[2]) == 0xFF)
    return "image/jpeg";
  return "";
}

DecodedImage decode_image(const std::string& bytes, const std::string& where, const ImageLimits& limits) {
  const std::string mime = sniff_image_mime(bytes);
  if (mime == "image/png") return decode_png(bytes, where, limits);
  if (mime == "image/jpeg") return decode_jpeg(bytes, where, limits);
  if (bytes.empty()) throw InputError(where, "image is empty");
  throw InputError(where, "image is neither PNG nor JPEG (foldkit decodes only these)");
}

}  // namespace foldkit
