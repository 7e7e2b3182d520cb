// Reading and writing the net file (docs/net-format.md). Every stage that takes a net reads
// it with read_net_file, and writes results with write_net_file (atomically).
#pragma once

#include <cstddef>
#include <string>

#include "foldkit/net/net.hpp"

namespace foldkit {

// Serialises a net to the JSON text of the net file.
std::string net_to_json(const Net& net);
// Parses and validates net JSON (shape of every field, index ranges, tree structure,
// congruence of the flat triangles with the 3D faces). Throws InputError naming `where`.
Net net_from_json(const std::string& text, const std::string& where);

// Net files larger than this are refused before parsing (a JSON document takes about ten
// times its size in memory; a 2 million face net is about 250 MB).
inline constexpr std::size_t kMaxNetFileBytes = std::size_t(256) << 20;

Net read_net_file(const std::string& path);
void write_net_file(const std::string& path, const Net& net);

}  // namespace foldkit
