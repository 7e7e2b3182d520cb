// APPT, the average path planning time of Hao, Kim & Lien 2018 (section 5.1, Table 2): unfold
// a model into `nets` valid nets, plan each one's folding `plans` times, average the planning
// times — once for arbitrary valid nets (genetic unfolder with f only, stopping at the first
// valid net) and once for optimised nets (the enhanced unfolder with learned targets).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foldkit/learn/genetic_unfolder.hpp"
#include "foldkit/learn/hypothesis_fitness.hpp"
#include "foldkit/learn/plan_folding.hpp"

namespace foldkit {

struct ApptOptions {
  int nets = 40;
  int plans = 10;
  std::uint64_t seed = 1;
  GeneticOptions genetic;      // unfolder settings for both kinds (seed, stop_when_valid set here)
  PlanOptions plan;            // per plan (plan.stop.seconds); a timed-out plan counts with the time limit
  HypothesisParams optimised;  // learned targets for the optimised nets
  Stop stop;                   // cancel: checked before each net and plan (and passed to them)
};

struct ApptRow {
  std::string kind;         // "arbitrary" or "optimised"
  int nets = 0;             // valid nets planned
  int unfold_failures = 0;  // unfolder runs that gave no valid net (skipped)
  int plans = 0;
  int timeouts = 0;             // plans that hit the time limit (counted at the limit)
  int straight_line = 0;        // plans solved by the straight line (linearly foldable nets)
  double appt_s = 0;            // mean planning time over all plans
  double mean_foldability = 0;  // mean f* over all plans (0 for timeouts)
  double unfold_seconds = 0;
};

struct ApptResult {
  int dof = 0;  // hinges = faces - 1
  ApptRow arbitrary, optimised;
  double speedup = 0;                // arbitrary.appt_s / optimised.appt_s
  Outcome outcome = Outcome::Found;  // Found: measured; Cancelled: options.stop ended it (rows so far)
};

ApptResult measure_appt(const TriangleMesh& mesh, const ApptOptions& options, const ProgressCallback& progress = {});

}  // namespace foldkit
