#include "foldkit/learn/foldability_score.hpp"

#include "foldkit/fold/certify_path.hpp"

namespace foldkit {

FoldabilityScore score_foldability(const Net& net, FoldPath path, const FoldabilityScoreOptions& o) {
  CertifyOptions co;
  co.stop_at_first_collision = false;
  co.max_colliding_pairs = o.max_colliding_pairs;
  co.stop = o.stop;
  const CertifyResult r = certify_path(net, path, co);
  FoldabilityScore s;
  s.verdict = r.verdict;
  if (r.verdict.status == PathVerdict::Status::Free) s.score = 1.0;
  else if (!r.flat_overlaps.empty()) s.score = 0.0;
  else s.score = 0.5 / (1.0 + std::max(1, r.verdict.colliding_pairs));
  return s;
}

}  // namespace foldkit
