#include "bench_corpus.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit::cli {
namespace {

namespace fs = std::filesystem;

struct CorpusArgs {
  std::string models, only, json_out;
  int faces = 200, max_pieces = 8, jobs = UnfoldOptions{}.jobs;  // faces and pieces: make's choice
  double time_limit = UnfoldOptions{}.stop.seconds;
  std::uint64_t seed = UnfoldOptions{}.seed;
};

struct CorpusModel {
  std::string rel;   // path under the models folder
  std::string unit;  // "" = the loader's default for the format
};

// Every mesh file of the corpus folders, sorted; the glTF samples other than the Duck are
// one-box test files and stay out.
std::vector<CorpusModel> corpus_models(const std::string& dir) {
  std::vector<CorpusModel> out;
  for (const char* sub : {"organs", "atlas", "classic", "paper"}) {
    if (!fs::is_directory(fs::path(dir) / sub)) continue;
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(fs::path(dir) / sub)) {
      std::string ext = e.path().extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
      if (ext == ".obj" || ext == ".off" || ext == ".ply" || ext == ".stl" || ext == ".glb" || ext == ".gltf")
        files.push_back(std::string(sub) + "/" + e.path().filename().string());
    }
    std::sort(files.begin(), files.end());
    for (const std::string& f : files)
      // ATTRIBUTION.md: this one file was written in millimetres, not the glTF metre.
      out.push_back({f, f == "organs/stomach_unindexed.glb" ? "mm" : ""});
  }
  if (fs::exists(fs::path(dir) / "gltf/Duck/glTF-Binary/Duck.glb"))
    out.push_back({"gltf/Duck/glTF-Binary/Duck.glb", ""});
  return out;
}

std::string defects(const PreparedModel& p) {
  std::string s;
  auto add = [&](long long n, const char* what) {
    if (n == 0) return;
    if (!s.empty()) s += ", ";
    s += std::to_string(n) + " " + what;
  };
  add(p.part_count > 1 ? p.part_count : 0, "parts");
  add(p.input.boundary_edges, "boundary edges");
  add(p.input.non_manifold_edges, "non-manifold edges");
  add(p.part_self_intersections, "crossing pairs");
  return s.empty() ? "none" : s;
}

void run_corpus(const CorpusArgs& a, CommandContext& ctx) {
  const std::string dir = a.models.empty() ? std::string(FOLDKIT_SHARED_MODELS) : a.models;
  std::printf("%-32s %7s %-40s %-8s %5s %9s %6s %7s %8s %6s %-14s\n", "model", "faces", "defects (in the part folded)",
              "repair", "fold", "hausdorff", "angle", "prep s", "unfold s", "pieces", "verdict");
  nlohmann::json rows = nlohmann::json::array();
  int found_single = 0, total = 0;
  for (const CorpusModel& m : corpus_models(dir)) {
    if (ctx.cancel->requested()) return;
    if (!a.only.empty() && m.rel.find(a.only) == std::string::npos) continue;
    ++total;
    const std::string path = dir + "/" + m.rel;
    nlohmann::json row = {{"model", m.rel}};
    try {
      const auto t0 = std::chrono::steady_clock::now();
      LoadOptions lo;
      if (!m.unit.empty()) lo.unit_mm = unit_to_mm(m.unit);
      TriangleMesh raw = load_mesh(path, lo);
      raw.name = fs::path(path).stem().string();
      PrepareOptions po;
      po.target_faces = a.faces;
      const PreparedModel p = prepare_model(raw, path, po);
      const double prep_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      UnfoldOptions uo;
      uo.seed = a.seed;
      uo.jobs = a.jobs;
      uo.stop.seconds = a.time_limit;
      uo.stop.cancel = ctx.cancel;
      UnfoldResult u = unfold_mesh(p.mesh, uo);
      double unfold_s = u.seconds;
      if (u.status != Outcome::Found && a.max_pieces > 1 && !ctx.cancel->requested()) {
        uo.max_pieces = a.max_pieces;  // the fewest pieces that each fold, as `unfold --max-pieces`
        u = unfold_mesh(p.mesh, uo);
        unfold_s += u.seconds;
      }
      const bool found = u.status == Outcome::Found;
      found_single += found && !u.split_into_pieces;
      const std::string verdict = found ? std::string("certified ") + to_string(u.verdict.status) : "not found";
      std::printf("%-32s %7d %-40s %-8s %5d %8.2f%% %6.1f %7.1f %8.1f %6d %-14s\n", m.rel.c_str(), raw.num_faces(),
                  defects(p).c_str(), p.wrapped ? "wrapped" : "kept", p.mesh.num_faces(), 100 * p.shape_error.symmetric,
                  p.min_angle_deg, prep_s, unfold_s, u.pieces, verdict.c_str());
      row.update({{"input_faces", raw.num_faces()},
                  {"parts", p.part_count},
                  {"parts_folded", p.parts},
                  {"boundary_edges", p.input.boundary_edges},
                  {"non_manifold_edges", p.input.non_manifold_edges},
                  {"self_intersections_in_part", p.part_self_intersections},
                  {"wrapped", p.wrapped},
                  {"faces", p.mesh.num_faces()},
                  {"hausdorff", p.shape_error.symmetric},
                  {"min_angle_deg", p.min_angle_deg},
                  {"prepare_s", prep_s},
                  {"unfold_s", unfold_s},
                  {"status", to_string(u.status)},
                  {"pieces", u.pieces},
                  {"split_into_pieces", u.split_into_pieces},
                  {"verdict", to_string(u.verdict.status)},
                  {"nets", u.evaluations},
                  {"notes", p.notes}});
    } catch (const std::exception& e) {
      std::printf("%-32s error: %s\n", m.rel.c_str(), e.what());
      row["error"] = e.what();
    }
    std::fflush(stdout);
    rows.push_back(row);
  }
  std::printf("%d of %d models: one certified linearly foldable net\n", found_single, total);
  if (!a.json_out.empty()) write_file_atomic(a.json_out, nlohmann::json{{"corpus", rows}}.dump(2) + "\n");
}

}  // namespace

void add_bench_corpus(CLI::App* bench, CommandContext& ctx) {
  auto a = std::make_shared<CorpusArgs>();
  auto* c = bench->add_subcommand("corpus", "Every shared model through prepare (repair auto) and a certified unfold");
  c->add_option("--faces", a->faces, "Face count to simplify to")->capture_default_str();
  c->add_option("--max-pieces", a->max_pieces, "Pieces allowed when no single net folds")->capture_default_str();
  c->add_option("--time-limit", a->time_limit, "Seconds per unfold run")->capture_default_str();
  c->add_option("--jobs", a->jobs, "Worker threads per run")->capture_default_str();
  c->add_option("--seed", a->seed, "Seed of every search")->capture_default_str();
  c->add_option("--only", a->only, "Only models whose path contains this");
  c->add_option("--models", a->models, "Folder of the shared test models (default: ../shared/models)");
  c->add_option("--json", a->json_out, "Also write the table as JSON here");
  c->callback([a, &ctx] { run_corpus(*a, ctx); });
}

}  // namespace foldkit::cli
