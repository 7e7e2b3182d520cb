#include "foldkit/mesh/prepare_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/mesh/select_part.hpp"
#include "foldkit/mesh/triangle_angles.hpp"
#include "foldkit/mesh/winding_number.hpp"

namespace foldkit {

namespace {

std::string plural(long long n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// "18 parts / 1236 boundary edges / 3 self-intersections": what made the wrap necessary.
std::string defects_in(const PreparedModel& m) {
  std::string s = plural(m.part.components, "part", "parts");
  if (m.part.boundary_edges) s += " / " + plural(m.part.boundary_edges, "boundary edge", "boundary edges");
  if (m.part.non_manifold_edges)
    s += " / " + plural(m.part.non_manifold_edges, "non-manifold edge", "non-manifold edges");
  if (m.part.non_manifold_vertices)
    s += " / " + plural(m.part.non_manifold_vertices, "non-manifold vertex", "non-manifold vertices");
  if (m.part_self_intersections)
    s += " / " + plural(m.part_self_intersections, "self-intersection", "self-intersections");
  return s;
}

// Whether the largest part's bounding box holds every other part's (with 5 % of the diagonal
// to spare): the quick test before the exact one.
bool largest_boxes_the_others(const TriangleMesh& welded, const TriangleMesh& largest) {
  Vec3 whole_lo, whole_hi, outer_lo, outer_hi;
  bounding_box(welded, whole_lo, whole_hi);
  bounding_box(largest, outer_lo, outer_hi);
  const double slack = 0.05 * norm(whole_hi - whole_lo);
  const Vec3 lo = outer_lo - whole_lo, hi = whole_hi - outer_hi;
  return std::max({lo.x, lo.y, lo.z, hi.x, hi.y, hi.z}) <= slack;
}

// Whether every other part lies inside the largest part's closed volume: most of up to 16 of
// each one's vertices have a winding number above 1/2 (its sign aside: the shell's orientation
// does not matter). A bounding box is not enough: a cup's box holds what sits in the cup.
// `meshes`: the parts as split_components gives them (part index - 1).
bool largest_hides_the_others(const std::vector<TriangleMesh>& meshes, const PartInfo& big) {
  if (!big.closed) return false;
  const TriangleMesh& outer = meshes[big.index - 1];
  for (const TriangleMesh& inner : meshes) {
    if (&inner == &outer) continue;
    const int n = inner.num_vertices(), samples = std::min(16, n);
    int inside = 0;
    for (int k = 0; k < samples; ++k)
      inside += std::abs(winding_number(outer, inner.vertices[static_cast<std::size_t>(k) * n / samples])) > 0.5;
    if (2 * inside <= samples) return false;
  }
  return true;
}

}  // namespace

RepairMode repair_mode_from_string(const std::string& s) {
  if (s == "auto") return RepairMode::Auto;
  if (s == "wrap") return RepairMode::Wrap;
  if (s == "none") return RepairMode::None;
  throw UsageError("repair must be auto, wrap or none (got '" + s + "')");
}

std::string to_string(RepairMode mode) {
  switch (mode) {
    case RepairMode::Auto: return "auto";
    case RepairMode::Wrap: return "wrap";
    case RepairMode::None: return "none";
  }
  return "auto";
}

std::string resolve_part_selector(const TriangleMesh& welded, const std::vector<PartInfo>& parts,
                                  const std::string& selector, std::string* note) {
  if (!(selector.empty() || selector == "default")) return selector;
  if (parts.size() <= 1) return "all";
  // Fold what the model looks like from outside: the largest part when it hides the others (a
  // closed shell around them), otherwise all of them together (a heart's chambers, atria and
  // vessels side by side; a kidney's capsule, a cup open at the hilum, with the renal column
  // and pyramids in the cup), wrapped into one shell: the wrap sees only their outside.
  const auto big = std::max_element(parts.begin(), parts.end(),
                                    [](const PartInfo& a, const PartInfo& b) { return a.area_mm2 < b.area_mm2; });
  // Every part's mesh at once (one pass; the same order as `parts`, list_parts' contract).
  const std::vector<TriangleMesh> meshes = split_components(welded);
  const bool in_box = meshes.size() == parts.size() && largest_boxes_the_others(welded, meshes[big->index - 1]);
  const bool hides = in_box && largest_hides_the_others(meshes, *big);
  if (note) {
    *note = std::to_string(parts.size()) + " parts; ";
    if (hides) *note += "folding the largest, '" + big->name + "', which encloses the others";
    else if (in_box)
      *note += "folding them all together as seen from outside (the others show through the largest, '" + big->name +
               "', which does not close around them)";
    else *note += "folding them all together (none encloses the others)";
    *note += "; the part option (a name, an index, largest or all) chooses";
  }
  return hides ? "largest" : "all";
}

void require_no_self_intersections(const TriangleMesh& mesh, const std::string& where) {
  const SelfIntersections si = find_self_intersections(mesh);
  if (si.pairs > 0)
    throw InputError(where, "the mesh intersects itself: " + describe_self_intersections(si) +
                                "; no net can fold into a mesh that intersects itself (repair mode wrap makes a clean "
                                "closed shell of it)");
}

namespace {

// Welds and orients the raw mesh and picks the part to fold; records the input's report, the
// parts and the selection's note in `out`.
TriangleMesh weld_and_select_part(const TriangleMesh& raw, const std::string& where, const PrepareOptions& options,
                                  const ProgressCallback& progress, PreparedModel& out) {
  report(progress, "prepare", 0.0, "welding and orienting");
  TriangleMesh welded = repair_mesh(raw, options.weld, &out.input);
  if (out.input.faces == 0) throw InputError(where, "no faces left after dropping degenerate triangles");

  const std::vector<PartInfo> parts = list_parts(welded);
  out.part_count = static_cast<int>(parts.size());
  std::string default_note;
  PartSelection selection = select_part(welded, resolve_part_selector(welded, parts, options.part, &default_note));
  if (!default_note.empty()) selection.note = default_note;
  out.parts = selection.chosen;
  if (!selection.note.empty()) out.notes.push_back(selection.note);
  return std::move(selection.mesh);
}

// The part wrapped into one closed, outward shell (out.wrap keeps the wrap's figures, not its mesh).
TriangleMesh wrap_part(const TriangleMesh& part, const std::string& where, const PrepareOptions& options,
                       const ProgressCallback& progress, PreparedModel& out) {
  WrapOptions wo = options.wrap;
  if (options.target_faces > 0) wo.target_faces = options.target_faces;
  report(progress, "prepare", 0.2, "wrapping " + defects_in(out));
  out.wrap = wrap_mesh(part, wo, progress);
  MeshReport shell_report;
  TriangleMesh mesh = repair_mesh(out.wrap.mesh, options.weld, &shell_report);  // turns each shell outward
  out.wrap.mesh = TriangleMesh{};
  if (!shell_report.closed_manifold)
    throw InputError(where, "wrapping did not give a closed 2-manifold (" + shell_report.first_problem +
                                "); try a larger wrap alpha");
  out.wrapped = true;
  // The wrap's detail is its alpha; a coarse one (raised to seal a wide open border) can hold
  // fewer faces than asked, and simplifying never adds any: say so rather than fall short silently.
  if (options.target_faces > 0 && mesh.num_faces() < options.target_faces)
    out.notes.push_back(
        "the wrap holds " + std::to_string(mesh.num_faces()) + " faces, fewer than the " +
        std::to_string(options.target_faces) + " asked: its alpha (" + fixed(out.wrap.alpha_mm, 2) + " mm) " +
        (out.wrap.widest_border_mm > 0
             ? "is raised for the open borders (the widest " + fixed(out.wrap.widest_border_mm, 1) + " mm across)"
             : std::string("is the finest this size allows")) +
        "; a smaller wrap alpha gives more detail");
  return mesh;
}

// Simplifies `mesh` to the target face count when it has more; a note says so when no further
// collapse was safe before the target.
void simplify_to_target(TriangleMesh& mesh, const PrepareOptions& options, const ProgressCallback& progress,
                        PreparedModel& out) {
  if (!(options.target_faces > 0 && mesh.num_faces() > options.target_faces)) return;
  SimplifyOptions so = options.simplify;
  so.target_faces = options.target_faces;
  so.measure_shape_error = false;  // measured by prepare_model, against the part rather than the wrap
  report(progress, "prepare", 0.6,
         "simplifying " + std::to_string(mesh.num_faces()) + " faces to " + std::to_string(options.target_faces));
  SimplifyResult sr = simplify_mesh(mesh, so, progress);
  out.simplified = true;
  out.reached_target = sr.reached_target;
  const int before = mesh.num_faces();
  mesh = std::move(sr.mesh);
  if (!sr.reached_target)
    out.notes.push_back("simplified " + std::to_string(before) + " faces to " + std::to_string(mesh.num_faces()) +
                        ", not " + std::to_string(options.target_faces) +
                        ": every further collapse would make faces cross or break the surface");
}

}  // namespace

PreparedModel prepare_model(const TriangleMesh& raw, const std::string& where, const PrepareOptions& options,
                            const ProgressCallback& progress) {
  PreparedModel out;
  // Kept as chosen: the reference of the shape error at the end.
  TriangleMesh part = weld_and_select_part(raw, where, options, progress, out);
  part.name = raw.name;
  out.part = analyze_mesh(part);

  report(progress, "prepare", 0.1, "looking for self-intersections");
  out.part_self_intersections = find_self_intersections(part).pairs;
  const bool one_clean_shell = out.part.closed_manifold && out.part.components == 1 && out.part_self_intersections == 0;
  if (options.repair == RepairMode::None) {
    if (!out.part.closed_manifold) prepare_closed_mesh(part, where, options.weld);  // throws today's message
    require_no_self_intersections(part, where);
  }
  const bool wrap = options.repair == RepairMode::Wrap || (options.repair == RepairMode::Auto && !one_clean_shell);
  TriangleMesh mesh = wrap ? wrap_part(part, where, options, progress, out) : part;
  simplify_to_target(mesh, options, progress, out);

  // What every folding stage relies on, checked on the mesh as handed on.
  report(progress, "prepare", 0.9, "checking the result");
  const MeshReport final_report = analyze_mesh(mesh);
  if (!final_report.closed_manifold)
    throw InputError(where, "prepared mesh is not a closed 2-manifold: " + final_report.first_problem);
  require_no_self_intersections(mesh, where);

  // Against the chosen part as the file has it, not the intermediate wrap.
  if (out.wrapped || out.simplified) out.shape_error = shape_distance(mesh, part);
  if (out.wrapped)
    out.notes.push_back("wrapped: " + defects_in(out) + " in -> " +
                        plural(final_report.components, "closed shell", "closed shells") + " (alpha " +
                        fixed(out.wrap.alpha_mm, 2) + " mm, offset " + fixed(out.wrap.offset_mm, 2) +
                        " mm), Hausdorff distance " + fixed(100 * out.shape_error.symmetric, 2) + " % of the diagonal");
  out.min_angle_deg = min_angle_deg(mesh);
  mesh.name = raw.name;
  out.mesh = std::move(mesh);
  report(progress, "prepare", 1.0, std::to_string(out.mesh.num_faces()) + " faces");
  return out;
}

}  // namespace foldkit
