// foldkit kit KIT.toml -o DIR [--jobs N] [--seed S]
// A whole lesson kit (docs/kits.md): every model loaded, simplified, unfolded, certified, laid
// out and rendered into DIR, with DIR/report.json. Exit 1 when some model could not be made.
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "command_registry.hpp"
#include "foldkit/error.hpp"
#include "foldkit/kit/make_kit.hpp"
#include "foldkit/kit/read_kit_spec.hpp"
#include "templates_root.hpp"

namespace foldkit::cli {
namespace {

// The flags bind to the library's KitOptions fields: their defaults are defined there once.
struct KitArgs {
  std::string kit, out;
  std::string unfolder = to_string(KitOptions{}.unfolder);
  KitOptions o;
};

// Progress on stderr. On a terminal: one bar per model (its stage and the search's detail)
// under a line for the whole kit, redrawn in place at most 10 times a second. Otherwise plain
// lines: one when a model enters a stage, one when it is done or failed (with the time), and
// the search's detail at most every 10 s per model, so a log stays short.
class KitProgressView {
 public:
  KitProgressView(const KitSpec& kit, bool tty) : tty_(tty), lines_(kit.models.size()) {
    for (std::size_t i = 0; i < kit.models.size(); ++i) lines_[i].name = kit.models[i].name;
    for (const auto& l : lines_) name_width_ = std::max<int>(name_width_, static_cast<int>(l.name.size()));
    start_ = Clock::now();
  }

  void update(const KitProgress& e) {
    if (e.model < 0 || e.model >= static_cast<int>(lines_.size())) return;
    Line& l = lines_[e.model];
    const bool new_stage = e.stage != l.stage;
    const auto now = Clock::now();
    l.stage = e.stage;
    l.fraction = e.fraction;
    l.message = e.message;
    if (new_stage && e.stage == "load") l.start = now;
    if (e.stage == "done" || e.stage == "failed") {
      l.seconds = std::chrono::duration<double>(now - l.start).count();
      ++finished_;
    }
    if (tty_) {
      if (new_stage || now - last_draw_ > std::chrono::milliseconds(100)) draw(now);
      return;
    }
    const int n = static_cast<int>(lines_.size());
    if (e.stage == "done") {
      std::fprintf(stderr, "[%d/%d] %s: done in %.1f s\n", finished_, n, l.name.c_str(), l.seconds);
    } else if (e.stage == "failed") {
      std::fprintf(stderr, "[%d/%d] %s: FAILED after %.1f s: %s\n", finished_, n, l.name.c_str(), l.seconds,
                   e.message.c_str());
    } else if (new_stage) {
      std::fprintf(stderr, "%s: %s\n", l.name.c_str(), e.stage.c_str());
      l.last_line = now;
    } else if (!e.message.empty() && now - l.last_line > std::chrono::seconds(10)) {
      std::fprintf(stderr, "%s: %s %s\n", l.name.c_str(), e.stage.c_str(), e.message.c_str());
      l.last_line = now;
    }
    std::fflush(stderr);
  }

  // The last state stays on the terminal above the results table.
  void finish() {
    if (tty_ && drawn_ > 0) draw(Clock::now());
  }

 private:
  using Clock = std::chrono::steady_clock;
  struct Line {
    std::string name, stage = "waiting", message;
    double fraction = 0, seconds = 0;
    Clock::time_point start{}, last_line{};
  };

  void draw(Clock::time_point now) {
    last_draw_ = now;
    winsize ws{};
    const int width = ::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 20 ? ws.ws_col : 80;
    std::string out;
    if (drawn_ > 0) out += "\033[" + std::to_string(drawn_) + "A";
    const double all = std::chrono::duration<double>(now - start_).count();
    out += line_text(width, "kit", static_cast<double>(finished_) / lines_.size(),
                     std::to_string(finished_) + "/" + std::to_string(lines_.size()) + " models, " +
                         std::to_string(static_cast<int>(all)) + " s");
    for (const Line& l : lines_) {
      std::string what = l.stage;
      if (l.stage == "done" || l.stage == "failed") {
        char t[32];
        std::snprintf(t, sizeof t, " in %.1f s", l.seconds);
        what += t;
      }
      if (!l.message.empty()) what += " " + l.message;
      out += line_text(width, l.name, l.fraction, what);
    }
    drawn_ = static_cast<int>(lines_.size()) + 1;
    std::fputs(out.c_str(), stderr);
    std::fflush(stderr);
  }

  // One line, cut to the terminal width so that it never wraps (the cursor moves by lines).
  std::string line_text(int width, const std::string& name, double fraction, const std::string& what) const {
    constexpr int kBar = 20;
    const int filled = std::clamp(static_cast<int>(fraction * kBar + 0.5), 0, kBar);
    std::string s = name + std::string(std::max<int>(0, name_width_ - static_cast<int>(name.size())), ' ') + " [" +
                    std::string(filled, '#') + std::string(kBar - filled, '.') + "] " + what;
    if (static_cast<int>(s.size()) > width - 1) s.resize(width - 1);
    return "\r\033[K" + s + "\n";
  }

  bool tty_;
  std::vector<Line> lines_;
  int name_width_ = 3;
  int finished_ = 0;
  int drawn_ = 0;
  Clock::time_point start_, last_draw_{};
};

void run_kit(const KitArgs& a, CommandContext& ctx) {
  const KitSpec kit = read_kit_spec(a.kit);
  const std::string root = templates_root();
  // The material drives cut jobs; checked now so a typo is found before minutes of unfolding.
  const std::string material = root + "/materials/" + kit.material + ".json";
  if (!std::filesystem::exists(material))
    throw InputError(a.kit, "material \"" + kit.material + "\" not found (looked for " + material + ")");
  KitOptions o = a.o;
  o.output_dir = a.out;
  o.paper_templates_dir = root + "/paper";
  o.templates_dir = root;
  o.unfolder = unfold_method_from_string(a.unfolder);
  o.stop.cancel = ctx.cancel;
  auto view = std::make_shared<KitProgressView>(kit, ctx.stderr_is_terminal);
  o.progress = [view](const KitProgress& e) { view->update(e); };
  const KitResult r = make_kit(kit, o);
  view->finish();
  // Per-model progress went to stderr; the results table goes to stdout.
  std::printf("%-16s %6s %6s %7s %6s %7s %8s %8s %8s\n", "model", "faces", "seams", "pieces", "pages", "copies",
              "linear", "uniform", "seconds");
  bool out_of_time = false;
  for (const KitModelResult& m : r.models) {
    const auto yes = [](const PathVerdict& v) { return v.status == PathVerdict::Status::Free ? "yes" : "no"; };
    std::printf("%-16s %6d %6d %7d %6d %7d %8s %8s %8.1f%s\n", m.name.c_str(), m.faces, m.seams, m.pieces, m.pages,
                m.copies, yes(m.linear), yes(m.uniform), m.seconds, m.search_out_of_time ? " *" : "");
    out_of_time = out_of_time || m.search_out_of_time;
    if (!m.error.empty()) std::printf("  %s FAILED: %s\n", m.name.c_str(), m.error.c_str());
  }
  if (out_of_time) std::printf("* the time limit ended the search before --max-nets: a rerun may give another net\n");
  std::printf("%s (%d pages; print %d sheets in all, see its last page)\n", r.kit_pdf_path.c_str(), r.kit_pdf_pages,
              r.sheets_to_print);
  std::printf("%s (%.1f s)\n", r.report_path.c_str(), r.seconds);
  // Ctrl-C: the models not finished are reported as cancelled, the kit as interrupted.
  if (ctx.cancel && ctx.cancel->requested()) ctx.exit_code = kInterrupted;
  else if (!r.all_made) ctx.exit_code = kBadInput;
}

CommandRegistrar reg(90, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<KitArgs>();
  auto* cmd = app.add_subcommand("kit", "Make a lesson kit: every model of KIT.toml unfolded, laid out and rendered");
  cmd->add_option("KIT", a->kit, "Kit file (TOML, see docs/kits.md; templates/kits/*.toml)")->required();
  cmd->add_option("-o,--output", a->out, "Folder for the sheets, nets, layouts and report.json")->required();
  cmd->add_option("--jobs", a->o.jobs, "Models made in parallel")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_option("--seed", a->o.seed, "Kit seed; a model without its own seed gets one derived from it")
      ->capture_default_str();
  cmd->add_option("--unfolder", a->unfolder,
                  "search: foldkit's linear-foldability search; genetic: the paper's plain genetic unfolder")
      ->check(CLI::IsMember({"search", "genetic"}))
      ->capture_default_str();
  cmd->add_option("--max-nets", a->o.stop.budget,
                  "Search budget per model, in nets tried, when no linearly foldable net is found (the same "
                  "seed then gives the same net on any machine)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100000000}))
      ->capture_default_str();
  cmd->add_option("--time-limit", a->o.stop.seconds,
                  "Safety limit in seconds per model search; when it ends a search first the result can differ "
                  "between runs")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-pieces", a->o.max_pieces,
                  "Search: split a net that does not fold linearly into at most N pieces")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--device", a->o.device,
                  "Silhouette model for the per-page GPGL jobs (see foldkit cut --list-devices)")
      ->capture_default_str();
  cmd->add_option("--population", a->o.genetic.population, "Genetic unfolder population")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();
  cmd->add_option("--generations", a->o.genetic.generations, "Genetic unfolder generations (-1: its default)")
      ->capture_default_str();
  CommandContext* c = &ctx;
  cmd->callback([a, c] { run_kit(*a, *c); });
});

}  // namespace
}  // namespace foldkit::cli
