#include "foldkit/learn/measure_appt.hpp"

#include "foldkit/error.hpp"
#include "foldkit/learn/learn_unfolder.hpp"

namespace foldkit {

ApptResult measure_appt(const TriangleMesh& mesh, const ApptOptions& o, const ProgressCallback& progress) {
  if (o.nets < 1 || o.plans < 1) throw UsageError("appt: nets and plans must be at least 1");
  const MeshTopology topo = build_topology(mesh, mesh.name);
  ApptResult res;
  res.dof = mesh.num_faces() - 1;
  auto run = [&](bool optimised, ApptRow& row) {
    row.kind = optimised ? "optimised" : "arbitrary";
    double sum_t = 0, sum_f = 0;
    for (int i = 0; i < o.nets; ++i) {
      if (o.stop.cancelled()) return res.outcome = Outcome::Cancelled, void();
      GeneticOptions g = o.genetic;
      g.seed = mix_seed(mix_seed(o.seed, optimised ? 2 : 1), i);
      g.stop.cancel = o.stop.cancel;
      g.stop_when_valid = !optimised;  // an arbitrary valid net: the first one found
      const GeneticResult r = optimised ? enhanced_unfold(mesh, topo, o.optimised, g) : genetic_unfold(mesh, topo, g);
      row.unfold_seconds += r.seconds;
      if (!r.valid) {
        ++row.unfold_failures;
        continue;
      }
      ++row.nets;
      for (int j = 0; j < o.plans; ++j) {
        if (o.stop.cancelled()) return res.outcome = Outcome::Cancelled, void();
        PlanOptions po = o.plan;
        po.seed = mix_seed(g.seed, j);
        po.stop.cancel = o.stop.cancel;
        const PlanResult p = plan_folding(r.net, po);
        ++row.plans;
        if (p.status == PlanResult::Status::Timeout) ++row.timeouts;
        if (p.status == PlanResult::Status::StraightLine) ++row.straight_line;
        sum_t += p.solved() ? p.plan_seconds : o.plan.stop.seconds;
        sum_f += p.foldability;
      }
      report(progress, "appt", double(i + 1) / o.nets,
             row.kind + " net " + std::to_string(i + 1) + "/" + std::to_string(o.nets) + ": APPT so far " +
                 std::to_string(row.plans ? sum_t / row.plans : 0) + " s");
    }
    row.appt_s = row.plans ? sum_t / row.plans : 0;
    row.mean_foldability = row.plans ? sum_f / row.plans : 0;
  };
  run(false, res.arbitrary);
  if (res.outcome != Outcome::Cancelled) run(true, res.optimised);
  res.speedup = res.optimised.appt_s > 0 ? res.arbitrary.appt_s / res.optimised.appt_s : 0;
  return res;
}

}  // namespace foldkit
