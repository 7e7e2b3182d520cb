// What kind of foldkit file a path is (a 3D model, a net, a layout, a kit), for the messages a
// newcomer meets first: a model given where a net is expected should say so and name the
// command that makes the right file, not "not valid JSON".
#pragma once

#include <optional>
#include <string>

namespace foldkit::cli {

enum class FileKind { Unknown, Model, Net, Layout, Kit };

// From the name (.obj/.off/.ply/.stl/.gltf/.glb, .net.json, .layout.json, .toml) and, for other
// .json files, the "format" field. Never throws; Unknown when it cannot tell.
FileKind sniff_file_kind(const std::string& path);

// The kind of input a command's first positional argument is (Unknown: none or any).
FileKind expected_input_kind(const std::string& command);

// One line saying what `path` is and which command makes the file `command` wants, when `path`
// is a file of another kind than `command` reads; nullopt when the kinds agree or are unknown.
std::optional<std::string> wrong_kind_message(const std::string& command, const std::string& path);

// `input` without its foldkit suffixes (heart.obj -> heart, heart.net.json -> heart), in its
// folder: the stem the commands derive default output names from.
std::string output_stem(const std::string& input);

}  // namespace foldkit::cli
