// Decoding texture images (PNG through libpng, JPEG through libjpeg-turbo) with size limits,
// instead of the stb_image copy inside tinygltf: hostile model files are expected, and Debian's
// libpng and libjpeg-turbo get security fixes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace foldkit {

struct ImageLimits {
  int max_side = 8192;       // pixels; a wider or taller image is refused before decoding
  double max_pixels = 64e6;  // pixels of one image (4 bytes each once decoded)
};

struct DecodedImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // 8-bit RGBA, straight alpha, rows from the top
  std::string mime;                // "image/png" or "image/jpeg"
};

// Decides the format from the bytes (not from a declared MIME type, which files get wrong).
// Throws InputError naming `where` for an unknown format, a corrupt or truncated image, or one
// over the limits.
DecodedImage decode_image(const std::string& bytes, const std::string& where, const ImageLimits& limits = {});

// "image/png", "image/jpeg" or "" from the first bytes.
std::string sniff_image_mime(const std::string& bytes);

}  // namespace foldkit
