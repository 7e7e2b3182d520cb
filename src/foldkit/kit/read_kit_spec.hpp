// Reading a kit file (TOML via toml++). Every problem is an InputError naming the file and,
// where toml++ knows it, the line: syntax errors, missing or unknown keys (typos are caught
// rather than silently ignored), wrong types and out-of-range values.
#pragma once

#include <string>

#include "foldkit/kit/kit_spec.hpp"

namespace foldkit {

// Reads and validates `path`. Mesh paths are resolved against the kit file's folder; they are
// not opened here (the kit command reports a missing mesh when it loads it).
KitSpec read_kit_spec(const std::string& path);

// The same from text already in memory; `path` names the source in messages and is the base
// for relative mesh paths.
KitSpec parse_kit_spec(const std::string& text, const std::string& path);

}  // namespace foldkit
