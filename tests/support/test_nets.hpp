// Nets of the shared test meshes, built the way `foldkit net --tree bfs` does.
#pragma once

#include <string>

#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/spanning_tree.hpp"

namespace foldkit::test {

inline std::string shared_model(const std::string& rel) { return std::string(FOLDKIT_SHARED_MODELS) + "/" + rel; }

inline Net bfs_net(const std::string& rel, TreeKind kind = TreeKind::BreadthFirst, std::uint64_t seed = 1) {
  const std::string path = shared_model(rel);
  TriangleMesh mesh = prepare_closed_mesh(load_mesh(path), path);
  if (mesh.name.empty()) mesh.name = rel;
  const MeshTopology topo = build_topology(mesh, path);
  SpanningTreeOptions so;
  so.kind = kind;
  so.seed = seed;
  Net net = build_net(mesh, topo, spanning_tree(mesh, topo, so));
  net.seed = seed;
  return net;
}

}  // namespace foldkit::test
