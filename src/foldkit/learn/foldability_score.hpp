// The expensive evaluator f* of the learning loop for the linear and uniform paths: a certified
// path check (fold/certify_path.hpp) turned into a score CMA-ES can rank.
//   1                        the path is proven free (linearly / uniformly foldable)
//   0.5 / (1 + pairs)        the path collides (or cannot be certified): fewer distinct
//                            colliding face pairs score higher
//   0                        the flat layout itself overlaps (not a valid net)
#pragma once

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"

namespace foldkit {

struct FoldabilityScoreOptions {
  int max_colliding_pairs = 500;      // stop counting after this many pairs (bounds the check's time)
  Stop stop = CertifyOptions{}.stop;  // the certified check's (budget: intervals)
};

struct FoldabilityScore {
  double score = 0;
  PathVerdict verdict;  // colliding_pairs counts distinct pairs (up to the limit)
};

FoldabilityScore score_foldability(const Net& net, FoldPath path, const FoldabilityScoreOptions& options = {});

}  // namespace foldkit
