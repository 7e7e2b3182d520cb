// tinygltf parses the JSON and the buffers; everything it leaves unchecked (accessor bounds,
// strides, sparse indices, index ranges, node cycles) is checked here before a byte is read,
// because hostile files are expected. External files go through our own file callbacks, which
// only open files inside the model's folder (no "../", no absolute paths, no symlinks out).
// Compressed data is decoded here too: KHR_draco_mesh_compression primitives with Draco's
// decoder, EXT_/KHR_meshopt_compression bufferViews with meshoptimizer's (every size and
// stride checked before the decoder runs, every return code checked after).
#include "foldkit/mesh/load_gltf.hpp"

#include <draco/compression/decode.h>
#include <meshoptimizer.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <tuple>

#include "foldkit/error.hpp"
#include "foldkit/mesh/check_gltf_json.hpp"
#include "foldkit/mesh/texture.hpp"

namespace foldkit {

namespace {

namespace fs = std::filesystem;

// ---- file access policy ---------------------------------------------------------------

struct FilePolicy {
  std::string base;  // absolute folder with trailing '/', or empty: no external files
  std::size_t max_bytes = 0;
  std::string refusal;  // why the last file was refused, for the error message
};

std::string expand_path(const std::string& path, void*) { return path; }  // no ~ or $VAR expansion

bool allowed_relative(const std::string& rel) {
  if (rel.empty() || rel.front() == '/' || rel.find('\\') != std::string::npos || rel.find(':') != std::string::npos)
    return false;
  for (const auto& part : fs::path(rel))
    if (part == "..") return false;
  return true;
}

bool file_exists(const std::string& abs, void* user) {
  auto* p = static_cast<FilePolicy*>(user);
  if (p->base.empty()) {
    if (p->refusal.empty()) p->refusal = "external file '" + abs + "' cannot be read (model given from memory)";
    return false;
  }
  if (abs.compare(0, p->base.size(), p->base) != 0) return false;  // tinygltf also tries "./"
  const std::string rel = abs.substr(p->base.size());
  if (!allowed_relative(rel)) {
    p->refusal = "refusing URI '" + rel + "': it points outside the model's folder";
    return false;
  }
  std::error_code ec;
  const fs::path canon = fs::weakly_canonical(abs, ec);
  const fs::path base_canon = fs::weakly_canonical(p->base, ec);
  const std::string c = canon.string(), b = base_canon.string();
  if (ec || c.compare(0, b.size(), b) != 0) {
    p->refusal = "refusing URI '" + rel + "': it resolves outside the model's folder";
    return false;
  }
  if (!fs::is_regular_file(canon, ec)) {
    p->refusal = "missing file '" + rel + "' (referenced by the model)";
    return false;
  }
  return true;
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* p = static_cast<FilePolicy*>(user);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) {
    if (err) *err += "cannot stat " + path;
    return false;
  }
  if (size > p->max_bytes) {
    p->refusal = "file '" + path + "' is larger than the limit of " + std::to_string(p->max_bytes) + " bytes";
    if (err) *err += p->refusal;
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (err) *err += "cannot open " + path;
    return false;
  }
  out->resize(static_cast<size_t>(size));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  return static_cast<bool>(in) || size == 0;
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err = "writing is disabled";
  return false;
}

// Images are decoded by us (decode_image: libpng, libjpeg-turbo, size limits), never by the
// stb_image inside tinygltf; this callback only keeps the bytes of images given by URI (data
// URI or external file, already read through the file policy). Images in a bufferView are read
// later through GltfReader::view_bytes, because tinygltf does not bound-check that view.
struct ImageBytes {
  std::map<int, std::string> by_image;
};

bool keep_image_bytes(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void* user) {
  if (image->bufferView >= 0 || !bytes || size <= 0) return true;
  static_cast<ImageBytes*>(user)->by_image[index].assign(reinterpret_cast<const char*>(bytes),
                                                         static_cast<std::size_t>(size));
  return true;
}

// ---- GLB container check ----------------------------------------------------------------

std::uint32_t u32(const std::string& b, size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

void check_glb_container(const std::string& b, const std::string& where) {
  if (b.size() < 20) throw InputError(where, "GLB file is truncated (" + std::to_string(b.size()) + " bytes)");
  if (u32(b, 4) != 2) throw InputError(where, "GLB version " + std::to_string(u32(b, 4)) + " is not glTF 2.0");
  const std::uint64_t length = u32(b, 8);
  if (length > b.size())
    throw InputError(where, "GLB header says " + std::to_string(length) + " bytes but the file has " +
                                std::to_string(b.size()) + " (truncated)");
  if (length < 20) throw InputError(where, "GLB header length is too small");
  const std::uint64_t json_len = u32(b, 12);
  if (u32(b, 16) != 0x4E4F534Au) throw InputError(where, "GLB first chunk is not JSON");
  if (20 + json_len > length) throw InputError(where, "GLB JSON chunk runs past the end of the file");
  std::uint64_t at = 20 + json_len;
  if (at + 8 <= length) {
    const std::uint64_t bin_len = u32(b, static_cast<size_t>(at));
    if (at + 8 + bin_len > length) throw InputError(where, "GLB binary chunk runs past the end of the file");
  }
}

// The GLB with its JSON chunk replaced by `json` (padded with spaces), the other chunks kept.
std::string replace_glb_json(const std::string& b, std::string json) {
  while (json.size() % 4) json += ' ';
  const std::size_t length = u32(b, 8), rest = 20 + static_cast<std::size_t>(u32(b, 12));
  const std::size_t tail = length > rest ? length - rest : 0;
  std::string out;
  out.reserve(20 + json.size() + tail);
  auto put32 = [&](std::uint32_t v) {
    char c[4];
    std::memcpy(c, &v, 4);
    out.append(c, 4);
  };
  out += "glTF";
  put32(2);
  put32(static_cast<std::uint32_t>(20 + json.size() + tail));
  put32(static_cast<std::uint32_t>(json.size()));
  put32(0x4E4F534Au);
  out += json;
  if (tail) out.append(b, rest, tail);
  return out;
}

// ---- accessors ------------------------------------------------------------------------

int component_size(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return 8;
    default: return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

double read_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_INT: {
      std::int32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: {
      double v;
      std::memcpy(&v, p, 8);
      return v;
    }
    default: return 0;
  }
}

class GltfReader {
 public:
  GltfReader(const tinygltf::Model& model, const std::string& where, const LoadOptions& options,
             const GltfCompression& compression)
      : m_(model), where_(where), opt_(options), comp_(compression) {}

  // Bytes [offset, offset+length) of a buffer view, checked against its buffer; a view with
  // EXT_/KHR_meshopt_compression is decoded (once) and its decoded bytes returned.
  const unsigned char* view_bytes(int view_index, std::size_t& length, const std::string& what) const {
    if (view_index < 0 || view_index >= static_cast<int>(m_.bufferViews.size()))
      fail(what + ": bufferView " + std::to_string(view_index) + " does not exist");
    if (const auto it = comp_.meshopt_views.find(static_cast<std::uint64_t>(view_index));
        it != comp_.meshopt_views.end())
      return meshopt_view(view_index, it->second, length, what);
    const auto& bv = m_.bufferViews[view_index];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size()))
      fail(what + ": bufferView " + std::to_string(view_index) + " refers to missing buffer " +
           std::to_string(bv.buffer));
    if (comp_.fallback_buffers.count(static_cast<std::uint64_t>(bv.buffer)))
      fail(what + ": bufferView " + std::to_string(view_index) + " is not compressed but refers to buffer " +
           std::to_string(bv.buffer) + ", a meshopt fallback buffer without data");
    const auto& data = m_.buffers[bv.buffer].data;
    if (bv.byteOffset > data.size() || bv.byteLength > data.size() - bv.byteOffset)
      fail(what + ": bufferView " + std::to_string(view_index) + " (offset " + std::to_string(bv.byteOffset) +
           ", length " + std::to_string(bv.byteLength) + ") runs past its buffer of " + std::to_string(data.size()) +
           " bytes" + (data.empty() ? " (buffer missing or not loaded)" : ""));
    length = bv.byteLength;
    return data.data() + bv.byteOffset;
  }

  // All components of an accessor as doubles (count x ncomp), sparse substitution applied.
  std::vector<double> read(int index, const std::string& what, std::initializer_list<int> types, int& ncomp_out) const {
    if (index < 0 || index >= static_cast<int>(m_.accessors.size()))
      fail(what + ": accessor " + std::to_string(index) + " does not exist");
    const auto& a = m_.accessors[index];
    const std::string name = what + " accessor " + std::to_string(index);
    if (std::find(types.begin(), types.end(), a.type) == types.end())
      fail(name + " has the wrong type (" + std::to_string(a.type) + ")");
    const int ncomp = component_count(a.type);
    const int csize = component_size(a.componentType);
    if (csize == 0) fail(name + " has an invalid componentType " + std::to_string(a.componentType));
    const std::size_t limit = static_cast<std::size_t>(opt_.max_faces) * 3 + 3;
    if (a.count > limit) fail(name + " claims " + std::to_string(a.count) + " elements, above the limit");
    ncomp_out = ncomp;
    std::vector<double> out(a.count * ncomp, 0.0);
    const std::size_t elem = static_cast<std::size_t>(csize) * ncomp;
    if (a.bufferView >= 0) {
      std::size_t len = 0;
      const unsigned char* base = view_bytes(a.bufferView, len, name);
      const std::size_t declared = m_.bufferViews[a.bufferView].byteStride;
      const std::size_t stride = declared ? declared : elem;
      if (stride < elem) fail(name + ": byteStride " + std::to_string(stride) + " is smaller than an element");
      if (a.count > 0 && (a.byteOffset > len || (a.count - 1) > (len - a.byteOffset) / stride ||
                          (a.count - 1) * stride + elem > len - a.byteOffset))
        fail(name + " (" + std::to_string(a.count) + " elements, offset " + std::to_string(a.byteOffset) + ", stride " +
             std::to_string(stride) + ") runs past its bufferView of " + std::to_string(len) + " bytes");
      for (std::size_t i = 0; i < a.count; ++i) {
        const unsigned char* e = base + a.byteOffset + i * stride;
        for (int c = 0; c < ncomp; ++c)
          out[i * ncomp + c] = read_component(e + c * csize, a.componentType, a.normalized);
      }
    }
    if (a.sparse.isSparse) apply_sparse(a, name, ncomp, csize, out);
    return out;
  }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

  const tinygltf::Model& model() const { return m_; }

 private:
  // Decodes an EXT_/KHR_meshopt_compression bufferView. Everything the decoders assert on or
  // trust (strides, counts, the source range) is checked first; their return codes after.
  const unsigned char* meshopt_view(int view_index, const MeshoptView& e, std::size_t& length,
                                    const std::string& what) const {
    if (const auto it = decoded_.find(view_index); it != decoded_.end()) {
      length = it->second.size();
      return it->second.data();
    }
    const std::string name = what + ": bufferView " + std::to_string(view_index) + " (" + e.extension + ")";
    if (e.buffer >= m_.buffers.size()) fail(name + " refers to missing buffer " + std::to_string(e.buffer));
    if (comp_.fallback_buffers.count(e.buffer))
      fail(name + ": its compressed data is in buffer " + std::to_string(e.buffer) +
           ", a fallback buffer without data");
    const auto& src = m_.buffers[e.buffer].data;
    if (e.byte_offset > src.size() || e.byte_length > src.size() - e.byte_offset)
      fail(name + ": compressed data (offset " + std::to_string(e.byte_offset) + ", length " +
           std::to_string(e.byte_length) + ") runs past buffer " + std::to_string(e.buffer) + " of " +
           std::to_string(src.size()) + " bytes");
    const std::uint64_t stride = e.byte_stride, count = e.count;
    const std::uint64_t max_count = std::max<std::uint64_t>(static_cast<std::uint64_t>(opt_.max_vertices),
                                                            static_cast<std::uint64_t>(opt_.max_faces) * 3 + 3);
    if (count == 0) fail(name + ": count is 0");
    if (count > max_count) fail(name + " claims " + std::to_string(count) + " elements, above the limit");
    if (e.mode == "ATTRIBUTES") {
      if (stride == 0 || stride > 256 || stride % 4 != 0)
        fail(name + ": byteStride " + std::to_string(stride) + " must be a multiple of 4 from 4 to 256 for ATTRIBUTES");
    } else {
      if (stride != 2 && stride != 4)
        fail(name + ": byteStride " + std::to_string(stride) + " must be 2 or 4 for " + e.mode);
      if (e.mode == "TRIANGLES" && count % 3 != 0)
        fail(name + ": count " + std::to_string(count) + " is not a multiple of 3");
      if (e.filter != "NONE") fail(name + ": filter " + e.filter + " is only allowed for ATTRIBUTES");
    }
    if (e.filter == "OCTAHEDRAL" && stride != 4 && stride != 8)
      fail(name + ": OCTAHEDRAL filter needs byteStride 4 or 8");
    if (e.filter == "QUATERNION" && stride != 8) fail(name + ": QUATERNION filter needs byteStride 8");
    if (e.filter != "NONE" && e.filter != "OCTAHEDRAL" && e.filter != "QUATERNION" && e.filter != "EXPONENTIAL")
      fail(name + ": filter " + e.filter +
           " is not supported (meshoptimizer 0.18 decodes OCTAHEDRAL, QUATERNION, EXPONENTIAL)");
    const std::uint64_t out_len = count * stride;  // at most (3 * max_faces + 3) * 256: no overflow
    const auto& bv = m_.bufferViews[view_index];
    if (bv.byteLength != out_len)
      fail(name + ": byteLength " + std::to_string(bv.byteLength) + " is not count x byteStride (" +
           std::to_string(count) + " x " + std::to_string(stride) + ")");
    if (out_len > opt_.max_file_bytes || decoded_bytes_ > opt_.max_file_bytes - out_len)
      fail(name + ": decoded data would exceed the limit of " + std::to_string(opt_.max_file_bytes) + " bytes");
    std::vector<unsigned char> out;
    try {
      out.resize(static_cast<std::size_t>(out_len));
    } catch (const std::bad_alloc&) {
      fail(name + ": out of memory decoding it");
    }
    const unsigned char* in = src.data() + e.byte_offset;
    const std::size_t in_len = static_cast<std::size_t>(e.byte_length);
    int rc = 0;
    if (e.mode == "ATTRIBUTES") rc = meshopt_decodeVertexBuffer(out.data(), count, stride, in, in_len);
    else if (e.mode == "TRIANGLES") rc = meshopt_decodeIndexBuffer(out.data(), count, stride, in, in_len);
    else rc = meshopt_decodeIndexSequence(out.data(), count, stride, in, in_len);
    if (rc != 0)
      fail(name + ": compressed data could not be decoded (meshoptimizer error " + std::to_string(rc) +
           (e.byte_length == 0 ? ", empty" : "") + ")");
    if (e.filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), count, stride);
    if (e.filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), count, stride);
    if (e.filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), count, stride);
    decoded_bytes_ += out_len;
    auto& kept = decoded_[view_index] = std::move(out);
    length = kept.size();
    return kept.data();
  }

  void apply_sparse(const tinygltf::Accessor& a, const std::string& name, int ncomp, int csize,
                    std::vector<double>& out) const {
    const auto& s = a.sparse;
    if (s.count < 0 || static_cast<std::size_t>(s.count) > a.count)
      fail(name + ": sparse count " + std::to_string(s.count) + " exceeds the accessor count");
    const int isize = component_size(s.indices.componentType);
    if (s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        s.indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(name + ": sparse indices have an invalid componentType");
    std::size_t ilen = 0, vlen = 0;
    const unsigned char* ib = view_bytes(s.indices.bufferView, ilen, name + " sparse indices");
    const unsigned char* vb = view_bytes(s.values.bufferView, vlen, name + " sparse values");
    const std::size_t n = static_cast<std::size_t>(s.count);
    const std::size_t ioff = static_cast<std::size_t>(std::max(0, s.indices.byteOffset));
    const std::size_t voff = static_cast<std::size_t>(std::max(0, s.values.byteOffset));
    const std::size_t velem = static_cast<std::size_t>(csize) * ncomp;
    if (ioff > ilen || n > (ilen - ioff) / isize) fail(name + ": sparse indices run past their bufferView");
    if (voff > vlen || n > (vlen - voff) / velem) fail(name + ": sparse values run past their bufferView");
    for (std::size_t i = 0; i < n; ++i) {
      const double target = read_component(ib + ioff + i * isize, s.indices.componentType, false);
      if (target < 0 || target >= static_cast<double>(a.count))
        fail(name + ": sparse index " + std::to_string(static_cast<long long>(target)) + " out of range");
      const std::size_t t = static_cast<std::size_t>(target);
      for (int c = 0; c < ncomp; ++c)
        out[t * ncomp + c] = read_component(vb + voff + i * velem + c * csize, a.componentType, a.normalized);
    }
  }

  const tinygltf::Model& m_;
  const std::string& where_;
  const LoadOptions& opt_;
  const GltfCompression& comp_;
  mutable std::map<int, std::vector<unsigned char>> decoded_;  // meshopt bufferViews decoded so far
  mutable std::uint64_t decoded_bytes_ = 0;
};

// ---- transforms -----------------------------------------------------------------------

using Mat4 = std::array<double, 16>;  // column-major, as glTF stores it

Mat4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[k * 4 + row] * b[c * 4 + k];
      r[c * 4 + row] = s;
    }
  return r;
}

Mat4 local_transform(const tinygltf::Node& n, const GltfReader& r, int index) {
  const std::string name = "node " + std::to_string(index);
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16) r.fail(name + ": matrix must have 16 numbers");
    Mat4 m;
    std::copy(n.matrix.begin(), n.matrix.end(), m.begin());
    for (double v : m)
      if (!std::isfinite(v)) r.fail(name + ": matrix is not finite");
    return m;
  }
  double t[3] = {0, 0, 0}, q[4] = {0, 0, 0, 1}, s[3] = {1, 1, 1};
  if (!n.translation.empty()) {
    if (n.translation.size() != 3) r.fail(name + ": translation must have 3 numbers");
    std::copy(n.translation.begin(), n.translation.end(), t);
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4) r.fail(name + ": rotation must have 4 numbers");
    std::copy(n.rotation.begin(), n.rotation.end(), q);
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3) r.fail(name + ": scale must have 3 numbers");
    std::copy(n.scale.begin(), n.scale.end(), s);
  }
  for (double v : {t[0], t[1], t[2], q[0], q[1], q[2], q[3], s[0], s[1], s[2]})
    if (!std::isfinite(v)) r.fail(name + ": transform is not finite");
  const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (qn > 0)
    for (double& v : q) v /= qn;
  else q[3] = 1;
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  const double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),
                       2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
                       2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};
  // column-major R, each column scaled by s
  Mat4 m{};
  for (int c = 0; c < 3; ++c)
    for (int row = 0; row < 3; ++row) m[c * 4 + row] = R[c * 3 + row] * s[c];
  m[12] = t[0], m[13] = t[1], m[14] = t[2], m[15] = 1;
  return m;
}

double det3(const Mat4& m) {
  return m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);
}

Vec3 apply(const Mat4& m, double x, double y, double z) {
  return {m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
          m[2] * x + m[6] * y + m[10] * z + m[14]};
}

// ---- Draco ----------------------------------------------------------------------------

// glTF component type of a Draco attribute's data type (0 when glTF has none).
int gltf_component_type(draco::DataType t) {
  switch (t) {
    case draco::DT_INT8: return TINYGLTF_COMPONENT_TYPE_BYTE;
    case draco::DT_UINT8: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    case draco::DT_INT16: return TINYGLTF_COMPONENT_TYPE_SHORT;
    case draco::DT_UINT16: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    case draco::DT_INT32: return TINYGLTF_COMPONENT_TYPE_INT;
    case draco::DT_UINT32: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    case draco::DT_FLOAT32: return TINYGLTF_COMPONENT_TYPE_FLOAT;
    case draco::DT_FLOAT64: return TINYGLTF_COMPONENT_TYPE_DOUBLE;
    default: return 0;
  }
}

// A primitive's KHR_draco_mesh_compression data, decoded.
struct DracoMesh {
  std::unique_ptr<draco::Mesh> mesh;
  const DracoPrimitive* params = nullptr;
};

DracoMesh decode_draco(const GltfReader& r, const DracoPrimitive& params, const std::string& name,
                       const LoadOptions& opt) {
  if (params.buffer_view > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    r.fail(name + ": Draco bufferView " + std::to_string(params.buffer_view) + " does not exist");
  std::size_t len = 0;
  const unsigned char* bytes = r.view_bytes(static_cast<int>(params.buffer_view), len, name + " Draco data");
  if (len == 0) r.fail(name + ": Draco buffer could not be decoded: the compressed bufferView is empty");
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes), len);
  draco::Decoder decoder;
  DracoMesh out;
  out.params = &params;
  try {
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok())
      r.fail(name + ": Draco buffer could not be decoded: " +
             (decoded.status().error_msg_string().empty() ? std::string("unknown error")
                                                          : decoded.status().error_msg_string()));
    out.mesh = std::move(decoded).value();
  } catch (const std::bad_alloc&) {
    r.fail(name + ": Draco buffer could not be decoded: out of memory (absurd counts?)");
  } catch (const std::length_error&) {
    r.fail(name + ": Draco buffer could not be decoded: absurd counts");
  }
  if (!out.mesh) r.fail(name + ": Draco buffer could not be decoded: no mesh");
  if (out.mesh->num_faces() > static_cast<std::uint32_t>(opt.max_faces))
    r.fail(name + ": Draco mesh has " + std::to_string(out.mesh->num_faces()) + " triangles, above the limit");
  if (out.mesh->num_points() > static_cast<std::uint32_t>(opt.max_vertices))
    r.fail(name + ": Draco mesh has " + std::to_string(out.mesh->num_points()) + " vertices, above the limit");
  return out;
}

// The values of Draco attribute `id` for every point, as the glTF accessor `accessor` describes
// them (type, normalization); count x ncomp doubles.
std::vector<double> draco_attribute(const GltfReader& r, const DracoMesh& d, std::uint64_t id, int accessor,
                                    const std::string& what, std::initializer_list<int> types, int& ncomp_out) {
  const auto& m = r.model();
  if (accessor < 0 || accessor >= static_cast<int>(m.accessors.size()))
    r.fail(what + ": accessor " + std::to_string(accessor) + " does not exist");
  const auto& a = m.accessors[accessor];
  if (std::find(types.begin(), types.end(), a.type) == types.end())
    r.fail(what + " accessor " + std::to_string(accessor) + " has the wrong type (" + std::to_string(a.type) + ")");
  const int ncomp = component_count(a.type);
  const draco::PointAttribute* att = id <= std::numeric_limits<std::uint32_t>::max()
                                         ? d.mesh->GetAttributeByUniqueId(static_cast<std::uint32_t>(id))
                                         : nullptr;
  if (!att) r.fail(what + ": Draco attribute id " + std::to_string(id) + " is not in the compressed data");
  if (att->num_components() != ncomp)
    r.fail(what + ": Draco attribute " + std::to_string(id) + " has " + std::to_string(att->num_components()) +
           " components, the accessor " + std::to_string(ncomp));
  const int ctype = gltf_component_type(att->data_type());
  const int csize = component_size(ctype);
  if (ctype == 0 || !att->buffer())
    r.fail(what + ": Draco attribute " + std::to_string(id) + " has an unsupported data type");
  const std::size_t np = d.mesh->num_points();
  if (!att->is_mapping_identity() && att->indices_map_size() < np)
    r.fail(what + ": Draco attribute " + std::to_string(id) + " maps fewer points than the mesh has");
  const std::size_t stride = static_cast<std::size_t>(att->byte_stride());
  const std::size_t elem = static_cast<std::size_t>(csize) * ncomp;
  const std::size_t data_size = att->buffer()->data_size();
  const bool normalized = a.normalized || att->normalized();
  std::vector<double> out(np * ncomp);
  for (std::size_t p = 0; p < np; ++p) {
    const draco::AttributeValueIndex avi = att->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(p)));
    const std::size_t at = static_cast<std::size_t>(att->byte_offset()) + stride * avi.value();
    if (avi.value() >= att->size() || stride < elem || at > data_size || elem > data_size - at)
      r.fail(what + ": Draco attribute " + std::to_string(id) + " has no value for point " + std::to_string(p));
    const unsigned char* e = att->buffer()->data() + at;
    for (int c = 0; c < ncomp; ++c) out[p * ncomp + c] = read_component(e + c * csize, ctype, normalized);
  }
  ncomp_out = ncomp;
  return out;
}

// ---- scene walk -----------------------------------------------------------------------

class SceneBuilder {
 public:
  SceneBuilder(const tinygltf::Model& m, const std::string& where, const LoadOptions& opt, const ImageBytes& images,
               const GltfCompression& compression)
      : m_(m), reader_(m, where, opt, compression), opt_(opt), images_(images), comp_(compression),
        on_path_(m.nodes.size(), false) {}

  void visit(int node, const Mat4& parent, int depth) {
    if (node < 0 || node >= static_cast<int>(m_.nodes.size()))
      reader_.fail("node " + std::to_string(node) + " does not exist");
    if (on_path_[node]) reader_.fail("node graph has a cycle through node " + std::to_string(node));
    if (depth > opt_.max_node_depth)
      reader_.fail("node hierarchy deeper than " + std::to_string(opt_.max_node_depth) + " levels");
    if (++instances_ > opt_.max_node_instances)
      reader_.fail("more than " + std::to_string(opt_.max_node_instances) + " node instances");
    const auto& n = m_.nodes[node];
    const Mat4 world = multiply(parent, local_transform(n, reader_, node));
    if (n.mesh >= 0) {
      if (n.mesh >= static_cast<int>(m_.meshes.size()))
        reader_.fail("node " + std::to_string(node) + " refers to missing mesh " + std::to_string(n.mesh));
      // One named part per node instance: the node's name, else the mesh's, else "mesh N".
      std::string part = n.name.empty() ? m_.meshes[n.mesh].name : n.name;
      if (part.empty()) part = "mesh " + std::to_string(n.mesh);
      group_ = static_cast<int>(mesh.group_names.size());
      mesh.group_names.push_back(part);
      add_mesh(n.mesh, world);
    } else if (n.mesh < -1) {
      reader_.fail("node " + std::to_string(node) + " has an invalid mesh index");
    }
    on_path_[node] = true;
    for (int child : n.children) visit(child, world, depth + 1);
    on_path_[node] = false;
  }

  TriangleMesh mesh;
  bool has_color = false;

 private:
  void add_mesh(int mesh_index, const Mat4& world) {
    const auto& gm = m_.meshes[mesh_index];
    for (std::size_t p = 0; p < gm.primitives.size(); ++p)
      add_primitive(gm.primitives[p], mesh_index, static_cast<int>(p), world);
  }

  // Reads attribute `attr` (accessor `accessor`) of the primitive: from the decoded Draco mesh
  // when the Draco extension lists it, else from the accessor.
  using AttributeReader = std::function<std::vector<double>(
      const std::string& attr, int accessor, const std::string& what, std::initializer_list<int> types, int& ncomp)>;

  void add_primitive(const tinygltf::Primitive& prim, int mesh_index, int prim_index, const Mat4& world) {
    const std::string name = "primitive " + std::to_string(prim_index) + " of mesh " + std::to_string(mesh_index);
    const int mode = triangle_mode(prim, name);
    const DracoMesh& draco = decoded_draco(mesh_index, prim_index, mode, name);
    const AttributeReader read_attribute = [&](const std::string& attr, int accessor, const std::string& what,
                                               std::initializer_list<int> types, int& ncomp) {
      if (draco.mesh)
        if (const auto it = draco.params->attributes.find(attr); it != draco.params->attributes.end())
          return draco_attribute(reader_, draco, it->second, accessor, what, types, ncomp);
      return reader_.read(accessor, what, types, ncomp);
    };
    const auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) reader_.fail(name + " has no POSITION attribute");
    int nc = 0;
    const std::vector<double> pos =
        read_attribute("POSITION", pos_it->second, name + " POSITION", {TINYGLTF_TYPE_VEC3}, nc);
    const std::size_t nv = pos.size() / 3;
    const std::vector<Face> tris = triangles(corner_indices(prim, draco, name, nv), mode, name);
    if (mesh.faces.size() + tris.size() > static_cast<std::size_t>(opt_.max_faces))
      reader_.fail("more than " + std::to_string(opt_.max_faces) + " triangles");
    if (mesh.vertices.size() + nv > static_cast<std::size_t>(opt_.max_vertices))
      reader_.fail("more than " + std::to_string(opt_.max_vertices) + " vertices");
    const Appearance look = appearance(prim, name, nv, read_attribute);
    append_faces(pos, tris, world, look);
  }

  // The primitive's mode (TRIANGLES when unset); points, lines and unknown modes are refused.
  int triangle_mode(const tinygltf::Primitive& prim, const std::string& name) const {
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
        mode == TINYGLTF_MODE_LINE_STRIP)
      reader_.fail(name + " draws points or lines (mode " + std::to_string(mode) +
                   "); only triangle meshes can become paper nets");
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
      reader_.fail(name + " has an unknown mode " + std::to_string(mode));
    return mode;
  }

  // The primitive's decoded Draco mesh, or an empty one when it is not Draco-compressed.
  const DracoMesh& decoded_draco(int mesh_index, int prim_index, int mode, const std::string& name) {
    static const DracoMesh no_draco;
    const std::pair<std::uint64_t, std::uint64_t> key{static_cast<std::uint64_t>(mesh_index),
                                                      static_cast<std::uint64_t>(prim_index)};
    const auto d = comp_.draco.find(key);
    if (d == comp_.draco.end()) return no_draco;
    if (mode != TINYGLTF_MODE_TRIANGLES)
      reader_.fail(name + " is Draco-compressed but its mode is " + std::to_string(mode) +
                   " (Draco stores triangle lists)");
    auto cached = draco_cache_.find(key);  // a mesh used by several nodes is decoded once
    if (cached == draco_cache_.end())
      cached = draco_cache_.emplace(key, decode_draco(reader_, d->second, name, opt_)).first;
    return cached->second;
  }

  // The vertex index of each corner, in drawing order: the Draco faces, else the indices
  // accessor, else the vertices themselves.
  std::vector<int> corner_indices(const tinygltf::Primitive& prim, const DracoMesh& draco, const std::string& name,
                                  std::size_t nv) {
    std::vector<int> corners;
    if (draco.mesh) {
      // The triangles are the Draco mesh's faces (the indices accessor only describes them).
      const draco::Mesh& dm = *draco.mesh;
      corners.reserve(static_cast<std::size_t>(dm.num_faces()) * 3);
      for (std::uint32_t f = 0; f < dm.num_faces(); ++f)
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t v = dm.face(draco::FaceIndex(f))[k].value();
          if (v >= nv)
            reader_.fail(name + ": Draco face " + std::to_string(f) + " refers to point " + std::to_string(v) + " (" +
                         std::to_string(nv) + " vertices)");
          corners.push_back(static_cast<int>(v));
        }
    } else if (prim.indices >= 0) {
      const auto& acc = prim.indices < static_cast<int>(m_.accessors.size()) ? &m_.accessors[prim.indices] : nullptr;
      if (acc && acc->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
          acc->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          acc->componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        reader_.fail(name + ": indices must be unsigned integers");
      int nc = 0;
      const std::vector<double> idx = reader_.read(prim.indices, name + " indices", {TINYGLTF_TYPE_SCALAR}, nc);
      corners.reserve(idx.size());
      for (std::size_t i = 0; i < idx.size(); ++i) {
        if (idx[i] < 0 || idx[i] >= static_cast<double>(nv))
          reader_.fail(name + ": index " + std::to_string(static_cast<long long>(idx[i])) + " at position " +
                       std::to_string(i) + " is out of range (" + std::to_string(nv) + " vertices)");
        corners.push_back(static_cast<int>(idx[i]));
      }
    } else {
      corners.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) corners[i] = static_cast<int>(i);
    }
    return corners;
  }

  // The triangles of a list, strip (every other one flipped to keep the winding) or fan.
  std::vector<Face> triangles(const std::vector<int>& corners, int mode, const std::string& name) const {
    std::vector<Face> tris;
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (corners.size() % 3 != 0)
        reader_.fail(name + ": " + std::to_string(corners.size()) + " indices is not a multiple of 3");
      for (std::size_t i = 0; i + 2 < corners.size(); i += 3)
        tris.push_back({corners[i], corners[i + 1], corners[i + 2]});
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < corners.size(); ++i)
        tris.push_back(i % 2 == 0 ? Face{corners[i], corners[i + 1], corners[i + 2]}
                                  : Face{corners[i + 1], corners[i], corners[i + 2]});
    } else {
      for (std::size_t i = 1; i + 1 < corners.size(); ++i) tris.push_back({corners[0], corners[i], corners[i + 1]});
    }
    return tris;
  }

  // What colours a primitive's faces: the material's baseColorFactor, its base-colour texture
  // (texture index and 2 UVs per vertex) and the COLOR_0 vertex colours (vcomp per vertex).
  struct Appearance {
    Color base;
    int texture = -1;
    std::vector<double> uvs;
    std::vector<double> vcol;
    int vcomp = 0;
  };

  // The primitive's appearance. The first coloured or textured primitive also gives the faces
  // already in the mesh a (white, untextured) colour and texture slot.
  Appearance appearance(const tinygltf::Primitive& prim, const std::string& name, std::size_t nv,
                        const AttributeReader& read_attribute) {
    Appearance look;
    bool colored = false;
    if (prim.material >= 0) {
      if (prim.material >= static_cast<int>(m_.materials.size()))
        reader_.fail(name + " refers to missing material " + std::to_string(prim.material));
      const auto& f = m_.materials[prim.material].pbrMetallicRoughness.baseColorFactor;
      if (f.size() == 4) look.base = Color{float(f[0]), float(f[1]), float(f[2]), float(f[3])};
      colored = true;
    }
    // Base-colour texture: an unreadable one leaves the face in the material colour (a warning).
    if (prim.material >= 0)
      look.uvs = texture_coordinates(prim, m_.materials[prim.material], name, nv, look.texture, read_attribute);
    if (look.texture >= 0 && !has_texture_) {
      mesh.face_texture.assign(mesh.faces.size(), -1);
      mesh.face_uvs.assign(mesh.faces.size(), FaceUv{});
      has_texture_ = true;
    }
    const auto col_it = prim.attributes.find("COLOR_0");
    if (col_it != prim.attributes.end()) {
      look.vcol = read_attribute("COLOR_0", col_it->second, name + " COLOR_0", {TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                                 look.vcomp);
      if (look.vcol.size() / look.vcomp != nv) reader_.fail(name + ": COLOR_0 count differs from POSITION count");
      colored = true;
    }
    if (colored && !has_color) {
      mesh.face_colors.assign(mesh.faces.size(), Color{});
      has_color = true;
    }
    return look;
  }

  // Adds the primitive's vertices (placed by `world`) and faces, each face coloured by the
  // material colour times its average COLOR_0, or by its texture.
  void append_faces(const std::vector<double>& pos, const std::vector<Face>& tris, const Mat4& world,
                    const Appearance& look) {
    const std::size_t nv = pos.size() / 3;
    const int offset = static_cast<int>(mesh.vertices.size());
    for (std::size_t i = 0; i < nv; ++i)
      mesh.vertices.push_back(apply(world, pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]));
    const bool mirror = det3(world) < 0;  // a mirroring transform turns CCW into CW
    for (Face t : tris) {
      Color vc;  // the face's average COLOR_0 (white without)
      if (!look.vcol.empty()) {
        double s[4] = {0, 0, 0, 0};
        for (int v : t)
          for (int k = 0; k < 4; ++k) s[k] += k < look.vcomp ? look.vcol[v * look.vcomp + k] : 1.0;
        vc = Color{float(s[0] / 3), float(s[1] / 3), float(s[2] / 3), float(s[3] / 3)};
      }
      Color c = multiply(look.base, vc);
      if (mirror) std::swap(t[1], t[2]);
      FaceUv uv{};
      if (look.texture >= 0) {
        for (int k = 0; k < 3; ++k) uv[k] = Vec2{look.uvs[2 * t[k]], look.uvs[2 * t[k] + 1]};
        // The texture already holds the material factor; vertex colours multiply in, as in glTF.
        c = multiply(vc, average_texture_color(*mesh.textures[look.texture], uv));
      }
      mesh.faces.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
      mesh.face_group.push_back(group_);
      if (has_color) mesh.face_colors.push_back(c);
      if (has_texture_) {
        mesh.face_texture.push_back(look.texture);
        mesh.face_uvs.push_back(uv);
      }
    }
  }

  void warn(const std::string& w) { mesh.warnings.push_back(w); }

  // TEXCOORD_n (2 per vertex) of the material's base-colour texture and that texture's index in
  // mesh.textures (`texture`, -1 and an empty result when there is none or it cannot be used).
  std::vector<double> texture_coordinates(const tinygltf::Primitive& prim, const tinygltf::Material& mat,
                                          const std::string& name, std::size_t nv, int& texture,
                                          const AttributeReader& read_attribute) {
    texture = -1;
    const auto& info = mat.pbrMetallicRoughness.baseColorTexture;
    if (info.index < 0 || !opt_.load_textures) return {};
    const std::string set = "TEXCOORD_" + std::to_string(std::max(0, info.texCoord));
    const auto it = prim.attributes.find(set);
    if (it == prim.attributes.end()) {
      warn(name + ": the material has a base-colour texture but the primitive has no " + set +
           "; drawn in the material colour");
      return {};
    }
    std::vector<double> uv;
    try {
      int nc = 0;
      uv = read_attribute(set, it->second, name + " " + set, {TINYGLTF_TYPE_VEC2}, nc);
    } catch (const InputError& e) {
      warn(std::string(e.what()) + "; drawn in the material colour");
      return {};
    }
    if (uv.size() != 2 * nv) {
      warn(name + ": " + set + " count differs from POSITION count; drawn in the material colour");
      return {};
    }
    for (double v : uv)
      if (!std::isfinite(v)) {
        warn(name + ": " + set + " has a non-finite coordinate; drawn in the material colour");
        return {};
      }
    const auto& f = mat.pbrMetallicRoughness.baseColorFactor;
    const Color factor = f.size() == 4 ? Color{float(f[0]), float(f[1]), float(f[2]), float(f[3])} : Color{};
    texture = texture_slot(info.index, factor);
    if (texture < 0) return {};
    return uv;
  }

  // Decodes a glTF texture once per (texture, factor); -1 (warned once) when it cannot be used.
  int texture_slot(int gltf_texture, Color factor) {
    const auto key = std::make_tuple(gltf_texture, factor.r, factor.g, factor.b, factor.a);
    if (auto it = slots_.find(key); it != slots_.end()) return it->second;
    int& slot = slots_[key];
    slot = -1;
    const std::string what = "texture " + std::to_string(gltf_texture);
    if (gltf_texture >= static_cast<int>(m_.textures.size())) {
      warn(what + " does not exist; drawn in the material colour");
      return slot;
    }
    const auto& tex = m_.textures[gltf_texture];
    if (tex.source < 0 || tex.source >= static_cast<int>(m_.images.size())) {
      warn(what +
           " has no image foldkit can read (WebP/KTX2 extensions are not supported); drawn in the material colour");
      return slot;
    }
    const auto& image = m_.images[tex.source];
    const std::string iname = "image " + std::to_string(tex.source) +
                              (image.uri.empty() || image.uri.rfind("data:", 0) == 0 ? "" : " ('" + image.uri + "')");
    std::string bytes;
    try {
      if (image.bufferView >= 0) {
        std::size_t len = 0;
        const unsigned char* p = reader_.view_bytes(image.bufferView, len, iname);
        bytes.assign(reinterpret_cast<const char*>(p), len);
      } else if (auto b = images_.by_image.find(tex.source); b != images_.by_image.end()) {
        bytes = b->second;
      } else {
        warn(iname + " could not be read (missing, or outside the model's folder); drawn in the material colour");
        return slot;
      }
      DecodedImage decoded = decode_image(bytes, iname, opt_.texture_limits);
      const double pixels = static_cast<double>(decoded.width) * decoded.height;
      if (decoded_pixels_ + pixels > opt_.max_texture_pixels_total) {
        warn(iname + ": the model's textures together exceed " +
             std::to_string(static_cast<long long>(opt_.max_texture_pixels_total)) +
             " pixels; drawn in the material colour");
        return slot;
      }
      decoded_pixels_ += pixels;
      Texture::Wrap wrap = Texture::Wrap::Repeat;
      if (tex.sampler >= 0 && tex.sampler < static_cast<int>(m_.samplers.size())) {
        const int w = m_.samplers[tex.sampler].wrapS;
        if (w == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) wrap = Texture::Wrap::ClampToEdge;
        if (w == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) wrap = Texture::Wrap::MirroredRepeat;
      }
      mesh.textures.push_back(make_texture(std::move(decoded), factor, wrap, std::move(bytes)));
      slot = static_cast<int>(mesh.textures.size()) - 1;
    } catch (const InputError& e) {
      warn(std::string(e.what()) + "; drawn in the material colour");
    } catch (const std::bad_alloc&) {
      warn(iname + ": out of memory decoding it; drawn in the material colour");
    }
    return slot;
  }

  const tinygltf::Model& m_;
  GltfReader reader_;
  const LoadOptions& opt_;
  const ImageBytes& images_;
  const GltfCompression& comp_;
  std::vector<bool> on_path_;
  int group_ = -1;  // index in mesh.group_names of the node instance being added
  std::map<std::pair<std::uint64_t, std::uint64_t>, DracoMesh> draco_cache_;  // by (mesh, primitive)
  int instances_ = 0;
  bool has_texture_ = false;
  std::map<std::tuple<int, float, float, float, float>, int> slots_;
  double decoded_pixels_ = 0;
};

std::string first_lines(const std::string& s, std::size_t max_lines = 2) {
  std::istringstream in(s);
  std::string line, out;
  for (std::size_t i = 0; i < max_lines && std::getline(in, line);) {
    if (line.empty()) continue;
    if (!out.empty()) out += "; ";
    out += line;
    ++i;
  }
  return out;
}

}  // namespace

TriangleMesh load_gltf(const std::string& bytes, const std::string& where, const std::string& base_dir,
                       const LoadOptions& options) {
  const bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (bytes.empty()) throw InputError(where, "file is empty");
  GltfCompression compression;
  std::string tinygltf_json;  // the JSON with meshopt fallback buffers given one byte, when it has any
  if (binary) {
    check_glb_container(bytes, where);
    compression = check_gltf_json(bytes.substr(20, u32(bytes, 12)), where, true, &tinygltf_json);
  } else {
    compression = check_gltf_json(bytes, where, false, &tinygltf_json);
  }
  std::string rebuilt;
  if (!tinygltf_json.empty()) rebuilt = binary ? replace_glb_json(bytes, tinygltf_json) : std::move(tinygltf_json);
  const std::string& input = rebuilt.empty() ? bytes : rebuilt;

  FilePolicy policy;
  if (!base_dir.empty()) {
    std::error_code ec;
    std::string b = fs::absolute(base_dir, ec).lexically_normal().string();
    if (b.empty() || b.back() != '/') b += '/';
    policy.base = b;
  }
  policy.max_bytes = options.max_file_bytes;

  tinygltf::TinyGLTF loader;
  tinygltf::FsCallbacks cb{};
  cb.FileExists = &file_exists;
  cb.ExpandFilePath = &expand_path;
  cb.ReadWholeFile = &read_whole_file;
  cb.WriteWholeFile = &write_whole_file;
  cb.user_data = &policy;
  loader.SetFsCallbacks(cb);
  ImageBytes images;
  loader.SetImageLoader(&keep_image_bytes, &images);

  tinygltf::Model model;
  std::string err, warn;
  // tinygltf strips the trailing separator itself when joining; give it the folder without one.
  std::string tg_base = policy.base.empty() ? std::string() : policy.base.substr(0, policy.base.size() - 1);
  bool ok = false;
  try {
    if (binary)
      ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(input.data()),
                                       static_cast<unsigned int>(input.size()), tg_base);
    else
      ok = loader.LoadASCIIFromString(&model, &err, &warn, input.data(), static_cast<unsigned int>(input.size()),
                                      tg_base);
  } catch (const std::bad_alloc&) {
    throw InputError(where, "out of memory while parsing glTF");
  } catch (const std::exception& e) {
    throw InputError(where, std::string("glTF parser failed: ") + e.what());
  }
  if (!policy.refusal.empty() && (!ok || model.buffers.empty() ||
                                  std::any_of(model.buffers.begin(), model.buffers.end(),
                                              [](const tinygltf::Buffer& b) { return b.data.empty(); })))
    throw InputError(where, policy.refusal);
  if (!ok) throw InputError(where, "invalid glTF: " + (err.empty() ? std::string("unknown error") : first_lines(err)));

  SceneBuilder builder(model, where, options, images, compression);
  std::vector<int> roots;
  int scene = model.defaultScene;
  if (scene >= static_cast<int>(model.scenes.size()))
    throw InputError(where, "default scene " + std::to_string(scene) + " does not exist");
  if (scene < 0 && !model.scenes.empty()) scene = 0;
  if (scene >= 0) {
    roots = model.scenes[scene].nodes;
  } else {
    std::vector<bool> is_child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(is_child.size())) is_child[c] = true;
    for (std::size_t i = 0; i < model.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  for (int r : roots) builder.visit(r, identity(), 0);
  if (builder.mesh.faces.empty()) throw InputError(where, "the scene has no triangles");
  return std::move(builder.mesh);
}

}  // namespace foldkit
