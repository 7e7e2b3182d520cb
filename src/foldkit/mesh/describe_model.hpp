// What a model file is, as `foldkit info` and `foldkit serve` report it: the file's counts, the
// repaired mesh's report, its parts, its crossing faces and what the folding commands'
// `repair auto` will do with it. It reports, it does not refuse (open and broken meshes too).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "foldkit/mesh/find_self_intersections.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/select_part.hpp"

namespace foldkit {

struct ModelDescription {
  double unit_mm = 1;
  bool unit_auto = true;  // the unit came from the format (LoadOptions::unit_mm 0)
  int file_vertices = 0, file_faces = 0;
  bool has_colors = false;
  MeshReport report;  // of the repaired (welded, oriented) mesh
  std::vector<PartInfo> parts;
  SelfIntersections crossings;    // of the whole repaired mesh
  std::vector<int> default_part;  // parts the folding commands take without --part
  bool whole_model = true;        // ... which are all of them
  bool keeps = false;             // repair auto keeps them as they are (else wraps them)
  double load_ms = 0, repair_ms = 0;
};

ModelDescription describe_model(const std::string& path, const LoadOptions& load = {});

// The sentence on info's "folding:" line; `repair_option` is how the caller's users spell the
// option ("--repair" on the command line, "repair" in the web app).
std::string folding_sentence(const ModelDescription& d, const std::string& repair_option);

// The fields of `foldkit info --json` (`file` as given).
nlohmann::json description_json(const ModelDescription& d, const std::string& file);

}  // namespace foldkit
