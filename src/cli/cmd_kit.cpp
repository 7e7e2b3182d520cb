// foldkit kit KIT.toml -o DIR [--jobs N] [--seed S]
// A whole lesson kit (docs/kits.md): every model loaded, simplified, unfolded, certified, laid
// out and rendered into DIR, with DIR/report.json. Exit 1 when some model could not be made.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "command_registry.hpp"
#include "foldkit/error.hpp"
#include "foldkit/kit/make_kit.hpp"
#include "foldkit/kit/read_kit_spec.hpp"

namespace foldkit::cli {
namespace {

struct KitArgs {
  std::string kit, out;
  int jobs = 1;
  std::uint64_t seed = 1;
  std::string unfolder = "search";
  std::string device = "cameo3";
  double time_limit = 60;
  int max_pieces = 1;
  int population = 400;
  int generations = -1;
};

std::string templates_root() {
  if (const char* env = std::getenv("FOLDKIT_TEMPLATES")) return env;
  return std::string(FOLDKIT_SOURCE_DIR) + "/templates";
}

void run_kit(const KitArgs& a, CommandContext& ctx) {
  const KitSpec kit = read_kit_spec(a.kit);
  const std::string root = templates_root();
  // The material drives cut jobs; checked now so a typo is found before minutes of unfolding.
  const std::string material = root + "/materials/" + kit.material + ".json";
  if (!std::filesystem::exists(material))
    throw InputError(a.kit, "material \"" + kit.material + "\" not found (looked for " + material + ")");
  KitOptions o;
  o.output_dir = a.out;
  o.paper_templates_dir = root + "/paper";
  o.templates_dir = root;
  o.device = a.device;
  o.seed = a.seed;
  o.jobs = a.jobs;
  o.unfolder = a.unfolder == "genetic" ? KitUnfolder::Genetic : KitUnfolder::Search;
  o.time_limit_seconds = a.time_limit;
  o.max_pieces = a.max_pieces;
  o.population = a.population;
  o.generations = a.generations;
  o.cancel = ctx.cancel;
  o.progress = stderr_progress(ctx);
  const KitResult r = make_kit(kit, o);
  // Per-model progress went to stderr; the results table goes to stdout.
  std::printf("%-16s %6s %6s %7s %8s %8s %8s\n", "model", "faces", "seams", "pieces", "linear", "uniform", "seconds");
  for (const KitModelResult& m : r.models) {
    const auto yes = [](const PathVerdict& v) { return v.status == PathVerdict::Status::Free ? "yes" : "no"; };
    std::printf("%-16s %6d %6d %7d %8s %8s %8.1f\n", m.name.c_str(), m.faces, m.seams, m.pieces, yes(m.linear),
                yes(m.uniform), m.seconds);
    if (!m.error.empty()) std::printf("  %s FAILED: %s\n", m.name.c_str(), m.error.c_str());
  }
  std::printf("%s (%d pages)\n", r.kit_pdf_path.c_str(), r.kit_pdf_pages);
  std::printf("%s\n", r.report_path.c_str());
  if (!r.all_made) ctx.exit_code = kBadInput;
}

CommandRegistrar reg(90, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<KitArgs>();
  auto* cmd = app.add_subcommand("kit", "Make a lesson kit: every model of KIT.toml unfolded, laid out and rendered");
  cmd->add_option("KIT", a->kit, "Kit file (TOML, see docs/kits.md; templates/kits/*.toml)")->required();
  cmd->add_option("-o,--output", a->out, "Folder for the sheets, nets, layouts and report.json")->required();
  cmd->add_option("--jobs", a->jobs, "Models made in parallel")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--seed", a->seed, "Kit seed; a model without its own seed gets one derived from it")
      ->capture_default_str();
  cmd->add_option("--unfolder", a->unfolder,
                  "search: foldkit's linear-foldability search; genetic: the paper's plain genetic unfolder")
      ->check(CLI::IsMember({"search", "genetic"}))->capture_default_str();
  cmd->add_option("--time-limit", a->time_limit, "Search seconds per model when no linearly foldable net is found")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--max-pieces", a->max_pieces, "Search: split a net that does not fold linearly into at most N pieces")
      ->check(CLI::Range(1, 100))->capture_default_str();
  cmd->add_option("--device", a->device, "Silhouette model for the per-page GPGL jobs (see foldkit cut --list-devices)")
      ->capture_default_str();
  cmd->add_option("--population", a->population, "Genetic unfolder population")
      ->check(CLI::Range(2, 100000))->capture_default_str();
  cmd->add_option("--generations", a->generations, "Genetic unfolder generations (-1: its default)")
      ->capture_default_str();
  CommandContext* c = &ctx;
  cmd->callback([a, c] { run_kit(*a, *c); });
});

}  // namespace
}  // namespace foldkit::cli
