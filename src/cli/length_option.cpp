#include "length_option.hpp"

#include <cstdio>

#include "length_parse.hpp"

namespace foldkit::cli {

CLI::Validator length_in_mm() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto mm = parse_length_mm(text);
        if (!mm) return "'" + text + "' is not a length (use " + std::string(kLengthExamples) + ")";
        // Enough digits that the value survives the round trip through text unchanged.
        char buf[64];
        std::snprintf(buf, sizeof buf, "%.17g", *mm);
        text = buf;
        return {};
      },
      // No description: the type name LENGTH already says it in the help.
      "", "length");
}

CLI::Option* add_length_option(CLI::App* cmd, const std::string& name, double& mm, const std::string& description) {
  return cmd->add_option(name, mm, description + " (mm, or with a unit: 60mm, 6cm, 2.5in)")
      ->transform(length_in_mm())
      ->type_name("LENGTH");
}

}  // namespace foldkit::cli
