// Where the CLI finds its templates (paper presets, materials, kits): one rule for every command.
#pragma once

#include <string>

namespace foldkit::cli {

// PREFIX/share/foldkit/templates for an executable installed as PREFIX/bin/foldkit, found
// from the running executable (so a prefix moved elsewhere still works); empty when unknown.
std::string installed_templates_beside_executable();

// The first folder that exists of: $FOLDKIT_TEMPLATES, the installed templates beside the
// executable, the source tree's templates/ and the configured install prefix's
// share/foldkit/templates; the source tree's when none exists (the error then names it).
std::string templates_root();

}  // namespace foldkit::cli
