// What every loader fuzz target does with one input: load it from memory, then repair and
// analyse it. Only InputError is an acceptable failure; anything else (another exception, a
// crash, a sanitizer report, a hang) is a bug libFuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"

namespace foldkit::fuzz {

inline void load_and_check(const std::string& bytes, const std::string& format) {
  LoadOptions opt;
  opt.max_faces = 200'000;  // keep each run short; the limits themselves are what is tested
  opt.max_vertices = 600'000;
  try {
    const TriangleMesh m = load_mesh_from_memory(bytes, format, "fuzz." + format, opt);
    MeshReport r;
    const TriangleMesh repaired = repair_mesh(m, {}, &r);
    analyze_mesh(repaired);
    split_components(repaired);
  } catch (const InputError&) {
  }
}

}  // namespace foldkit::fuzz
