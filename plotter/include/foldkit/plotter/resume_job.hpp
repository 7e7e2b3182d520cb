// Resuming an interrupted job (cable pulled, Ctrl-C): what to send so the plotter carries on
// right after the last command it received whole, without repeating any stroke. The set-up
// (mat, cut area, registration-mark search) and the tool in force are sent again, then a
// tool-up move to where the tool was, then the rest of the job.
#pragma once

#include <cstddef>

#include "foldkit/plotter/encoded_job.hpp"

namespace foldkit::plotter {

struct ResumedJob {
  EncodedJob job;          // what to send now (spans point into job.bytes)
  std::size_t from = 0;    // offset in the original job where the rest starts
  std::size_t prefix = 0;  // bytes of job.bytes sent before the rest (set-up, tool, move)
  // The offset in the original job that offset `resumed` of job.bytes stands for.
  std::size_t original_offset(std::size_t resumed) const {
    return resumed <= prefix ? from : from + (resumed - prefix);
  }
};

// `delivered`: the end of the last command the plotter received whole (SendError::delivered()),
// 0 to start over. Throws UsageError if it lies beyond the job or not at a command boundary.
ResumedJob resume_job(const EncodedJob& job, std::size_t delivered);

}  // namespace foldkit::plotter
