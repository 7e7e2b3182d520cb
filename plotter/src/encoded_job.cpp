#include "foldkit/plotter/encoded_job.hpp"

namespace foldkit::plotter {

const PathSpan* EncodedJob::span_at(std::size_t offset) const {
  for (const PathSpan& s : spans)
    if (offset >= s.begin && offset < s.end) return &s;
  return nullptr;
}

}  // namespace foldkit::plotter
