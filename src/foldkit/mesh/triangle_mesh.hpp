// The mesh every stage works on: an indexed triangle mesh in millimetres, faces
// counter-clockwise seen from outside, with optional per-face colour, optional base-colour
// texture coordinates per face corner, and a map back to the faces of the file it came from.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "foldkit/geometry/vec.hpp"

namespace foldkit {

struct Color {
  float r = 1, g = 1, b = 1, a = 1;  // linear 0..1, as in glTF baseColorFactor
};

using Face = std::array<int, 3>;

// A decoded base-colour texture (glTF baseColorTexture): 8-bit sRGB RGBA, straight alpha, rows
// from the top. Texture coordinate (0,0) is the image's top-left corner, (1,1) its bottom-right
// (the glTF convention). The material's baseColorFactor is already multiplied into `rgba`.
struct Texture {
  enum class Wrap { Repeat, MirroredRepeat, ClampToEdge };
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4
  Wrap wrap = Wrap::Repeat;        // glTF sampler wrapS (Cairo has one mode for both axes)
  Color factor;                    // the baseColorFactor multiplied into rgba (linear)
  std::string mime;                // "image/png" or "image/jpeg": what `encoded` holds
  std::string encoded;             // the image file as the model had it (the net file stores it)
};

using FaceUv = std::array<Vec2, 3>;  // texture coordinates of a face's three corners

struct TriangleMesh {
  std::vector<Vec3> vertices;  // mm
  std::vector<Face> faces;     // counter-clockwise from outside
  // Empty, or one entry per face (material baseColorFactor times averaged COLOR_0; for a
  // textured face also times the texture's average colour over the face, so stages that draw
  // flat colours still show the model's colours).
  std::vector<Color> face_colors;
  // Empty (identity), or for each face the index of the source-file face it came from
  // (after triangulation, before welding/simplification).
  std::vector<int> source_face;
  // Textures the faces use (shared, never modified after loading).
  std::vector<std::shared_ptr<const Texture>> textures;
  // Empty, or one entry per face: index into `textures`, -1 for an untextured face.
  std::vector<int> face_texture;
  // Empty, or one entry per face (with face_texture): the texture coordinates of the corners,
  // in the order of `faces` (unused where face_texture is -1).
  std::vector<FaceUv> face_uvs;
  // Empty, or one entry per face: index into `group_names`, the named part of the file the face
  // came from (a glTF node or mesh name, an OBJ object/group name). Parts without a name in the
  // file are connected components only (see select_part.hpp).
  std::vector<int> face_group;
  std::vector<std::string> group_names;
  // What loading and later stages noticed but did not refuse (a broken texture, UVs dropped).
  std::vector<std::string> warnings;
  std::string name;  // model name (file stem) for titles and reports

  int num_faces() const { return static_cast<int>(faces.size()); }
  int num_vertices() const { return static_cast<int>(vertices.size()); }
  bool has_texture() const {
    return !textures.empty() && face_texture.size() == faces.size() && face_uvs.size() == faces.size();
  }
};

}  // namespace foldkit
