// report.json of a kit run (format in docs/kits.md): per model the verdicts a teacher needs
// (does the net fold in one motion?) and what it took.
#pragma once

#include <string>

#include "foldkit/kit/make_kit.hpp"

namespace foldkit {

std::string kit_report_json(const KitSpec& kit, const KitResult& result);

}  // namespace foldkit
