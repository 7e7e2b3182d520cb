// `foldkit bench unfold --large` (issue 19): detailed models (the three organs and the Stanford
// bunny of ../shared/models, simplified by foldkit's own simplify to 500, 1,000 and 2,000 faces,
// and the six anatomy-atlas organs, prepared as `unfold --faces N` prepares them: wrapped into
// one shell, then simplified) over several seeds: successes, median and worst seconds, nets
// evaluated and peak memory. `--only` picks rows by label ("atlas", "bunny-3674@2000").
//
// Each run is unfolded in a child process (fork) and its peak resident set is read from
// wait4's rusage, so one run's peak is never attributed to another (ru_maxrss of a long-lived
// process only ever grows).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "command_registry.hpp"

namespace foldkit::cli {

struct BenchLargeArgs {
  std::vector<int> sizes{500, 1000, 2000};
  int seeds = 5, jobs = 2;
  double time_limit = 60;
  double widen_slits = 0.5;
  std::int64_t max_evaluations = 0;  // > 0: also stop after this many nets (profiling with --jobs 1)
  bool in_process = false;           // no child process (profilers; peak memory then not per run)
  std::string models, only, path = "linear", json_out;
};

void bench_unfold_large(const BenchLargeArgs& a, CommandContext& ctx);

}  // namespace foldkit::cli
