#include "foldkit/kit/kit_report_json.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

namespace foldkit {

namespace {

nlohmann::json verdict_json(const PathVerdict& v) {
  nlohmann::json j = {{"status", to_string(v.status)}, {"seconds", v.seconds}};
  if (v.status == PathVerdict::Status::Collides && v.face_a >= 0)
    j["first_collision"] = {{"faces", {v.face_a, v.face_b}}, {"time", v.time}};
  if (!v.note.empty()) j["note"] = v.note;
  return j;
}

// Paths relative to the output folder, so that the report is the same wherever the kit is
// written (and stays right when the folder is moved or zipped).
std::string in_dir(const std::string& path) { return std::filesystem::path(path).filename().string(); }

}  // namespace

std::string kit_report_json(const KitSpec& kit, const KitResult& result) {
  nlohmann::json models = nlohmann::json::array();
  for (const KitModelResult& m : result.models) {
    nlohmann::json j = {
        {"name", m.name},
        {"faces", m.faces},
        {"input_faces", m.input_faces},
        {"linearly_foldable", m.linear.status == PathVerdict::Status::Free},
        {"uniformly_foldable", m.uniform.status == PathVerdict::Status::Free},
        {"seams", m.seams},
        {"pieces", m.pieces},
        {"pages", m.pages},
        {"copies", m.copies},
        {"sheets_to_print", m.pages * m.copies},
        {"seed", m.seed},
        {"seconds", m.seconds},
        {"unfolder", m.unfolder},
        {"nets_evaluated", m.nets_evaluated},
        {"valid_net", m.valid_net},
        {"verdicts", {{"linear", verdict_json(m.linear)}, {"uniform", verdict_json(m.uniform)}}},
        {"scale", m.scale},
        // What prepare_model did to the file: wrapped (--repair), its Hausdorff distance to the
        // part(s) folded (fraction of their diagonal), the notes the CLI prints.
        {"wrapped", m.wrapped},
        {"hausdorff", m.hausdorff},
        {"prepare_notes", m.prepare_notes},
    };
    // Seams with no glue tab on the net, and how many of them have a printed glue strip.
    if (m.layout) {
      j["untabbed_seams"] = m.layout->untabbed_seams;
      j["glue_strips"] = m.layout->glue_strips;
    }
    if (m.search_out_of_time) j["search_out_of_time"] = true;
    nlohmann::json files = nlohmann::json::array(), jobs = nlohmann::json::array();
    for (const std::string& f : m.files) files.push_back(in_dir(f));
    for (const std::string& f : m.plotter_jobs) jobs.push_back({{"file", in_dir(f)}, {"runs", m.copies}});
    j["files"] = std::move(files);
    j["plotter_jobs"] = std::move(jobs);
    if (!m.error.empty()) j["error"] = m.error;
    models.push_back(std::move(j));
  }
  const nlohmann::json report = {
      {"format", "foldkit-kit-report"},
      {"version", 1},
      {"kit", kit.path},
      {"title", kit.title},
      {"paper", kit.paper},
      {"material", kit.material},
      {"all_made", result.all_made},
      {"kit_pdf", in_dir(result.kit_pdf_path)},
      {"kit_pdf_pages", result.kit_pdf_pages},
      {"copies", kit.copies},
      {"sheets_to_print", result.sheets_to_print},
      {"seconds", result.seconds},
      {"models", models},
  };
  return report.dump(2) + "\n";
}

}  // namespace foldkit
