// Options that take a length (--height 60mm, --margin 1cm, --gap 2): CLI11 options whose text is
// turned into millimetres by length_parse.hpp before it is stored, so every command accepts
// the same units and says the same thing about a bad one.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace foldkit::cli {

// The CLI11 transformer: replaces the option's text by its value in mm, or fails with a message
// naming the text and the accepted forms.
CLI::Validator length_in_mm();

// add_option(name, mm, description) with the transformer and the type name LENGTH; the help
// says bare numbers are millimetres.
CLI::Option* add_length_option(CLI::App* cmd, const std::string& name, double& mm, const std::string& description);

}  // namespace foldkit::cli
