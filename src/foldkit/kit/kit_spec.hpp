// A lesson kit: a set of paper models printed and cut together for a class, described by a
// TOML file (templates/kits/*.toml, format in docs/kits.md). This is the parsed, validated form.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace foldkit {

struct KitModel {
  std::string name;                   // unique in the kit; letters, digits, '-', '_' (used in file names)
  std::string mesh;                   // as written in the kit file
  std::string mesh_path;              // `mesh` resolved against the kit file's folder
  std::string unit = "auto";          // model units: auto (m for glTF/GLB, mm otherwise), mm, cm, m, in
  double height_mm = 100;             // printed height of the folded model
  int faces = 200;                    // simplification target (meshes at or below it are kept)
  int copies = 1;                     // copies of this model per kit
  std::string part;                   // which part to fold (select_part's selector); "" = default
  std::string repair = "auto";        // auto | wrap | none (prepare_model's RepairMode)
  std::optional<std::uint64_t> seed;  // unfolding seed; the kit command picks one when absent
};

struct KitSpec {
  std::string path;  // the kit file
  std::string title;
  std::string description;               // optional
  std::string audience;                  // optional, e.g. "ages 10-12, biology"
  std::string paper = "A4";              // preset name (templates/paper) or "WxH" in mm
  std::string material = "card-160gsm";  // templates/materials/<name>.json
  int copies = 1;                        // kits to print (each model's copies are multiplied by this)
  std::vector<KitModel> models;
};

}  // namespace foldkit
