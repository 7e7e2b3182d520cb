// foldkit export NET.json -o OUT.fold|OUT.gltf [--path linear|uniform] [--frames N]
#include <filesystem>
#include <iostream>

#include "command_registry.hpp"
#include "foldkit/error.hpp"
#include "foldkit/fold/export_net.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/net/net_file.hpp"

namespace foldkit::cli {
namespace {

struct ExportArgs {
  std::string net, out, path = "linear";
  int frames = AnimationOptions{}.frames;  // the library's defaults
  double seconds = AnimationOptions{}.seconds;
};

CommandRegistrar reg(55, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<ExportArgs>();
  auto* cmd = app.add_subcommand("export", "Export a net as FOLD (.fold) or as a glTF folding animation (.gltf)");
  cmd->add_option("NET", a->net, "Net file (JSON)")->required();
  cmd->add_option("-o,--output", a->out, "OUT.fold (crease pattern) or OUT.gltf (animation)")->required();
  cmd->add_option("--path", a->path, "Folding path of the animation: linear or uniform")
      ->check(CLI::IsMember({"linear", "uniform"}))
      ->capture_default_str();
  cmd->add_option("--frames", a->frames, "Animation keyframes")->check(CLI::Range(2, 10000))->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "Animation length")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->callback([a]() {
    const std::string ext = std::filesystem::path(a->out).extension().string();
    if (ext != ".fold" && ext != ".gltf") throw UsageError("output must end in .fold or .gltf: " + a->out);
    const Net net = read_net_file(a->net);
    if (ext == ".fold") {
      write_file_atomic(a->out, net_to_fold(net));
    } else {
      AnimationOptions o;
      o.path = fold_path_from_string(a->path);
      o.frames = a->frames;
      o.seconds = a->seconds;
      write_file_atomic(a->out, net_to_gltf_animation(net, o));
    }
    std::cout << a->out << ": " << net.num_faces() << " faces\n";
  });
});

}  // namespace
}  // namespace foldkit::cli
