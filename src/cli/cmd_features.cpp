// foldkit features NET.json [--json]
// The net features of Hao, Kim & Lien 2018 (Table 1) and the four normalised fitness features.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "foldkit/learn/net_features.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/net_file.hpp"

namespace foldkit::cli {
namespace {

struct FeaturesArgs {
  std::string net;
  bool json = false;
};

CommandRegistrar reg(45, [](CLI::App& app, CommandContext&) {
  auto a = std::make_shared<FeaturesArgs>();
  auto* cmd = app.add_subcommand("features", "Geometric and topological features of a net (the paper's Table 1)");
  cmd->add_option("NET", a->net, "Net file (JSON)")->required();
  cmd->add_flag("--json", a->json, "Print the features as JSON");
  cmd->callback([a]() {
    const Net net = read_net_file(a->net);
    const MeshTopology topo = build_topology(net.mesh, a->net);
    const NetFeatures f = compute_net_features(net, topo);
    nlohmann::json j = {{"net", a->net},
                        {"faces", net.num_faces()},
                        {"avg_branch_length", f.avg_branch_length},
                        {"avg_geodesic_branch_length_mm", f.avg_geodesic_branch_length},
                        {"avg_node_distance", f.avg_node_distance},
                        {"avg_node_geodesic_distance_mm", f.avg_node_geodesic_distance},
                        {"leaf_nodes", f.leaf_nodes},
                        {"one_degree_nodes", f.one_degree_nodes},
                        {"two_degree_nodes", f.two_degree_nodes},
                        {"diameter", f.diameter},
                        {"cut_length_mm", f.cut_length_mm},
                        {"border_cut_length_mm", f.border_cut_length_mm},
                        {"hull_area_mm2", f.hull_area_mm2},
                        {"avg_node_degree", f.avg_node_degree},
                        {"total_vertex_travel_mm", f.total_vertex_travel_mm},
                        {"net_area_mm2", f.net_area_mm2},
                        {"cut_edges", f.cut_edges},
                        {"border_cut_edges", f.border_cut_edges}};
    nlohmann::json fit = nlohmann::json::object();
    for (int k = 0; k < kNumFitnessFeatures; ++k) fit[fitness_feature_name(k)] = f.fitness[k];
    j["fitness_features"] = fit;
    if (a->json) {
      std::cout << j.dump(2) << "\n";
      return;
    }
    std::printf("%s: %d faces\n", a->net.c_str(), net.num_faces());
    std::printf("  avg. branch length            %10.3f\n", f.avg_branch_length);
    std::printf("  avg. geodesic branch length   %10.3f mm\n", f.avg_geodesic_branch_length);
    std::printf("  avg. node distance            %10.3f\n", f.avg_node_distance);
    std::printf("  avg. node geodesic distance   %10.3f mm\n", f.avg_node_geodesic_distance);
    std::printf("  leaf nodes                    %10d\n", f.leaf_nodes);
    std::printf("  one-degree nodes              %10d\n", f.one_degree_nodes);
    std::printf("  two-degree nodes              %10d\n", f.two_degree_nodes);
    std::printf("  diameter                      %10d\n", f.diameter);
    std::printf("  cut length                    %10.3f mm (%d edges)\n", f.cut_length_mm, f.cut_edges);
    std::printf("  border-cut length             %10.3f mm (%d edges)\n", f.border_cut_length_mm, f.border_cut_edges);
    std::printf("  hull area                     %10.3f mm^2 (net %.3f mm^2)\n", f.hull_area_mm2, f.net_area_mm2);
    std::printf("  avg. node degree              %10.3f\n", f.avg_node_degree);
    std::printf("  total vertex travel distance  %10.3f mm\n", f.total_vertex_travel_mm);
    std::printf("  fitness features:");
    for (int k = 0; k < kNumFitnessFeatures; ++k) std::printf(" %s %.4f", fitness_feature_name(k), f.fitness[k]);
    std::printf("\n");
  });
});

}  // namespace
}  // namespace foldkit::cli
