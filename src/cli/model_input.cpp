#include "model_input.hpp"

#include <cstdio>
#include <filesystem>

#include "foldkit/mesh/load_mesh.hpp"

namespace foldkit::cli {

void add_model_prep_options(CLI::App* cmd, ModelPrepArgs& args) {
  cmd->add_option("--repair", args.repair,
                  "What to do with a model that is not one closed, intersection-free 2-manifold (several parts, "
                  "holes, non-manifold edges, self-intersections): auto = keep a clean one as it is and wrap "
                  "anything else into one closed shell; wrap = always wrap; none = refuse and say why")
      ->check(CLI::IsMember({"auto", "wrap", "none"}))
      ->capture_default_str();
  cmd->add_option("--part", args.part,
                  "What to fold: all, largest, a part's index or name as `foldkit info` lists them (default: all "
                  "when the model is one closed part, otherwise the largest)");
  cmd->add_option("--wrap-alpha", args.wrap_alpha,
                  "Wrap detail: the carving size as a fraction of the model's diagonal (smaller = finer; default: "
                  "from --faces and the widest hole)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--wrap-offset", args.wrap_offset,
                  "How far the wrap lies outside the surface, as a fraction of the diagonal (default: alpha / 20)")
      ->check(CLI::Range(0.0, 1.0));
}

PrepareOptions prepare_options(const ModelPrepArgs& args, int target_faces) {
  PrepareOptions po;
  po.repair = repair_mode_from_string(args.repair);
  po.part = args.part;
  po.target_faces = target_faces;
  po.wrap.relative_alpha = args.wrap_alpha;
  po.wrap.relative_offset = args.wrap_offset;
  return po;
}

namespace {

PreparedModel prepare_file(const std::string& path, const std::string& unit, const ModelPrepArgs& args,
                           int target_faces, const ProgressCallback& progress) {
  LoadOptions lo;
  lo.unit_mm = unit_to_mm(unit);
  TriangleMesh raw = load_mesh(path, lo);
  raw.name = model_name(path);
  PreparedModel prepared = prepare_model(raw, path, prepare_options(args, target_faces), progress);
  for (const std::string& note : prepared.notes) std::fprintf(stderr, "%s: %s\n", path.c_str(), note.c_str());
  prepared.mesh.name = model_name(path);
  return prepared;
}

}  // namespace

PreparedModel load_model_for_folding(const std::string& path, const std::string& unit, const ModelPrepArgs& args,
                                     int target_faces, const CommandContext& ctx) {
  return prepare_file(path, unit, args, target_faces, stderr_progress(ctx));
}

TriangleMesh load_closed_model(const std::string& path, const std::string& unit, const ModelPrepArgs& args) {
  return prepare_file(path, unit, args, 0, {}).mesh;
}

std::string model_name(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace foldkit::cli
