// Geometric and topological features of a net (Hao, Kim & Lien 2018, Table 1), and the four
// normalised ones the hypothesis fitness uses. Exact definitions: docs/paper-method.md.
#pragma once

#include <array>

#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

// The fitness features, each in [0, 1], in this order.
enum FitnessFeature { kLeafRatio = 0, kCutLength = 1, kBorderCutRatio = 2, kHullAreaRatio = 3 };
constexpr int kNumFitnessFeatures = 4;
using FitnessFeatures = std::array<double, kNumFitnessFeatures>;
const char* fitness_feature_name(int k);  // "leaf_ratio", "cut_length", "border_cut_ratio", "hull_area_ratio"

struct NetFeatures {
  // Table 1. Counts and hop lengths are in dual edges; "geodesic" lengths in mm, along the flat
  // layout (sum of distances between centroids of successive faces of the tree path).
  double avg_branch_length = 0;
  double avg_geodesic_branch_length = 0;  // mm
  double avg_node_distance = 0;
  double avg_node_geodesic_distance = 0;  // mm
  int leaf_nodes = 0;                     // faces with no child in the rooted tree
  int one_degree_nodes = 0;               // faces with exactly one child
  int two_degree_nodes = 0;               // faces with exactly two children
  int diameter = 0;                       // longest tree path, in dual edges
  double cut_length_mm = 0;
  double border_cut_length_mm = 0;
  double hull_area_mm2 = 0;    // area of the convex hull of the flat layout
  double avg_node_degree = 0;  // mean number of children over non-leaf faces
  double total_vertex_travel_mm = 0;
  double net_area_mm2 = 0;
  int cut_edges = 0, border_cut_edges = 0;
  // The fitness features (normalised to [0, 1]).
  FitnessFeatures fitness{};
};

// Only the four fitness features (what the genetic unfolder evaluates per individual).
// `sorted_edge_lengths` are the mesh's edge lengths ascending (for the cut-length bounds); pass
// an empty vector to have them computed.
FitnessFeatures compute_fitness_features(const Net& net, const MeshTopology& topo,
                                         const std::vector<double>& sorted_edge_lengths = {});

// Every feature. The net must be a single tree (one piece); forests are measured per piece
// and summed or averaged as documented.
NetFeatures compute_net_features(const Net& net, const MeshTopology& topo);

// Edge lengths (mm) of the mesh, ascending.
std::vector<double> sorted_edge_lengths(const TriangleMesh& mesh, const MeshTopology& topo);

}  // namespace foldkit
