// Shared CLI plumbing for commands that take a model file: --unit, --repair, --part, the wrap's
// size, loading, and prepare_model (part choice, wrapping, simplification, the checks), with
// what was done printed to stderr, one line each.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "command_registry.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit::cli {

// The options every command that folds a model shares.
struct ModelPrepArgs {
  std::string repair = "auto";
  std::string part;        // "" = default (all for one closed part, otherwise largest)
  double wrap_alpha = 0;   // fraction of the bounding-box diagonal; 0 = automatic
  double wrap_offset = 0;  // fraction of the diagonal; 0 = alpha / 20
};

// Adds --repair, --part, --wrap-alpha, --wrap-offset to `cmd`.
void add_model_prep_options(CLI::App* cmd, ModelPrepArgs& args);

// prepare_model's options for these arguments and a target face count (0: no simplification).
PrepareOptions prepare_options(const ModelPrepArgs& args, int target_faces);

// Loads MODEL scaled by `unit`, then prepare_model with `target_faces` (0: no simplification).
// Prints prepare_model's notes on stderr ("MODEL: wrapped: ..."). Throws InputError/UsageError.
PreparedModel load_model_for_folding(const std::string& path, const std::string& unit, const ModelPrepArgs& args,
                                     int target_faces, const CommandContext& ctx);

// The same without simplification, returning only the mesh.
TriangleMesh load_closed_model(const std::string& path, const std::string& unit, const ModelPrepArgs& args = {});

// The model name used in titles: the file stem.
std::string model_name(const std::string& path);

}  // namespace foldkit::cli
