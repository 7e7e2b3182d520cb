// `foldkit bench corpus`: every model of ../shared/models (organs, atlas, classic, paper, the
// glTF Duck) through the default chain a user gets — prepare (repair auto, part default, 200
// faces) and a certified linear unfold — with the table of docs/benchmarks.md.
#pragma once

#include <CLI/CLI.hpp>

#include "command_registry.hpp"

namespace foldkit::cli {

void add_bench_corpus(CLI::App* bench, CommandContext& ctx);

}  // namespace foldkit::cli
