// A guard for JSON files read by foldkit (net, layout): refuse absurd nesting before parsing,
// because nlohmann's dump() and every recursive walk of the document would otherwise exhaust
// the stack on a hostile file such as 100 000 nested brackets.
#pragma once

#include <string>
#include <string_view>

namespace foldkit {

// Real foldkit files nest fewer than 10 levels.
inline constexpr int kMaxJsonNesting = 64;

// Throws InputError naming `where` if brackets outside strings nest deeper than `max_depth`.
void check_json_nesting(std::string_view text, const std::string& where, int max_depth = kMaxJsonNesting);

}  // namespace foldkit
