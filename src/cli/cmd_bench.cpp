// foldkit bench unfold | check | corpus — the benchmarks recorded in docs/benchmarks.md.
//   unfold: the issue's model set over N seeds: success rate, median and worst time, hull-area ratio.
//   check:  certified path check vs dense sampling (100 and 1,000 samples) on the same nets.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench_corpus.hpp"
#include "bench_large.hpp"
#include "command_registry.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "bench_stats.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/shape_generators.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit::cli {
namespace {

namespace fs = std::filesystem;

struct BenchModel {
  std::string label;
  TriangleMesh mesh;
};

std::string models_dir(const std::string& given) {
  if (!given.empty()) return given;
  return FOLDKIT_SHARED_MODELS;
}

TriangleMesh load_model(const std::string& path, int faces) {
  TriangleMesh m = prepare_closed_mesh(load_mesh(path), path);
  if (faces > 0 && m.num_faces() > faces) {
    SimplifyOptions so;
    so.target_faces = faces;
    m = simplify_mesh(m, so).mesh;
  }
  return m;
}

// The issue's benchmark set (issue 4).
std::vector<BenchModel> unfold_models(const std::string& dir, const std::string& only) {
  std::vector<BenchModel> out;
  auto want = [&](const std::string& label) { return only.empty() || label.find(only) != std::string::npos; };
  auto add_file = [&](const std::string& label, const std::string& rel, int faces) {
    if (!want(label)) return;
    const std::string path = dir + "/" + rel;
    if (!fs::exists(path)) {
      std::fprintf(stderr, "bench: skipping %s (%s not found)\n", label.c_str(), path.c_str());
      return;
    }
    TriangleMesh m = load_model(path, faces);
    out.push_back({label, std::move(m)});
  };
  const std::string examples = std::string(FOLDKIT_SOURCE_DIR) + "/examples/geometry/l-shape.off";
  if (want("L-shape") && fs::exists(examples)) out.push_back({"L-shape", load_model(examples, 0)});
  if (want("box-48")) out.push_back({"box-48", make_grid_box(2)});
  add_file("bunny-128", "paper/bunny-128.off", 0);
  add_file("sphere", "classic/sphere.off", 0);
  add_file("tripod", "classic/tripod.off", 0);
  add_file("cross", "classic/cross.off", 0);
  add_file("bunny-3674@64", "classic/bunny-3674.obj", 64);
  add_file("bunny-3674@128", "classic/bunny-3674.obj", 128);
  for (const char* organ : {"stomach", "kidney_left", "heart_left_ventricle"})
    for (int f : {150, 200, 250})
      add_file(std::string(organ) + "@" + std::to_string(f), std::string("organs/") + organ + ".obj", f);
  return out;
}

double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct BenchArgs {
  int seeds = 10, jobs = UnfoldOptions{}.jobs;  // the library's defaults, not restated
  double time_limit = UnfoldOptions{}.stop.seconds, widen_slits = UnfoldOptions{}.slit_seconds;
  std::string models, only, path = "linear", json_out, save_nets;
  int repeats = 5;
  bool large = false;  // bench unfold --large
};

void bench_unfold(const BenchArgs& a, CommandContext& ctx) {
  const auto models = unfold_models(models_dir(a.models), a.only);
  std::printf("%-24s %6s %9s %9s %9s %11s %14s\n", "model", "faces", "success", "median s", "worst s", "hull ratio",
              "narrow slits");
  nlohmann::json rows = nlohmann::json::array();
  for (const BenchModel& bm : models) {
    std::vector<double> times, hull, slits_found, slits_kept;
    int ok = 0;
    for (int s = 1; s <= a.seeds; ++s) {
      if (ctx.cancel->requested()) return;
      UnfoldOptions o;
      o.seed = static_cast<std::uint64_t>(s);
      o.jobs = a.jobs;
      o.stop.seconds = a.time_limit;
      o.stop.cancel = ctx.cancel;
      o.slit_seconds = a.widen_slits;
      o.path = fold_path_from_string(a.path);
      const UnfoldResult r = unfold_mesh(bm.mesh, o);
      const bool found = r.status == Outcome::Found;
      ok += found;
      times.push_back(r.seconds);
      if (found) hull.push_back(r.net.quality.at("hull_area_ratio"));
      if (found) slits_found.push_back(r.narrow_slits_found), slits_kept.push_back(r.narrow_slits);
    }
    const double med = percentile(times, 0.5), worst = *std::max_element(times.begin(), times.end());
    const double h = hull.empty() ? 0 : percentile(hull, 0.5);
    // Narrow slits (median over the successful runs): as the search found the net -> as kept.
    const double sf = percentile(slits_found, 0.5), sk = percentile(slits_kept, 0.5);
    std::printf("%-24s %6d %6d/%-2d %9.2f %9.2f %11.3f %7.1f->%-5.1f\n", bm.label.c_str(), bm.mesh.num_faces(), ok,
                a.seeds, med, worst, h, sf, sk);
    std::fflush(stdout);
    rows.push_back({{"model", bm.label},
                    {"faces", bm.mesh.num_faces()},
                    {"successes", ok},
                    {"seeds", a.seeds},
                    {"median_s", med},
                    {"worst_s", worst},
                    {"median_hull_area_ratio", h},
                    {"times_s", times},
                    {"median_narrow_slits_found", sf},
                    {"median_narrow_slits", sk}});
  }
  if (!a.json_out.empty()) write_file_atomic(a.json_out, nlohmann::json{{"unfold", rows}}.dump(2) + "\n");
}

// Nets for the check benchmark: the first certified-free steepest-edge net of each mesh, else
// the unfold search's net, else any net without flat overlaps.
Net bench_net(const TriangleMesh& mesh, CommandContext& ctx) {
  const MeshTopology topo = build_topology(mesh);
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Net net = build_net(mesh, topo, spanning_tree(mesh, topo, {TreeKind::SteepestEdge, seed, -1}));
    if (certify_path(net, FoldPath::Linear).verdict.status == PathVerdict::Status::Free) return net;
  }
  // One worker: the same net on every run and machine, however loaded.
  UnfoldOptions o;
  o.seed = 1;
  o.jobs = 1;
  o.stop = Stop::limits(120);
  o.stop.cancel = ctx.cancel;
  o.polish_seconds = 0;
  return unfold_mesh(mesh, o).net;
}

void bench_check(const BenchArgs& a, CommandContext& ctx) {
  const std::string dir = models_dir(a.models);
  std::vector<BenchModel> models;
  for (int l : {1, 2, 3}) models.push_back({"icosphere", make_icosphere(l)});
  auto add = [&](const std::string& label, const std::string& rel, int faces) {
    const std::string path = dir + "/" + rel;
    if (fs::exists(path)) models.push_back({label, load_model(path, faces)});
  };
  add("sphere", "classic/sphere.off", 0);
  add("bunny-128", "paper/bunny-128.off", 0);
  add("stomach@200", "organs/stomach.obj", 200);
  add("bunny-3674@500", "classic/bunny-3674.obj", 500);
  add("heart_left_ventricle@1000", "organs/heart_left_ventricle.obj", 1000);
  std::printf("CPU ms per check (median of %d), linear path\n", a.repeats);
  std::printf("%-26s %6s %10s %11s %12s %12s %10s %12s %10s\n", "mesh", "faces", "verdict", "certified", "100 samples",
              "1000 samples", "cert/100", "fastest", "fast/100");
  nlohmann::json rows = nlohmann::json::array();
  for (const BenchModel& bm : models) {
    if (ctx.cancel->requested()) return;
    if (!a.only.empty() && bm.label.find(a.only) == std::string::npos) continue;
    const Net net = bench_net(bm.mesh, ctx);
    if (!a.save_nets.empty()) {
      fs::create_directories(a.save_nets);
      write_net_file((fs::path(a.save_nets) / (bm.label + "-" + std::to_string(net.num_faces()) + ".json")).string(),
                     net);
    }
    const CertifyOptions co;
    const ArticulatedNet an = articulated_net_for(net, co);
    // Median and fastest CPU ms over the repeats (the fastest is the least disturbed by other
    // processes on a shared machine).
    auto time_it = [&](auto&& fn, double& fastest) {
      std::vector<double> t;
      for (int r = 0; r < a.repeats; ++r) {
        const double c0 = thread_cpu_seconds();
        fn();
        t.push_back(1e3 * (thread_cpu_seconds() - c0));
      }
      fastest = *std::min_element(t.begin(), t.end());
      return percentile(t, 0.5);
    };
    PathVerdict v;
    double cert_min = 0, s100_min = 0, s1000_min = 0;
    const double cert = time_it([&] { v = certify_path(net, an, FoldPath::Linear, co).verdict; }, cert_min);
    const double s100 = time_it([&] { sample_path(net, an, FoldPath::Linear, 100, co); }, s100_min);
    const double s1000 = time_it([&] { sample_path(net, an, FoldPath::Linear, 1000, co); }, s1000_min);
    std::printf("%-26s %6d %10s %11.2f %12.2f %12.2f %10.2f %10.2f %10.2f\n", bm.label.c_str(), net.num_faces(),
                to_string(v.status), cert, s100, s1000, cert / s100, cert_min, cert_min / s100_min);
    std::fflush(stdout);
    rows.push_back({{"mesh", bm.label},
                    {"faces", net.num_faces()},
                    {"verdict", to_string(v.status)},
                    {"certified_ms", cert},
                    {"sampled_100_ms", s100},
                    {"sampled_1000_ms", s1000},
                    {"certified_fastest_ms", cert_min},
                    {"sampled_100_fastest_ms", s100_min},
                    {"sampled_1000_fastest_ms", s1000_min},
                    {"intervals", v.intervals}});
  }
  if (!a.json_out.empty()) write_file_atomic(a.json_out, nlohmann::json{{"check", rows}}.dump(2) + "\n");
}

CommandRegistrar reg(200, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<BenchArgs>();
  auto* bench = app.add_subcommand("bench", "Benchmarks (figures recorded in docs/benchmarks.md)");
  bench->require_subcommand(1);
  auto* u = bench->add_subcommand("unfold", "Unfold the benchmark models over several seeds");
  u->add_option("--seeds", a->seeds, "Seeds per model")->capture_default_str();
  u->add_option("--jobs", a->jobs, "Worker threads per run")->capture_default_str();
  u->add_option("--time-limit", a->time_limit, "Seconds per run")->capture_default_str();
  u->add_option("--widen-slits", a->widen_slits, "Seconds per run for widening narrow slits (unfold --widen-slits)")
      ->capture_default_str();
  u->add_option("--path", a->path, "linear or uniform")
      ->check(CLI::IsMember({"linear", "uniform"}))
      ->capture_default_str();
  u->add_option("--only", a->only, "Only models whose label contains this");
  u->add_option("--models", a->models, "Folder of the shared test models (default: ../shared/models)");
  u->add_option("--json", a->json_out, "Also write the figures as JSON here");
  // --large (issue 19): the detailed-model table, each run in its own process for its peak memory.
  auto large = std::make_shared<BenchLargeArgs>();
  u->add_flag("--large", a->large,
              "The detailed models (three organs, bunny-3674, six atlas organs) at 500/1,000/2,000 faces: "
              "successes, median/worst s, nets evaluated, peak MiB per run");
  u->add_option("--sizes", large->sizes, "With --large: face counts to simplify to")
      ->delimiter(',')
      ->capture_default_str();
  u->add_option("--max-evaluations", large->max_evaluations,
                "With --large: also stop a run after this many nets (with --jobs 1, for profiling)");
  u->add_flag(
      "--in-process", large->in_process,
      "With --large: run in this process, not a child per run (for profilers; peak memory is then not per run)");
  u->callback([a, large, u, &ctx] {
    if (!a->large) return bench_unfold(*a, ctx);
    BenchLargeArgs l = *large;
    // The small table's default of 10 seeds is too long at 2,000 faces: 5 unless given.
    l.seeds = u->count("--seeds") ? a->seeds : 5;
    l.jobs = a->jobs;
    l.time_limit = a->time_limit;
    l.widen_slits = a->widen_slits;
    l.models = a->models;
    l.only = a->only;
    l.path = a->path;
    l.json_out = a->json_out;
    bench_unfold_large(l, ctx);
  });
  auto* c = bench->add_subcommand("check", "Certified check vs dense sampling on the same nets");
  c->add_option("--repeats", a->repeats, "Timed repeats per figure")->capture_default_str();
  c->add_option("--only", a->only, "Only meshes whose label contains this");
  c->add_option("--save-nets", a->save_nets,
                "Also write the measured nets into this folder (re-check them with foldkit check)");
  c->add_option("--models", a->models, "Folder of the shared test models (default: ../shared/models)");
  c->add_option("--json", a->json_out, "Also write the figures as JSON here");
  c->callback([a, &ctx] { bench_check(*a, ctx); });
  add_bench_corpus(bench, ctx);
});

}  // namespace
}  // namespace foldkit::cli
