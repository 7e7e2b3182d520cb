// The bytes of a job for one sheet, plus which byte ranges belong to which layout path so that
// a failure while sending can name the path it interrupted.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foldkit/plotter/layout_document.hpp"

namespace foldkit::plotter {

enum class Protocol { Gpgl, Hpgl };

struct PathSpan {
  std::size_t begin = 0, end = 0;  // byte offsets [begin, end) in EncodedJob::bytes
  int planned_index = 0;           // position in PlannedJob::paths
  int source_path = 0;             // index of the path in the layout page
  PathOp op = PathOp::Cut;
  // The commands that set this path's tool up from scratch (GPGL: `J`, `!`, `FX`, ...; HPGL:
  // `SP`, `VS`, `FS`): a resumed job sends them before continuing inside or at this path.
  std::string tool_commands;
};

struct EncodedJob {
  Protocol protocol = Protocol::Gpgl;
  std::string bytes;
  std::vector<PathSpan> spans;  // in byte order
  int page_number = 0, page_index = 0;
  // [0, setup_end): set-up (mat, cut area, registration-mark search; HPGL `IN;`), re-sent by a
  // resumed job. [end_begin, size): end of job, which lifts the tool and parks it; the sender
  // also sends it after a Ctrl-C.
  std::size_t setup_end = 0, end_begin = 0;

  // The span containing byte `offset`, or nullptr (set-up or end-of-job bytes).
  const PathSpan* span_at(std::size_t offset) const;
  std::string park_commands() const { return bytes.substr(end_begin); }
};

}  // namespace foldkit::plotter
