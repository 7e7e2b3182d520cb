// The foldkit command-line program: the only place that prints errors and picks exit codes.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <utility>
#include <vector>

#include "command_registry.hpp"
#include "file_kind.hpp"
#include "foldkit/error.hpp"

namespace foldkit::cli {

namespace {
std::vector<std::pair<int, CommandSetup>>& registry() {
  static std::vector<std::pair<int, CommandSetup>> r;
  return r;
}
CancelToken g_cancel;
extern "C" void on_signal(int) { g_cancel.request(); }
}  // namespace

CommandRegistrar::CommandRegistrar(int order, CommandSetup setup) { registry().emplace_back(order, std::move(setup)); }

ProgressCallback stderr_progress(const CommandContext& ctx) {
  const bool tty = ctx.stderr_is_terminal;
  // Throttled: a terminal line is redrawn at most 10 times a second, a log gets at most one
  // line a second per stage (plus the first and the last).
  struct State {
    std::string stage;
    std::chrono::steady_clock::time_point last{};
  };
  auto state = std::make_shared<State>();
  return [tty, state](const ProgressEvent& e) {
    const auto now = std::chrono::steady_clock::now();
    const bool last = e.fraction >= 1.0;
    const auto gap = tty ? std::chrono::milliseconds(100) : std::chrono::milliseconds(1000);
    if (e.stage == state->stage && !last && now - state->last < gap) return;
    state->stage = e.stage;
    state->last = now;
    std::string line = e.stage;
    if (e.fraction >= 0) {
      const int width = 20;
      const int filled = std::clamp(static_cast<int>(e.fraction * width + 0.5), 0, width);
      line += " [" + std::string(filled, '#') + std::string(width - filled, '.') + "]";
    }
    if (!e.message.empty()) line += " " + e.message;
    if (tty) std::fprintf(stderr, "\r\033[K%s", line.c_str());
    else std::fprintf(stderr, "%s\n", line.c_str());
    if (tty && last) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

namespace {

// The command list grouped by task, in the order a newcomer needs them. A command missing here
// (a new one) lands in "More"; the hidden helpers (completion, man) have no group.
const char* task_group(const std::string& command) {
  static const std::pair<const char*, const char*> kGroups[] = {
      {"make", "Make (model to printable PDF)"},
      {"kit", "Make (model to printable PDF)"},
      {"serve", "Make (model to printable PDF)"},
      {"info", "Inspect"},
      {"check", "Inspect"},
      {"simplify", "Fold"},
      {"net", "Fold"},
      {"unfold", "Fold"},
      {"export", "Fold"},
      {"simulate", "Fold"},
      {"layout", "Print"},
      {"cut", "Cut"},
      {"plotters", "Cut"},
      {"features", "Learn (the founding paper's method) and measure"},
      {"learn", "Learn (the founding paper's method) and measure"},
      {"plan", "Learn (the founding paper's method) and measure"},
      {"appt", "Learn (the founding paper's method) and measure"},
      {"bench", "Learn (the founding paper's method) and measure"},
      {"completion", ""},
      {"man", ""}};
  for (const auto& [name, group] : kGroups)
    if (command == name) return group;
  return "More";
}

constexpr const char* kQuickStart =
    "Quick start:\n"
    "  foldkit heart.obj                     heart.pdf beside it: sheets with tabs, how it folds\n"
    "  foldkit heart.obj --height 6cm -o out/heart.pdf --paper letter\n"
    "  foldkit COMMAND --help                every option of a command (man foldkit-COMMAND)";

constexpr const char* kGroupOrder[] = {"Make (model to printable PDF)",
                                       "Inspect",
                                       "Fold",
                                       "Print",
                                       "Cut",
                                       "Learn (the founding paper's method) and measure",
                                       "More"};

void group_commands(CLI::App& app) {
  for (CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) c->group(task_group(c->get_name()));
}

// CLI11 lists groups in the order their first command was registered, which is chain order
// (learn's commands come before layout); the top-level help lists them by task instead.
class TaskFormatter : public CLI::Formatter {
 public:
  std::string make_subcommands(const CLI::App* app, CLI::AppFormatMode mode) const override {
    if (app->get_parent() != nullptr || mode == CLI::AppFormatMode::All)
      return CLI::Formatter::make_subcommands(app, mode);
    std::ostringstream out;
    for (const char* group : kGroupOrder) {
      const auto commands = app->get_subcommands([&](const CLI::App* c) { return c->get_group() == group; });
      if (commands.empty()) continue;
      out << "\n" << group << ":\n";
      for (const CLI::App* c : commands) out << make_subcommand(c);
    }
    return out.str();
  }
};

bool is_command(const CLI::App& app, const std::string& word) {
  return !app.get_subcommands([&](const CLI::App* c) { return c->get_name() == word; }).empty();
}

// `foldkit heart.obj ...` is `foldkit make heart.obj ...`: the first word is no command and
// names a model file (or at least looks like one).
bool is_model_shorthand(const CLI::App& app, const std::string& word) {
  if (word.empty() || word[0] == '-' || is_command(app, word)) return false;
  return sniff_file_kind(word) == FileKind::Model;
}

// The InputError's message, or one naming what the input is and which command makes the file
// the command wants (a model given to layout, a net given to cut).
std::string input_error_message(const CLI::App& app, const std::exception& e) {
  for (const CLI::App* cmd : app.get_subcommands()) {
    for (const CLI::Option* o : cmd->get_options([](const CLI::Option* o) { return o->get_positional(); })) {
      if (o->results().empty()) continue;
      if (auto hint = wrong_kind_message(cmd->get_name(), o->results().front())) return *hint;
      break;  // only the first positional is the command's input
    }
  }
  return e.what();
}

}  // namespace

}  // namespace foldkit::cli

int main(int argc, char** argv) {
  using namespace foldkit;
  using namespace foldkit::cli;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  CLI::App app{"foldkit: linearly foldable paper nets from 3D models, printed and cut", "foldkit"};
  // Before the commands are added: each inherits its parent's formatter.
  app.formatter(std::make_shared<TaskFormatter>());
  app.set_version_flag("--version", std::string("foldkit ") + FOLDKIT_VERSION);
  app.require_subcommand(0, 1);
  app.footer(kQuickStart);
  CommandContext ctx;
  ctx.cancel = &g_cancel;
  ctx.stderr_is_terminal = isatty(fileno(stderr));
  auto& reg = registry();
  std::stable_sort(reg.begin(), reg.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : reg) setup(app, ctx);
  group_commands(app);

  // `foldkit` alone: the commands by task and the quick start, not "A subcommand is required".
  if (argc < 2 || std::string(argv[1]) == "help") {
    std::cout << app.help();
    return kOk;
  }
  std::vector<std::string> args(argv + 1, argv + argc);
  if (is_model_shorthand(app, args.front())) {
    args.insert(args.begin(), "make");
  } else if (args.front()[0] != '-' && !is_command(app, args.front())) {
    if (auto hint = wrong_kind_message("make", args.front())) std::cerr << "foldkit: " << *hint << "\n";
    else
      std::cerr << "foldkit: '" << args.front() << "' is neither a command nor a model file (OBJ, OFF, PLY, STL, "
                << "glTF, GLB); `foldkit` alone lists the commands\n";
    return kBadUsage;
  }
  // CLI11 takes the arguments last to first.
  std::reverse(args.begin(), args.end());

  try {
    app.parse(args);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadUsage;
  } catch (const Cancelled&) {  // a stage stopped by Ctrl-C: said below, as for every command
    ctx.exit_code = kInterrupted;
  } catch (const UsageError& e) {
    std::cerr << "foldkit: " << e.what() << "\n";
    return kBadUsage;
  } catch (const InputError& e) {
    std::cerr << "foldkit: " << input_error_message(app, e) << "\n";
    return kBadInput;
  } catch (const OutputError& e) {
    std::cerr << "foldkit: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "foldkit: internal error: " << e.what() << "\n";
    return kBadInput;
  }
  const int code = g_cancel.requested() && ctx.exit_code == kOk ? kInterrupted : ctx.exit_code;
  // Say so: a command stopped by Ctrl-C may otherwise end without a word.
  if (code == kInterrupted) std::cerr << "foldkit: interrupted (every file is written whole or not at all)\n";
  return code;
}
