// Where an interrupted cut got to, kept in a small JSON file (format "foldkit-cut-resume",
// written atomically after every chunk) so that resuming sends nothing twice. The state is tied
// to the exact bytes: a fingerprint of the layout and of the encoded jobs, so that a changed
// layout or other options are refused rather than resumed into.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "foldkit/plotter/encoded_job.hpp"

namespace foldkit::plotter {

struct ResumeState {
  std::string layout_hash, jobs_hash;
  std::vector<int> pages_done;  // 0-based
  int page = -1;                // page being sent (0-based), -1: none started
  std::size_t delivered = 0;    // bytes of that page's job the plotter received whole
};

// Fingerprints (FNV-1a, 16 hex digits) of the layout file's text and of the jobs made from it.
std::string layout_fingerprint(std::string_view layout_text);
std::string jobs_fingerprint(const std::vector<EncodedJob>& jobs);

// The resume file's text; `reached` says in words where the job stopped (resume_position_text).
std::string resume_state_json(const ResumeState& state, const std::string& layout_path, const std::string& reached);

// Reads a resume file. Throws InputError when it is no foldkit resume file or is broken.
ResumeState read_resume_state(const std::string& path);

// "page 2, inside path 7 (cut, #3 of 40 in cut order)": where byte `delivered` of `job` lies.
std::string resume_position_text(const EncodedJob& job, std::size_t delivered);

}  // namespace foldkit::plotter
