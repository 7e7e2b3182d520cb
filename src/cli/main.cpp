// The foldkit command-line program: the only place that prints errors and picks exit codes.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "command_registry.hpp"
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

CommandRegistrar::CommandRegistrar(int order, CommandSetup setup) {
  registry().emplace_back(order, std::move(setup));
}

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
    if (tty)
      std::fprintf(stderr, "\r\033[K%s", line.c_str());
    else
      std::fprintf(stderr, "%s\n", line.c_str());
    if (tty && last) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  };
}

}  // namespace foldkit::cli

int main(int argc, char** argv) {
  using namespace foldkit;
  using namespace foldkit::cli;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  CLI::App app{"foldkit: linearly foldable paper nets from 3D models, printed and cut"};
  app.set_version_flag("--version", std::string("foldkit ") + FOLDKIT_VERSION);
  app.require_subcommand(1);
  CommandContext ctx;
  ctx.cancel = &g_cancel;
  ctx.stderr_is_terminal = isatty(fileno(stderr));
  auto& reg = registry();
  std::stable_sort(reg.begin(), reg.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [order, setup] : reg) setup(app, ctx);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kBadUsage;
  } catch (const UsageError& e) {
    std::cerr << "foldkit: " << e.what() << "\n";
    return kBadUsage;
  } catch (const InputError& e) {
    std::cerr << "foldkit: " << e.what() << "\n";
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
