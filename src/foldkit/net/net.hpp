// A net: a spanning forest of the dual graph of a closed triangle mesh (one tree per piece),
// the signed fold angle of every crease, and the flat layout in mm. This is what the net file
// (docs/net-format.md) stores and what every later stage reads.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foldkit/geometry/vec.hpp"
#include "foldkit/mesh/triangle_mesh.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

using FlatTriangle = std::array<Vec2, 3>;

// The outcome of checking one folding path (see fold/certify_path.hpp).
struct PathVerdict {
  enum class Status { NotChecked, Free, Collides, Unknown };
  Status status = Status::NotChecked;
  // First collision found (earliest in time, to the checker's resolution), when Collides.
  int face_a = -1, face_b = -1;
  double time = -1;            // path parameter t in [0,1]; 0 means the flat layout overlaps
  int colliding_pairs = 0;     // distinct colliding face pairs found (a lower bound if truncated)
  double seconds = 0;          // wall time of the check
  std::int64_t intervals = 0;  // certificate size: time intervals the proof used
  std::string note;            // e.g. "flat layout overlaps", "interval limit reached"
  // Unknown because the check's Stop ended it: Cancelled or OutOfBudget (NotFound: at the
  // resolution limit, or not said). Not written to net files.
  Outcome stopped = Outcome::NotFound;
  // In the shared words (foldkit/stop.hpp): Found when decided (Free or Collides), `stopped`
  // when Unknown, NotFound when not checked.
  Outcome outcome() const {
    if (status == Status::Free || status == Status::Collides) return Outcome::Found;
    return status == Status::Unknown ? stopped : Outcome::NotFound;
  }
};

const char* to_string(PathVerdict::Status s);
PathVerdict::Status path_status_from_string(const std::string& s);

struct Net {
  TriangleMesh mesh;               // the 3D model the net folds into (mm)
  std::vector<int> parent;         // parent face in the unfolding tree, -1 for each piece's root
  std::vector<int> parent_edge;    // mesh edge (MeshTopology index) shared with the parent, -1 for roots
  std::vector<double> fold_angle;  // signed angle (rad) of the crease to the parent; > 0 mountain
                                   // (convex, seen from the printed outside), < 0 valley; 0 for roots
  std::vector<FlatTriangle> flat;  // 2D corners (mm), in the order of mesh.faces, counter-clockwise

  // Provenance and results, written into the net file.
  std::string source;     // path of the model file it came from
  std::string generator;  // e.g. "net --tree bfs", "unfold"
  std::optional<std::uint64_t> seed;
  std::map<std::string, PathVerdict> verdicts;  // "linear", "uniform"
  std::map<std::string, double> quality;        // e.g. "hull_area_ratio", "cut_length_mm"
  std::string extras_json = "{}";               // stage-specific JSON object, kept verbatim on round trips

  int num_faces() const { return mesh.num_faces(); }
  // Roots of the pieces (faces with parent -1), in face order.
  std::vector<int> roots() const;
  // For each face, the index of its piece (0-based, in the order of roots()).
  std::vector<int> piece_of_face() const;
};

// piece_of_face() of a forest alone (parent per face, -1 at roots): each face's piece index, in
// the order of its roots, as the searches need it for forests they have not built a net of.
std::vector<int> piece_of_forest(const std::vector<int>& parent);

// Net vertex of every face corner, indexed 3 * face + corner: corners of faces joined by a
// crease through the same mesh vertex are one point of the flat net and share a label.
std::vector<int> net_vertex_labels(const Net& net);

}  // namespace foldkit
