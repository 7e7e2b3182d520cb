#include "foldkit/plotter/resume_state.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit::plotter {

namespace {

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 1469598103934665603ull) {
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

std::string layout_fingerprint(std::string_view layout_text) { return hex(fnv1a(layout_text)); }

std::string jobs_fingerprint(const std::vector<EncodedJob>& jobs) {
  std::uint64_t h = fnv1a(std::to_string(jobs.size()));
  for (const EncodedJob& j : jobs) h = fnv1a(j.bytes, fnv1a(std::to_string(j.page_number), h));
  return hex(h);
}

std::string resume_state_json(const ResumeState& s, const std::string& layout_path, const std::string& reached) {
  nlohmann::json j;
  j["format"] = "foldkit-cut-resume";
  j["version"] = 1;
  j["layout"] = std::filesystem::absolute(layout_path).string();
  j["layout_hash"] = s.layout_hash;
  j["jobs_hash"] = s.jobs_hash;
  j["pages_done"] = nlohmann::json::array();
  for (int p : s.pages_done) j["pages_done"].push_back(p + 1);
  j["page"] = s.page + 1;
  j["delivered_bytes"] = s.delivered;
  j["reached"] = reached;
  return j.dump(2) + "\n";
}

ResumeState read_resume_state(const std::string& path) {
  ResumeState s;
  try {
    const auto j = nlohmann::json::parse(read_file(path, 1 << 20));
    if (j.at("format") != "foldkit-cut-resume" || j.at("version") != 1)
      throw InputError(path, "not a foldkit resume file");
    s.layout_hash = j.at("layout_hash").get<std::string>();
    s.jobs_hash = j.at("jobs_hash").get<std::string>();
    for (const auto& p : j.at("pages_done")) s.pages_done.push_back(p.get<int>() - 1);
    s.page = j.at("page").get<int>() - 1;
    s.delivered = j.at("delivered_bytes").get<std::size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("broken resume file: ") + e.what());
  }
  return s;
}

std::string resume_position_text(const EncodedJob& job, std::size_t delivered) {
  std::string s = "page " + std::to_string(job.page_number + 1) + ", ";
  if (delivered <= job.setup_end) return s + "before the first path";
  if (delivered >= job.end_begin) return s + "after the last path";
  for (const PathSpan& p : job.spans) {
    if (p.end <= delivered) continue;
    return s + (delivered > p.begin ? "inside" : "before") + " path " + std::to_string(p.source_path) + " (" +
           to_string(p.op) + ", #" + std::to_string(p.planned_index + 1) + " of " + std::to_string(job.spans.size()) +
           " in cut order)";
  }
  return s + "after the last path";
}

}  // namespace foldkit::plotter
