// foldkit net MODEL --tree bfs|dfs|random|steepest-edge [--seed S] -o NET.json
// Simple nets: for tests and as the "arbitrary net" baseline of the paper.
#include <iostream>

#include "command_registry.hpp"
#include "foldkit/mesh/mesh_topology.hpp"
#include "foldkit/net/build_net.hpp"
#include "foldkit/net/flat_overlap.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/net/spanning_tree.hpp"
#include "model_input.hpp"

namespace foldkit::cli {
namespace {

struct NetArgs {
  std::string model, out, tree = "bfs", unit = "auto";
  std::uint64_t seed = 1;
  int root = -1;
  ModelPrepArgs prep;
};

CommandRegistrar reg(30, [](CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<NetArgs>();
  auto* cmd = app.add_subcommand("net", "Build a simple net (spanning tree of the dual graph) of a model");
  cmd->add_option("MODEL", args->model, "Model file (OBJ, OFF, PLY, STL, glTF, GLB)")->required();
  cmd->add_option("-o,--output", args->out, "Net file to write (JSON, see docs/net-format.md)")->required();
  cmd->add_option("--tree", args->tree, "Tree: bfs, dfs, random, steepest-edge")
      ->check(CLI::IsMember({"bfs", "dfs", "random", "steepest-edge"}))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed for random and steepest-edge trees")->capture_default_str();
  cmd->add_option("--root", args->root, "Root face (default: the face nearest the centroid)");
  cmd->add_option("--unit", args->unit,
                  "What one model unit is: auto (m for glTF/GLB, mm for the other formats), mm, cm, m, in")
      ->capture_default_str();
  add_model_prep_options(cmd, args->prep);
  cmd->callback([args, &ctx]() {
    TriangleMesh mesh = load_model_for_folding(args->model, args->unit, args->prep, 0, ctx).mesh;
    const MeshTopology topo = build_topology(mesh, args->model);
    SpanningTreeOptions so;
    so.kind = tree_kind_from_string(args->tree);
    so.seed = args->seed;
    so.root = args->root;
    Net net = build_net(mesh, topo, spanning_tree(mesh, topo, so));
    net.source = args->model;
    net.generator = "net --tree " + args->tree;
    net.seed = args->seed;
    const auto overlaps = flat_overlaps(net);
    write_net_file(args->out, net);
    std::cout << args->out << ": " << net.num_faces() << " faces, " << net.roots().size() << " piece(s), "
              << overlaps.size() << " overlapping face pairs in the flat layout\n";
  });
});

}  // namespace
}  // namespace foldkit::cli
