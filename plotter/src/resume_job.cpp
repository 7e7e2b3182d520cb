#include "foldkit/plotter/resume_job.hpp"

#include <string_view>

#include "foldkit/error.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

namespace foldkit::plotter {

namespace {

// The tool-up move that puts the tool where the last move/draw command in [begin, end) left it.
std::string move_to_last_position(const EncodedJob& job, std::size_t begin, std::size_t end) {
  const bool is_gpgl = job.protocol == Protocol::Gpgl;
  const char terminator = is_gpgl ? gpgl::kEtx : ';';
  const std::string_view bytes(job.bytes);
  std::string_view last;
  std::size_t pos = begin;
  while (pos < end) {
    std::size_t stop = bytes.find(terminator, pos);
    if (stop == std::string_view::npos || stop >= end) stop = end;
    const std::string_view command = bytes.substr(pos, stop - pos);
    const bool motion = is_gpgl ? command.starts_with("M") || command.starts_with("D")
                                : command.starts_with("PU") || command.starts_with("PD");
    if (motion) last = command;
    pos = stop + 1;
  }
  if (last.empty()) return {};
  // The last "a,b" pair of the command's numbers.
  const std::size_t second = last.rfind(',');
  if (second == std::string_view::npos) return {};
  const std::size_t first = last.substr(0, second).find_last_of(",MDU");
  const std::string_view pair = last.substr(first + 1);
  // Appended part by part: GCC 12 warns falsely (-Wrestrict) on `"M" + std::string`.
  std::string move = is_gpgl ? "M" : "PU";
  move += pair;
  move += is_gpgl ? gpgl::kEtx : ';';
  return move;
}

}  // namespace

ResumedJob resume_job(const EncodedJob& job, std::size_t delivered) {
  const char terminator = job.protocol == Protocol::Gpgl ? gpgl::kEtx : ';';
  if (delivered > job.bytes.size())
    throw UsageError("resume point " + std::to_string(delivered) + " lies beyond the job's " +
                     std::to_string(job.bytes.size()) + " bytes");
  if (delivered > 0 && job.bytes[delivered - 1] != terminator)
    throw UsageError("resume point " + std::to_string(delivered) + " is not at the end of a command");
  ResumedJob r;
  if (delivered <= job.setup_end) {  // nothing of the drawing reached the plotter yet
    r.job = job;
    return r;
  }
  const std::string setup = job.bytes.substr(0, job.setup_end);
  std::string prefix;
  if (delivered >= job.end_begin) {
    // Every stroke is done; only (the rest of) the end of job is left. No set-up: it would
    // start a registration-mark search for nothing.
    r.from = delivered;
  } else {
    const PathSpan* at = nullptr;  // the path being sent at `delivered`, or the next one
    for (const PathSpan& s : job.spans)
      if (s.end > delivered) {
        at = &s;
        break;
      }
    if (!at) {
      r.from = job.end_begin;
      prefix = setup;
    } else if (delivered <= at->begin) {  // between paths (maybe inside a tool change)
      r.from = at->begin;
      prefix = setup + at->tool_commands;
    } else {
      r.from = delivered;
      prefix = setup + at->tool_commands + move_to_last_position(job, at->begin, delivered);
    }
  }
  r.prefix = prefix.size();
  EncodedJob& out = r.job;
  out.protocol = job.protocol;
  out.page_number = job.page_number;
  out.page_index = job.page_index;
  out.bytes = prefix + job.bytes.substr(r.from);
  out.setup_end = r.from >= job.end_begin ? 0 : setup.size();
  auto map = [&](std::size_t original) { return original <= r.from ? r.prefix : r.prefix + (original - r.from); };
  for (const PathSpan& s : job.spans) {
    if (s.end <= r.from) continue;
    PathSpan n = s;
    // A path cut in two starts at its tool-up move in the prefix.
    n.begin = s.begin < r.from ? setup.size() + s.tool_commands.size() : map(s.begin);
    n.end = map(s.end);
    out.spans.push_back(n);
  }
  out.end_begin = map(job.end_begin);
  return r;
}

}  // namespace foldkit::plotter
