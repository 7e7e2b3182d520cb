// The Python module `foldkit` (docs/python.md): the library's stages on plain objects and numpy
// arrays. Every call that can take long (load, simplify, unfold, check, layout, kit) runs
// through LongCall: the GIL is released, progress goes to an optional Python callable, and
// Ctrl-C cancels the library's work and raises KeyboardInterrupt.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "foldkit/error.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/kit/make_kit.hpp"
#include "foldkit/kit/read_kit_spec.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "foldkit/layout/layout_to_json.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/mesh/simplify_mesh.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "foldkit/plotter/material.hpp"
#include "foldkit/render/render_layout.hpp"
#include "foldkit/unfold/unfold.hpp"
#include "foldkit/unfold/unfolder.hpp"
#include "python_calls.hpp"

namespace foldkit::python {
namespace {

namespace fs = std::filesystem;

// ---- numpy <-> the library's vectors --------------------------------------------------------

py::array_t<double> vertices_array(const TriangleMesh& mesh) {
  py::array_t<double> a({mesh.num_vertices(), 3});
  auto v = a.mutable_unchecked<2>();
  for (int i = 0; i < mesh.num_vertices(); ++i) {
    v(i, 0) = mesh.vertices[i].x;
    v(i, 1) = mesh.vertices[i].y;
    v(i, 2) = mesh.vertices[i].z;
  }
  return a;
}

py::array_t<int> faces_array(const TriangleMesh& mesh) {
  py::array_t<int> a({mesh.num_faces(), 3});
  auto f = a.mutable_unchecked<2>();
  for (int i = 0; i < mesh.num_faces(); ++i)
    for (int k = 0; k < 3; ++k) f(i, k) = mesh.faces[i][k];
  return a;
}

TriangleMesh mesh_from_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                              const py::array_t<int, py::array::c_style | py::array::forcecast>& faces) {
  if (vertices.ndim() != 2 || vertices.shape(1) != 3) throw UsageError("vertices: an (n, 3) array is needed");
  if (faces.ndim() != 2 || faces.shape(1) != 3) throw UsageError("faces: an (m, 3) array of vertex indices is needed");
  TriangleMesh mesh;
  auto v = vertices.unchecked<2>();
  for (py::ssize_t i = 0; i < v.shape(0); ++i) mesh.vertices.push_back(Vec3{v(i, 0), v(i, 1), v(i, 2)});
  auto f = faces.unchecked<2>();
  for (py::ssize_t i = 0; i < f.shape(0); ++i) {
    const Face face{f(i, 0), f(i, 1), f(i, 2)};
    for (int corner : face)
      if (corner < 0 || corner >= mesh.num_vertices())
        throw UsageError("faces: face " + std::to_string(i) + " names vertex " + std::to_string(corner) + " of " +
                         std::to_string(mesh.num_vertices()));
    mesh.faces.push_back(face);
  }
  return mesh;
}

FoldPath fold_path_from_string(const std::string& path) {
  if (path == "linear") return FoldPath::Linear;
  if (path == "uniform") return FoldPath::Uniform;
  throw UsageError("path: \"" + path + "\" is not linear or uniform");
}

std::string templates_dir() { return plotter::find_templates_dir(""); }

// ---- the objects Python sees ---------------------------------------------------------------

// A closed, oriented, intersection-free mesh in mm, ready to unfold, with what preparing it did.
struct PyMesh {
  TriangleMesh mesh;
  std::string source;      // the file it came from ("" for arrays)
  MeshReport input;        // the file after welding
  std::vector<int> parts;  // parts chosen (1-based)
  int part_count = 0;
  bool wrapped = false;
  double hausdorff = 0;  // of the last simplification or preparation (x diagonal)
  std::vector<std::string> notes;

  static PyMesh from_prepared(PreparedModel&& p, const std::string& source) {
    PyMesh m;
    m.mesh = std::move(p.mesh);
    m.source = source;
    m.input = p.input;
    m.parts = p.parts;
    m.part_count = p.part_count;
    m.wrapped = p.wrapped;
    m.hausdorff = p.shape_error.symmetric;
    m.notes = p.notes;
    return m;
  }

  py::dict info() const {
    const MeshReport r = analyze_mesh(mesh);
    py::dict d;
    d["name"] = mesh.name;
    d["source"] = source;
    d["vertices"] = r.vertices;
    d["faces"] = r.faces;
    d["edges"] = r.edges;
    d["components"] = r.components;
    d["closed_manifold"] = r.closed_manifold;
    d["genus"] = r.genus;
    d["area_mm2"] = r.area_mm2;
    d["volume_mm3"] = r.volume_mm3;
    d["size_mm"] =
        py::make_tuple(r.bbox_max.x - r.bbox_min.x, r.bbox_max.y - r.bbox_min.y, r.bbox_max.z - r.bbox_min.z);
    d["input_faces"] = input.faces;
    d["parts"] = parts;
    d["part_count"] = part_count;
    d["wrapped"] = wrapped;
    d["hausdorff"] = hausdorff;
    d["notes"] = notes;
    d["warnings"] = mesh.warnings;
    return d;
  }
};

// One folding path's verdict, or both paths' ("both": free only when both are).
struct PyVerdict {
  std::string path;  // "linear", "uniform" or "both"
  std::vector<std::pair<std::string, PathVerdict>> verdicts;

  bool free() const {
    if (verdicts.empty()) return false;
    for (const auto& [name, v] : verdicts)
      if (v.status != PathVerdict::Status::Free) return false;
    return true;
  }
  // The worst of the paths': collides > unknown > not_checked > free.
  std::string status() const {
    auto rank = [](PathVerdict::Status s) {
      switch (s) {
        case PathVerdict::Status::Collides: return 3;
        case PathVerdict::Status::Unknown: return 2;
        case PathVerdict::Status::NotChecked: return 1;
        case PathVerdict::Status::Free: return 0;
      }
      return 2;
    };
    PathVerdict::Status worst = verdicts.empty() ? PathVerdict::Status::NotChecked : PathVerdict::Status::Free;
    for (const auto& [name, v] : verdicts)
      if (rank(v.status) > rank(worst)) worst = v.status;
    return to_string(worst);
  }
  // The first collision: (path, face_a, face_b, t), from the linear path first.
  py::object collision() const {
    for (const auto& [name, v] : verdicts)
      if (v.status == PathVerdict::Status::Collides)
        return py::module_::import("foldkit").attr("Collision")(name, v.face_a, v.face_b, v.time);
    return py::none();
  }
  py::dict paths() const {
    py::dict d;
    for (const auto& [name, v] : verdicts) d[py::str(name)] = PyVerdict{name, {{name, v}}};
    return d;
  }
  std::string repr() const {
    std::ostringstream s;
    s << "<Verdict " << path << ": " << status();
    if (verdicts.size() > 1) {
      s << " (";
      for (std::size_t i = 0; i < verdicts.size(); ++i)
        s << (i ? ", " : "") << verdicts[i].first << " " << to_string(verdicts[i].second.status);
      s << ")";
    }
    for (const auto& [name, v] : verdicts)
      if (v.status == PathVerdict::Status::Collides) {
        s << ", faces " << v.face_a << " and " << v.face_b << " collide at t=" << v.time << " on the " << name
          << " path";
        break;
      }
    return s.str() + ">";
  }
};

struct PyNet {
  Net net;
  std::string status = "read";  // unfold's: found / not_found; "read" for a net file
  std::string searched_path = "linear";
  std::int64_t evaluations = 0;
  double seconds = 0;
  int narrow_slits = 0;

  PyVerdict verdict() const {
    const auto it = net.verdicts.find(searched_path);
    return PyVerdict{searched_path, {{searched_path, it == net.verdicts.end() ? PathVerdict{} : it->second}}};
  }
};

struct PyLayout {
  LayoutResult layout;
  std::shared_ptr<const Net> net;  // for the how-it-folds page

  // PDF, SVG (a file per page), PNG (a file per page) or the layout file (.json).
  std::vector<std::string> save(const std::string& path, bool instructions) const {
    if (fs::path(path).extension() == ".json") {
      write_file_atomic(path, layout_to_json(layout));
      return {path};
    }
    RenderOptions o;
    o.instructions = instructions ? net.get() : nullptr;
    return render_layout(layout, o, path);
  }
};

// ---- the module's functions ----------------------------------------------------------------

PyMesh load(const std::string& path, const std::string& unit, const std::string& part, const std::string& repair,
            int faces, py::object progress) {
  LongCall call(std::move(progress));
  LoadOptions lo;
  lo.unit_mm = unit_to_mm(unit);
  PrepareOptions po;
  po.repair = repair_mode_from_string(repair);
  po.part = part;
  po.target_faces = faces;
  return call.run([&] {
    call.report("load", 0, path);
    TriangleMesh raw = load_mesh(path, lo);
    raw.name = fs::path(path).stem().string();
    PreparedModel prepared = prepare_model(raw, path, po, call.progress_callback());
    prepared.mesh.name = raw.name;
    return PyMesh::from_prepared(std::move(prepared), path);
  });
}

PyMesh mesh_from_numpy(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                       const py::array_t<int, py::array::c_style | py::array::forcecast>& faces,
                       const std::string& repair, const std::string& name) {
  TriangleMesh raw = mesh_from_arrays(vertices, faces);
  raw.name = name;
  PrepareOptions po;
  po.repair = repair_mode_from_string(repair);
  LongCall call{py::none()};
  return call.run([&] {
    PreparedModel prepared = prepare_model(raw, name, po);
    prepared.mesh.name = name;
    return PyMesh::from_prepared(std::move(prepared), "");
  });
}

PyMesh simplify(const PyMesh& mesh, int faces, py::object progress) {
  if (faces < 4) throw UsageError("simplify: faces must be at least 4");
  LongCall call(std::move(progress));
  SimplifyOptions so;
  so.target_faces = faces;
  return call.run([&] {
    SimplifyResult r = simplify_mesh(mesh.mesh, so, call.progress_callback());
    PyMesh out = mesh;
    out.mesh = std::move(r.mesh);
    out.mesh.name = mesh.mesh.name;
    out.hausdorff = r.shape_error.symmetric;
    out.notes.push_back("simplified from " + std::to_string(r.input_faces) + " to " +
                        std::to_string(out.mesh.num_faces()) + " faces");
    return out;
  });
}

PyNet unfold(const PyMesh& mesh, const std::string& path, std::uint64_t seed, double time_limit, int jobs,
             int max_pieces, std::int64_t max_evaluations, py::object progress) {
  if (jobs < 1) throw UsageError("unfold: jobs must be at least 1");
  if (time_limit <= 0) throw UsageError("unfold: time_limit must be positive");
  LongCall call(std::move(progress));
  UnfolderOptions uf;  // the certified search, as `foldkit unfold`
  UnfoldOptions& uo = uf.common;
  uo.path = fold_path_from_string(path);
  uo.seed = seed;
  uo.stop.seconds = time_limit;
  uo.stop.budget = max_evaluations;
  uo.stop.cancel = &call.cancel();
  uo.jobs = jobs;
  uo.max_pieces = max_pieces;
  UnfoldResult r = call.run([&] {
    require_no_self_intersections(mesh.mesh, mesh.source.empty() ? mesh.mesh.name : mesh.source);
    return foldkit::unfold(mesh.mesh, uf, call.progress_callback());
  });
  PyNet out;
  out.net = std::move(r.net);
  out.net.source = mesh.source;
  out.net.generator = "python: foldkit.unfold";
  out.net.seed = seed;
  out.net.verdicts[path] = r.verdict;
  out.status = to_string(r.status);  // found, out_of_budget (cancelled raises KeyboardInterrupt)
  out.searched_path = path;
  out.evaluations = r.evaluations;
  out.seconds = r.seconds;
  out.narrow_slits = r.narrow_slits;
  return out;
}

PyVerdict check(PyNet& net, const std::string& path, py::object progress) {
  std::vector<std::string> paths;
  if (path == "both") paths = {"linear", "uniform"};
  else paths = {to_string(fold_path_from_string(path))};
  LongCall call(std::move(progress));
  CertifyOptions co;
  co.stop.cancel = &call.cancel();
  PyVerdict out{path, {}};
  call.run([&] {
    for (std::size_t i = 0; i < paths.size(); ++i) {
      call.report("check", double(i) / paths.size(), paths[i] + " path");
      out.verdicts.emplace_back(paths[i], certify_path(net.net, fold_path_from_string(paths[i]), co).verdict);
    }
    call.report("check", 1, "done");
  });
  for (const auto& [name, v] : out.verdicts) net.net.verdicts[name] = v;  // written by net.save
  return out;
}

PyLayout layout(const PyNet& net, const std::string& paper, double height_mm, py::object progress) {
  if (height_mm <= 0) throw UsageError("layout: height_mm must be positive");
  LongCall call(std::move(progress));
  LayoutOptions lo;
  lo.paper = paper_from_spec(paper, templates_dir() + "/paper");
  lo.size = LayoutOptions::Size::Height;
  lo.size_value = height_mm;
  lo.net_name = net.net.mesh.name;
  lo.progress = call.progress_callback();
  lo.stop.cancel = &call.cancel();
  PyLayout out;
  out.net = std::make_shared<const Net>(net.net);
  out.layout = call.run([&] { return layout_net(*out.net, lo); });
  return out;
}

py::dict kit(const std::string& toml_path, const std::string& out_dir, int jobs, std::uint64_t seed,
             py::object progress) {
  LongCall call(std::move(progress));
  const KitSpec spec = read_kit_spec(toml_path);
  const std::string root = templates_dir();
  KitOptions o;
  o.output_dir = out_dir;
  o.paper_templates_dir = root + "/paper";
  o.templates_dir = root;
  o.seed = seed;
  o.jobs = jobs;
  o.stop.cancel = &call.cancel();
  o.progress = [&call](const KitProgress& e) { call.report(e.name + ": " + e.stage, e.fraction, e.message); };
  const KitResult r = call.run([&] { return make_kit(spec, o); });
  py::list models;
  for (const KitModelResult& m : r.models) {
    py::dict d;
    d["name"] = m.name;
    d["error"] = m.error;
    d["faces"] = m.faces;
    d["pieces"] = m.pieces;
    d["pages"] = m.pages;
    d["copies"] = m.copies;
    d["linear"] = to_string(m.linear.status);
    d["uniform"] = to_string(m.uniform.status);
    d["seconds"] = m.seconds;
    d["files"] = m.files;
    models.append(d);
  }
  py::dict d;
  d["models"] = models;
  d["pdf"] = r.kit_pdf_path;
  d["report"] = r.report_path;
  d["pages"] = r.kit_pdf_pages;
  d["sheets_to_print"] = r.sheets_to_print;
  d["all_made"] = r.all_made;
  d["seconds"] = r.seconds;
  return d;
}

// A net from one spanning tree, unchecked (`foldkit net`: the baseline the search improves on).
PyNet simple_net(const PyMesh& mesh, const std::string& tree, std::uint64_t seed) {
  SpanningTreeOptions so;
  so.kind = tree_kind_from_string(tree);
  so.seed = seed;
  PyNet out;
  const MeshTopology topo = build_topology(mesh.mesh, mesh.source);
  out.net = build_net(mesh.mesh, topo, spanning_tree(mesh.mesh, topo, so));
  out.net.source = mesh.source;
  out.net.generator = "python: foldkit.simple_net(tree=" + tree + ")";
  out.net.seed = seed;
  out.status = "unchecked";
  return out;
}

PyNet read_net(const std::string& path) {
  PyNet out;
  LongCall call{py::none()};
  out.net = call.run([&] { return read_net_file(path); });
  return out;
}

// ---- the module's parts --------------------------------------------------------------------
// PYBIND11_MODULE binds them in this order: a class is bound before the methods and functions
// whose signatures name it, so that their docstrings show its Python name.

void bind_errors_and_records(py::module_& m) {
  // Library errors as Python exceptions: bad files and meshes, bad options, unwritable outputs.
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<UsageError>(m, "UsageError", PyExc_ValueError);
  py::register_exception<OutputError>(m, "OutputError", PyExc_OSError);

  // Small records, as named tuples (printable, comparable, unpackable).
  auto namedtuple = py::module_::import("collections").attr("namedtuple");
  m.attr("Progress") = namedtuple("Progress", "stage fraction message");
  m.attr("Collision") = namedtuple("Collision", "path face_a face_b t");
}

void bind_mesh(py::module_& m) {
  py::class_<PyMesh>(m, "Mesh", "A closed triangle mesh in mm, prepared for unfolding (foldkit.load)")
      .def(py::init(&mesh_from_numpy), py::arg("vertices"), py::arg("faces"), py::arg("repair") = "auto",
           py::arg("name") = "mesh",
           "From an (n, 3) array of vertices (mm) and an (m, 3) array of vertex indices, repaired like a file")
      .def_property_readonly(
          "vertices", [](const PyMesh& m) { return vertices_array(m.mesh); }, "(n, 3) float64, mm")
      .def_property_readonly(
          "faces", [](const PyMesh& m) { return faces_array(m.mesh); }, "(m, 3) int32, counter-clockwise")
      .def_property_readonly("num_faces", [](const PyMesh& m) { return m.mesh.num_faces(); })
      .def_property_readonly("name", [](const PyMesh& m) { return m.mesh.name; })
      .def("info", &PyMesh::info, "Counts, size, genus and what loading and repair did")
      .def("simplify", &simplify, py::arg("faces"), py::arg("progress") = py::none(),
           "A copy simplified to at most `faces` faces, still closed and free of self-intersections")
      .def("__repr__", [](const PyMesh& m) {
        return "<foldkit.Mesh " + m.mesh.name + ": " + std::to_string(m.mesh.num_faces()) + " faces>";
      });
}

void bind_verdict(py::module_& m) {
  py::class_<PyVerdict>(m, "Verdict", "The certified checker's verdict on one folding path or both")
      .def_readonly("path", &PyVerdict::path)
      .def_property_readonly("free", &PyVerdict::free, "True only when every checked path is proven collision-free")
      .def_property_readonly("status", &PyVerdict::status, "free, collides, unknown or not_checked")
      .def_property_readonly("collision", &PyVerdict::collision, "The first collision (Collision) or None")
      .def_property_readonly("paths", &PyVerdict::paths, "{path: Verdict} for each path checked")
      .def_property_readonly("seconds",
                             [](const PyVerdict& v) {
                               double s = 0;
                               for (const auto& [name, pv] : v.verdicts) s += pv.seconds;
                               return s;
                             })
      .def_property_readonly(
          "intervals",
          [](const PyVerdict& v) {
            std::int64_t n = 0;
            for (const auto& [name, pv] : v.verdicts) n += pv.intervals;
            return n;
          },
          "Size of the certificate: time intervals the proofs used")
      .def("__bool__", &PyVerdict::free)
      .def("__repr__", &PyVerdict::repr);
}

void bind_net(py::module_& m) {
  py::class_<PyNet>(m, "Net", "A net: the cut tree, fold angles and flat layout of a mesh")
      .def_property_readonly(
          "faces", [](const PyNet& n) { return faces_array(n.net.mesh); }, "(m, 3) int32: the 3D faces")
      .def_property_readonly(
          "vertices", [](const PyNet& n) { return vertices_array(n.net.mesh); }, "(n, 3) float64, mm")
      .def_property_readonly(
          "parent", [](const PyNet& n) { return py::array_t<int>(n.net.parent.size(), n.net.parent.data()); },
          "(m,) int32: parent face in the cut tree, -1 at each piece's root")
      .def_property_readonly(
          "fold_angles",
          [](const PyNet& n) { return py::array_t<double>(n.net.fold_angle.size(), n.net.fold_angle.data()); },
          "(m,) float64: signed crease angle to the parent (rad), > 0 mountain")
      .def_property_readonly(
          "flat",
          [](const PyNet& n) {
            py::array_t<double> a({n.net.num_faces(), 3, 2});
            auto f = a.mutable_unchecked<3>();
            for (int i = 0; i < n.net.num_faces(); ++i)
              for (int c = 0; c < 3; ++c) {
                f(i, c, 0) = n.net.flat[i][c].x;
                f(i, c, 1) = n.net.flat[i][c].y;
              }
            return a;
          },
          "(m, 3, 2) float64: each face's corners in the flat net, mm")
      .def_property_readonly("pieces", [](const PyNet& n) { return static_cast<int>(n.net.roots().size()); })
      .def_property_readonly("num_faces", [](const PyNet& n) { return n.net.num_faces(); })
      .def_readonly("status", &PyNet::status, "unfold's outcome: found or not_found (read for a net file)")
      .def_readonly("evaluations", &PyNet::evaluations, "nets the search evaluated")
      .def_readonly("seconds", &PyNet::seconds, "the search's wall time")
      .def_property_readonly("verdict", &PyNet::verdict, "the verdict on the path the search certified")
      .def_property_readonly(
          "verdicts",
          [](const PyNet& n) {
            py::dict d;
            for (const auto& [name, v] : n.net.verdicts) d[py::str(name)] = PyVerdict{name, {{name, v}}};
            return d;
          },
          "{path: Verdict} as recorded in the net (by unfold, check or the net file)")
      .def("check", &check, py::arg("path") = "both", py::arg("progress") = py::none(),
           "Certify the folding path(s): linear, uniform or both; records the verdicts in the net")
      .def(
          "save", [](const PyNet& n, const std::string& path) { write_net_file(path, n.net); }, py::arg("path"),
          "Write the net file (docs/net-format.md)")
      .def("to_json", [](const PyNet& n) { return net_to_json(n.net); })
      .def("__repr__", [](const PyNet& n) {
        return "<foldkit.Net " + n.net.mesh.name + ": " + std::to_string(n.net.num_faces()) + " faces, " +
               std::to_string(n.net.roots().size()) + " piece(s), " + n.status + ">";
      });
}

void bind_layout(py::module_& m) {
  py::class_<PyLayout>(m, "Layout", "Printable sheets of a net (foldkit.layout)")
      .def_property_readonly("pages", [](const PyLayout& l) { return static_cast<int>(l.layout.pages.size()); })
      .def_property_readonly("pieces", [](const PyLayout& l) { return static_cast<int>(l.layout.pieces.size()); })
      .def_property_readonly(
          "scale", [](const PyLayout& l) { return l.layout.scale; }, "printed mm per model mm")
      .def_property_readonly("paper",
                             [](const PyLayout& l) {
                               return py::make_tuple(l.layout.paper.name, l.layout.paper.width_mm,
                                                     l.layout.paper.height_mm);
                             })
      .def("save", &PyLayout::save, py::arg("path"), py::arg("instructions") = false,
           "Write .pdf (all pages), .svg/.png (a file per page) or .json (the layout file); returns the files. "
           "instructions=True ends a PDF with the how-it-folds page.")
      .def("to_json", [](const PyLayout& l) { return layout_to_json(l.layout); })
      .def("__repr__", [](const PyLayout& l) {
        return "<foldkit.Layout " + std::to_string(l.layout.pages.size()) + " page(s) of " + l.layout.paper.name + ">";
      });
}

// The module-level functions: load, unfold, layout, kit, simple_net, read_net.
void bind_functions(py::module_& m) {
  m.def(
      "load", &load, py::arg("path"), py::kw_only(), py::arg("unit") = "auto", py::arg("part") = "",
      py::arg("repair") = "auto", py::arg("faces") = 0, py::arg("progress") = py::none(),
      "Load a model (glTF/GLB, OBJ, OFF, PLY, STL) in mm, repaired into one closed shell (faces > 0: simplified too)");
  // Defaults: the library's (UnfoldOptions, KitOptions), not restated.
  const UnfoldOptions uo;
  const KitOptions ko;
  m.def("unfold", &foldkit::python::unfold, py::arg("mesh"), py::kw_only(), py::arg("path") = to_string(uo.path),
        py::arg("seed") = uo.seed, py::arg("time_limit") = uo.stop.seconds, py::arg("jobs") = uo.jobs,
        py::arg("max_pieces") = uo.max_pieces, py::arg("max_evaluations") = uo.stop.budget,
        py::arg("progress") = py::none(), "Search for a net whose folding path is certified collision-free");
  m.def("layout", &layout, py::arg("net"), py::kw_only(), py::arg("paper") = "a4", py::arg("height_mm") = 100.0,
        py::arg("progress") = py::none(), "Sheets with glue tabs, labels and fold lines, the model height_mm tall");
  m.def("kit", &kit, py::arg("toml_path"), py::arg("out_dir"), py::kw_only(), py::arg("jobs") = ko.jobs,
        py::arg("seed") = ko.seed, py::arg("progress") = py::none(),
        "A whole lesson kit (docs/kits.md) into out_dir; returns its summary");
  m.def("simple_net", &simple_net, py::arg("mesh"), py::kw_only(), py::arg("tree") = "bfs", py::arg("seed") = 1,
        "A net from one spanning tree (bfs, dfs, random, steepest-edge), not checked: the baseline");
  m.def("read_net", &read_net, py::arg("path"), "Read a net file (docs/net-format.md)");
}

}  // namespace
}  // namespace foldkit::python

PYBIND11_MODULE(foldkit, m) {
  using namespace foldkit::python;
  m.doc() = "foldkit: certified linearly foldable paper nets (docs/python.md)";
  m.attr("__version__") = FOLDKIT_VERSION;
  bind_errors_and_records(m);
  bind_mesh(m);
  bind_verdict(m);
  bind_net(m);
  bind_layout(m);
  bind_functions(m);
}
