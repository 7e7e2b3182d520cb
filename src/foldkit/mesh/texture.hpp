// Building and sampling base-colour textures: the factor baked into the pixels, nearest-pixel
// lookups with the sampler's wrap mode, and a face's average colour (what a face shows when it
// cannot carry its texture coordinates).
#pragma once

#include <memory>

#include "foldkit/mesh/decode_image.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

double srgb_to_linear(double c);

// The texture of `image` with `factor` (linear) multiplied into its pixels.
std::shared_ptr<Texture> make_texture(DecodedImage image, Color factor, Texture::Wrap wrap, std::string encoded);

// The pixel at texture coordinate `uv` (nearest, wrap applied), as linear colour.
Color sample_texture(const Texture& texture, Vec2 uv);

// Mean linear colour of the texture over the triangle `uv` (a fixed grid of barycentric samples).
Color average_texture_color(const Texture& texture, const FaceUv& uv);

// Componentwise product.
Color multiply(Color a, Color b);

}  // namespace foldkit
