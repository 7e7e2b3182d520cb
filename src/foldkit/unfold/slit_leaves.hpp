// Slits: the leaves of a net's cut tree, where a glue tab may find no room.
//
// A mesh vertex where only one cut edge ends (a leaf of the cut tree) is one point of the flat
// net, and the two copies of that cut edge leave it at an angle equal to the vertex's angular
// defect (2 pi minus its corner angles). On a smooth surface the defect is a few degrees, so
// the two sides of the cut lie almost edge to edge on the sheet and the tab of that seam has
// nowhere to go. Every other cut vertex opens the net wide. This counts the slits too narrow for
// a tab of a given height, so that the search can prefer cut trees whose leaves sit where the
// surface is sharply curved, and offers the local moves that turn a narrow leaf into a path.
#pragma once

#include <vector>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/triangle_angles.hpp"  // vertex_defects
#include "foldkit/mesh/triangle_mesh.hpp"

namespace foldkit {

// The tallest glue tab that fits in the wedge of a slit: on a cut edge of length `edge_length`
// whose two copies meet at one end at angle `defect` (rad), a trapezoid with 45-degree sides on
// the far part of the edge (the near end starts where the wedge is wide enough), its top keeping
// 15 % of its base (the layout's own tab shape). 0 when the wedge is closed (defect <= 0).
double slit_tab_room(double defect, double edge_length);

struct SlitOptions {
  // Height (model units) of the tab a slit must take. 0: 15 % of the median edge length, about
  // 3 mm when a 200-face organ is printed 110 mm tall (the layout's tabs are 1 to 5 mm).
  double tab_height = 0;
};

struct Slit {
  int vertex = -1;  // the leaf vertex of the cut tree
  int edge = -1;    // its one cut edge
  double room = 0;  // slit_tab_room of the wedge (model units)
};

// Counts narrow slits of cut trees over one mesh. Crease flags are per mesh edge (MeshTopology
// index), non-zero for creases; every other edge is cut.
class SlitCounter {
 public:
  SlitCounter(const TriangleMesh& mesh, const MeshTopology& topo, const SlitOptions& options = {});

  double tab_height() const { return tab_height_; }
  const std::vector<int>& edges_at(int vertex) const { return vertex_edges_[vertex]; }

  // Leaves of the cut graph whose wedge is too narrow for the tab.
  std::vector<Slit> narrow_slits(const std::vector<char>& crease) const;
  int count_narrow(const std::vector<char>& crease) const;
  // The change of count_narrow when crease `opened` becomes a cut edge and cut edge `closed`
  // becomes a crease (an edge swap of the dual tree), looking only at the four vertices the
  // swap touches.
  int swap_delta(const std::vector<char>& crease, int opened, int closed) const;

 private:
  bool narrow_at(int vertex, const std::vector<char>& crease, int opened, int closed) const;

  const MeshTopology* topo_;
  std::vector<double> defect_, edge_length_;
  std::vector<std::vector<int>> vertex_edges_;
  double tab_height_ = 0;
};

}  // namespace foldkit
