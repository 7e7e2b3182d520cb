#include "foldkit/simulate/simulation_summary.hpp"

#include <nlohmann/json.hpp>

namespace foldkit {

std::string simulation_summary_json(const std::string& net_path, const Net& net, const SimulateOptions& o,
                                    const SimulationResult& r) {
  using nlohmann::json;
  json j;
  j["net"] = net_path;
  j["faces"] = net.num_faces();
  j["hinges"] = r.hinge_face.size();
  j["status"] = r.status == Outcome::Found ? "completed" : to_string(r.status);  // the file's word since 0.1
  j["reached_folded"] = r.reached_folded;
  j["angle_tolerance_deg"] = o.angle_tolerance_deg;
  j["max_angle_error_deg"] = r.max_angle_error_deg;
  j["max_vertex_error_mm"] = r.max_vertex_error_mm;
  j["max_path_deviation_mm"] = r.max_path_deviation_mm;
  if (r.first_contact) {
    const SimContact& c = *r.first_contact;
    j["first_contact"] = {{"faces", {c.face_a, c.face_b}},
                          {"step", c.step},
                          {"depth_mm", c.depth_mm},
                          {"point_mm", {c.point.x, c.point.y, c.point.z}}};
  } else {
    j["first_contact"] = nullptr;
  }
  j["contact_pairs"] = r.contacts.size();
  j["steps"] = r.steps;
  json settings = {{"control", to_string(o.control)},
                   {"thickness_mm", o.thickness_mm},
                   {"density_g_per_cm3", o.density_g_per_cm3},
                   {"steps", o.steps},
                   {"time_step_s", o.time_step_s},
                   {"substeps", o.substeps},
                   {"fold_fraction", o.fold_fraction},
                   {"smooth_start_stop", o.smooth_start_stop},
                   {"solver_iterations", o.solver_iterations},
                   {"motor_strength", o.motor_strength},
                   {"solver", to_string(o.solver)},
                   {"limit_slack_deg", o.limit_slack_deg},
                   {"gravity", o.gravity},
                   {"contact_depth_mm", r.contact_depth_mm},
                   {"ignore_radius_mm", r.ignore_radius_mm}};
  j["settings"] = settings;
  j["total_mass_g"] = r.total_mass_g;
  j["solver_fallbacks"] = r.solver_fallbacks;
  // What the certified checker said about the same path, when the net file records it.
  const auto v = net.verdicts.find(to_string(o.control));
  if (v != net.verdicts.end() && v->second.status != PathVerdict::Status::NotChecked)
    j["certified_verdict"] = to_string(v->second.status);
  json hinges = json::array();
  const auto& last = r.angle_deg.back();
  for (std::size_t i = 0; i < r.hinge_face.size(); ++i)
    hinges.push_back({{"face", r.hinge_face[i]},
                      {"parent", net.parent[r.hinge_face[i]]},
                      {"target_deg", r.target_deg[i]},
                      {"final_deg", last[i]}});
  j["hinge_angles"] = hinges;
  j["seconds"] = r.seconds;
  return j.dump(2) + "\n";
}

}  // namespace foldkit
