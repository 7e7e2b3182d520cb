// Base-colour textures as Cairo image surfaces (made once per texture and shared by every page
// of a document, so a PDF embeds each image once), and the affine map that puts a texture on a
// flat face: corner k of the face shows texture coordinate uv[k].
#pragma once

#include <cairo.h>

#include <array>
#include <map>
#include <optional>
#include <string>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

class TextureSurfaces {
 public:
  TextureSurfaces() = default;
  ~TextureSurfaces();
  TextureSurfaces(const TextureSurfaces&) = delete;
  TextureSurfaces& operator=(const TextureSurfaces&) = delete;

  // ARGB32 (premultiplied) copy of the texture; owned here, valid while `texture` lives.
  cairo_surface_t* surface(const Texture& texture);

 private:
  std::map<const Texture*, cairo_surface_t*> surfaces_;
};

// The Cairo pattern matrix (page mm -> texel pixels) that maps page[k] to uv[k] * (w, h);
// nullopt when either triangle is degenerate.
std::optional<cairo_matrix_t> page_to_texels(const std::array<Vec2, 3>& page, const FaceUv& uv, int width, int height);

// The texture as an image file for embedding (SVG): the model's own PNG/JPEG when no factor was
// baked in, else the pixels re-encoded as PNG. Sets `mime`.
std::string texture_image_file(const Texture& texture, std::string& mime);

}  // namespace foldkit
