#include "foldkit/kit/kit_report_json.hpp"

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
        {"seed", m.seed},
        {"seconds", m.seconds},
        {"unfolder", m.unfolder},
        {"valid_net", m.valid_net},
        {"verdicts", {{"linear", verdict_json(m.linear)}, {"uniform", verdict_json(m.uniform)}}},
        {"scale", m.scale},
        {"files", m.files},
    };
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
      {"kit_pdf", result.kit_pdf_path},
      {"kit_pdf_pages", result.kit_pdf_pages},
      {"seconds", result.seconds},
      {"models", models},
  };
  return report.dump(2) + "\n";
}

}  // namespace foldkit
