// How well a net prints and folds: compactness on the sheet, cut length, branchiness.
// Written into the net file's "quality" object by unfold and used to prefer among free nets.
#pragma once

#include <map>
#include <string>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

struct NetQuality {
  double hull_area_ratio = 0;  // net area / area of the convex hull of each piece's layout (1 = convex)
  double cut_length_mm = 0;    // total length of cut edges (each counted once)
  double leaf_ratio = 0;       // faces with no children / all faces (long thin branches -> many leaves)
  int max_depth = 0;           // longest root-to-leaf chain of creases
  int pieces = 0;
  std::map<std::string, double> as_map() const;
};

NetQuality net_quality(const Net& net, const MeshTopology& topo);

}  // namespace foldkit
