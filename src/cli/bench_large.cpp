#include "bench_large.hpp"

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench_stats.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"
#include "foldkit/unfold/unfold.hpp"

namespace foldkit::cli {
namespace {

namespace fs = std::filesystem;

// What a child sends back through its pipe (plain bytes: same binary on both ends).
struct RunOutcome {
  int found = 0;       // status Found and the fresh certified verdict Free
  double seconds = 0;  // UnfoldResult::seconds (the search's own wall clock)
  std::int64_t evaluations = 0;
  std::int64_t restarts = 0;
  int ok = 0;  // the child ran to the end and wrote this
};

struct RunMeasure {
  RunOutcome out;
  double peak_mib = 0;  // the child's ru_maxrss
  double cpu_s = 0;     // the child's user + system time
};

double seconds_of(const timeval& tv) { return tv.tv_sec + 1e-6 * tv.tv_usec; }

RunOutcome unfold_once(const TriangleMesh& mesh, const BenchLargeArgs& a, std::uint64_t seed, CommandContext& ctx) {
  UnfoldOptions o;
  o.seed = seed;
  o.jobs = a.jobs;
  o.stop.seconds = a.time_limit;
  o.stop.budget = a.max_evaluations;
  o.stop.cancel = ctx.cancel;
  o.slit_seconds = a.widen_slits;
  o.path = fold_path_from_string(a.path);
  const UnfoldResult r = unfold_mesh(mesh, o);
  RunOutcome out;
  // unfold_mesh's verdict is a fresh full certified check of the final net.
  out.found = r.status == Outcome::Found && r.verdict.status == PathVerdict::Status::Free;
  out.seconds = r.seconds;
  out.evaluations = r.evaluations;
  out.restarts = r.restarts;
  out.ok = 1;
  return out;
}

// One run in a child process: its own address space, so wait4's ru_maxrss is this run's peak
// alone. The bench process is single-threaded when it forks (the search's threads live and die
// in the child). The figure includes what the child inherits (the bench's own few MiB).
RunMeasure run_in_child(const TriangleMesh& mesh, const BenchLargeArgs& a, std::uint64_t seed, CommandContext& ctx) {
  RunMeasure m;
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("bench: pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    close(fd[0]);
    RunOutcome out;
    try {
      out = unfold_once(mesh, a, seed, ctx);
    } catch (...) {
      out.ok = 0;
    }
    const char* p = reinterpret_cast<const char*>(&out);
    size_t left = sizeof out;
    while (left > 0) {
      const ssize_t w = write(fd[1], p, left);
      if (w <= 0) break;
      p += w;
      left -= static_cast<size_t>(w);
    }
    close(fd[1]);
    _exit(0);  // no destructors or atexit handlers of the parent's state
  }
  close(fd[1]);
  char* p = reinterpret_cast<char*>(&m.out);
  size_t got = 0;
  while (got < sizeof m.out) {
    const ssize_t r = read(fd[0], p + got, sizeof m.out - got);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    got += static_cast<size_t>(r);
  }
  close(fd[0]);
  if (got != sizeof m.out) m.out = RunOutcome{};
  int status = 0;
  rusage ru{};
  while (wait4(pid, &status, 0, &ru) < 0 && errno == EINTR) {
  }
  m.peak_mib = static_cast<double>(ru.ru_maxrss) / 1024.0;  // Linux: KiB
  m.cpu_s = seconds_of(ru.ru_utime) + seconds_of(ru.ru_stime);
  return m;
}

RunMeasure run_here(const TriangleMesh& mesh, const BenchLargeArgs& a, std::uint64_t seed, CommandContext& ctx) {
  RunMeasure m;
  rusage before{}, after{};
  getrusage(RUSAGE_SELF, &before);
  m.out = unfold_once(mesh, a, seed, ctx);
  getrusage(RUSAGE_SELF, &after);
  m.peak_mib = static_cast<double>(after.ru_maxrss) / 1024.0;  // process peak so far, not per run
  m.cpu_s = seconds_of(after.ru_utime) + seconds_of(after.ru_stime) - seconds_of(before.ru_utime) -
            seconds_of(before.ru_stime);
  return m;
}

// A model of the table and how `unfold MODEL --faces N` prepares it.
struct Source {
  const char* label;
  const char* rel;
  bool atlas;  // an anatomy-atlas GLB (metres, several parts, open, self-intersecting): prepare_model wraps it
};

constexpr Source kSources[] = {{"stomach", "organs/stomach.obj", false},
                               {"kidney_left", "organs/kidney_left.obj", false},
                               {"heart_left_ventricle", "organs/heart_left_ventricle.obj", false},
                               {"bunny-3674", "classic/bunny-3674.obj", false},
                               {"atlas-kidney", "atlas/VH_M_Kidney_R.glb", true},
                               {"atlas-heart", "atlas/VH_F_Heart.glb", true},
                               {"atlas-spleen", "atlas/VH_M_Spleen.glb", true},
                               {"atlas-pancreas", "atlas/VH_F_Pancreas.glb", true},
                               {"atlas-bladder", "atlas/VH_F_Urinary_Bladder.glb", true},
                               {"atlas-uterus", "atlas/VH_F_Uterus.glb", true}};

// The model at `size` faces, prepared as `unfold --faces size` would: a clean closed mesh (the
// shared organs, the bunny) simplified by foldkit's own simplify, an atlas organ through
// prepare_model (its parts wrapped into one shell at that size's detail, then simplified).
TriangleMesh prepared_at(const Source& src, const TriangleMesh& loaded, int size, const std::string& path) {
  if (src.atlas) {
    PrepareOptions po;
    po.target_faces = size;
    return prepare_model(loaded, path, po).mesh;
  }
  TriangleMesh mesh = loaded;
  if (loaded.num_faces() > size) {
    SimplifyOptions so;
    so.target_faces = size;
    mesh = simplify_mesh(loaded, so).mesh;
  }
  return mesh;
}

// Runs one model at one size over the seeds; prints its row and returns it as JSON.
nlohmann::json measure_row(const std::string& label, const TriangleMesh& mesh, const BenchLargeArgs& a,
                           CommandContext& ctx) {
  std::vector<double> times, nets, peaks, cpus;
  int ok = 0;
  for (int s = 1; s <= a.seeds; ++s) {
    if (ctx.cancel->requested()) return nullptr;
    const RunMeasure m = a.in_process ? run_here(mesh, a, static_cast<std::uint64_t>(s), ctx)
                                      : run_in_child(mesh, a, static_cast<std::uint64_t>(s), ctx);
    if (!m.out.ok) std::fprintf(stderr, "bench: %s seed %d: the run failed\n", label.c_str(), s);
    ok += m.out.found;
    // A failed run counts at the time limit: the table must not look faster for it.
    times.push_back(m.out.ok ? m.out.seconds : a.time_limit);
    nets.push_back(static_cast<double>(m.out.evaluations));
    peaks.push_back(m.peak_mib);
    cpus.push_back(m.cpu_s);
  }
  const double med = percentile(times, 0.5), worst = *std::max_element(times.begin(), times.end());
  const double med_nets = percentile(nets, 0.5), peak = *std::max_element(peaks.begin(), peaks.end());
  const double med_cpu = percentile(cpus, 0.5);
  std::printf("%-28s %6d %6d/%-2d %9.2f %9.2f %12.0f %9.1f %9.2f\n", label.c_str(), mesh.num_faces(), ok, a.seeds, med,
              worst, med_nets, peak, med_cpu);
  std::fflush(stdout);
  return {{"model", label},
          {"faces", mesh.num_faces()},
          {"successes", ok},
          {"seeds", a.seeds},
          {"median_s", med},
          {"worst_s", worst},
          {"median_nets", med_nets},
          {"peak_mib", peak},
          {"median_cpu_s", med_cpu},
          {"times_s", times},
          {"nets", nets},
          {"peaks_mib", peaks},
          {"cpu_s", cpus},
          {"time_limit_s", a.time_limit},
          {"jobs", a.jobs},
          {"per_run_peak", !a.in_process}};
}

}  // namespace

void bench_unfold_large(const BenchLargeArgs& a, CommandContext& ctx) {
  const std::string dir = a.models.empty() ? std::string(FOLDKIT_SHARED_MODELS) : a.models;
  std::printf("%-28s %6s %9s %9s %9s %12s %9s %9s\n", "model", "faces", "success", "median s", "worst s", "nets",
              "peak MiB", "cpu s");
  nlohmann::json rows = nlohmann::json::array();
  for (const Source& src : kSources) {
    const std::string path = dir + "/" + src.rel;
    bool loaded = false;
    TriangleMesh full;
    for (int size : a.sizes) {
      const std::string label = std::string(src.label) + "@" + std::to_string(size);
      if (!a.only.empty() && label.find(a.only) == std::string::npos) continue;
      if (ctx.cancel->requested()) return;
      if (!loaded) {
        if (!fs::exists(path)) {
          std::fprintf(stderr, "bench: skipping %s (%s not found)\n", src.label, path.c_str());
          break;
        }
        LoadOptions lo;
        if (src.atlas) lo.unit_mm = 1000;  // glTF is in metres
        full = src.atlas ? load_mesh(path, lo) : prepare_closed_mesh(load_mesh(path), path);
        loaded = true;
      }
      nlohmann::json row = measure_row(label, prepared_at(src, full, size, path), a, ctx);
      if (row.is_null()) return;
      rows.push_back(std::move(row));
    }
  }
  std::printf(
      "nets: median nets evaluated; peak MiB: the largest per-run peak resident set%s; cpu s: median CPU "
      "time of a run\n",
      a.in_process ? " (in-process: the process's peak so far, not per run)" : " (each run in its own process)");
  if (!a.json_out.empty()) write_file_atomic(a.json_out, nlohmann::json{{"unfold_large", rows}}.dump(2) + "\n");
}

}  // namespace foldkit::cli
