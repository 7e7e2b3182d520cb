// Subcommands register themselves here (one file per command, cmd_<name>.cpp), so adding a
// command never touches main.cpp. Commands throw foldkit errors; main maps them to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "foldkit/progress.hpp"

namespace foldkit::cli {

// Exit codes shared by every command.
enum ExitCode : int { kOk = 0, kBadInput = 1, kBadUsage = 2, kCollides = 3, kInterrupted = 130 };

struct CommandContext {
  CancelToken* cancel = nullptr;  // set by SIGINT/SIGTERM
  int exit_code = kOk;            // a command may set a non-zero code without throwing
  bool stderr_is_terminal = false;
};

using CommandSetup = std::function<void(CLI::App& app, CommandContext& ctx)>;

struct CommandRegistrar {
  // `order` sorts commands in --help (chain order: info, simplify, net, check, unfold, ...).
  CommandRegistrar(int order, CommandSetup setup);
};

// Progress lines on stderr: a redrawn line on a terminal, plain lines otherwise.
ProgressCallback stderr_progress(const CommandContext& ctx);

}  // namespace foldkit::cli
