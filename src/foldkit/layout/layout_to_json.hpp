// Writing the layout file (docs/layout-format.md) from a LayoutResult.
#pragma once

#include <string>

#include "foldkit/layout/layout_result.hpp"

namespace foldkit {

std::string layout_to_json(const LayoutResult& layout);

}  // namespace foldkit
