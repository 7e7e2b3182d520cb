#include "file_kind.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

namespace foldkit::cli {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool is_model_extension(const std::string& ext) {
  static const char* const kModels[] = {".obj", ".off", ".ply", ".stl", ".gltf", ".glb"};
  return std::any_of(std::begin(kModels), std::end(kModels), [&](const char* e) { return ext == e; });
}

// The "format" field of a JSON file of a sane size, or "" when it has none or is no JSON.
std::string json_format_field(const std::string& path) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size > (64u << 20)) return {};
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object() || !j.contains("format") || !j["format"].is_string()) return {};
  return j["format"].get<std::string>();
}

std::string kind_name(FileKind k) {
  switch (k) {
    case FileKind::Model: return "a 3D model";
    case FileKind::Net: return "a net file";
    case FileKind::Layout: return "a layout file (laid-out sheets)";
    case FileKind::Kit: return "a kit file";
    case FileKind::Unknown: break;
  }
  return "a file";
}

std::string wanted_name(FileKind k) {
  switch (k) {
    case FileKind::Model: return "a 3D model (OBJ, OFF, PLY, STL, glTF, GLB)";
    case FileKind::Net: return "a net (NAME.net.json)";
    case FileKind::Layout: return "a layout (NAME.layout.json)";
    case FileKind::Kit: return "a kit file (KIT.toml)";
    case FileKind::Unknown: break;
  }
  return "another file";
}

// The command that turns a file of kind `have` into one of kind `want`.
std::string how_to_make(FileKind have, FileKind want, const std::string& path) {
  const std::string stem = output_stem(path);
  if (have == FileKind::Model && want == FileKind::Net)
    return "make its net with `foldkit unfold " + path + "` (writes " + stem +
           ".net.json), or go straight to a "
           "PDF with `foldkit make " +
           path + "`";
  if (have == FileKind::Model && want == FileKind::Layout)
    return "`foldkit make " + path + "` writes " + stem + ".layout.json (and the PDF) for it";
  if (have == FileKind::Model && want == FileKind::Kit)
    return "for one model use `foldkit make " + path + "`; a kit file lists several (docs/kits.md)";
  if (have == FileKind::Net && want == FileKind::Layout)
    return "lay it out first with `foldkit layout " + path + "` (writes " + stem + ".pdf and " + stem + ".layout.json)";
  if (have == FileKind::Net && want == FileKind::Model)
    return "it was made from a model already: print it with `foldkit layout " + path +
           "`, check it with "
           "`foldkit check " +
           path + "`";
  if (have == FileKind::Layout && want == FileKind::Net)
    return "it is already laid out: cut it with `foldkit cut " + path +
           "`; the net it came from is the "
           "NAME.net.json it names";
  if (have == FileKind::Layout && want == FileKind::Model)
    return "it is already laid out: cut it with `foldkit cut " + path + "`";
  if (have == FileKind::Kit) return "make the kit with `foldkit kit " + path + " -o DIR`";
  return "see `foldkit --help`";
}

}  // namespace

FileKind sniff_file_kind(const std::string& path) {
  const std::string name = lower(std::filesystem::path(path).filename().string());
  if (ends_with(name, ".net.json")) return FileKind::Net;
  if (ends_with(name, ".layout.json")) return FileKind::Layout;
  const std::string ext = lower(std::filesystem::path(path).extension().string());
  if (is_model_extension(ext)) return FileKind::Model;
  if (ext == ".toml") return FileKind::Kit;
  if (ext == ".json") {
    const std::string format = json_format_field(path);
    if (format == "foldkit-net") return FileKind::Net;
    if (format == "foldkit-layout") return FileKind::Layout;
  }
  return FileKind::Unknown;
}

FileKind expected_input_kind(const std::string& command) {
  static const std::pair<const char*, FileKind> kInputs[] = {
      {"info", FileKind::Model},   {"simplify", FileKind::Model}, {"net", FileKind::Model},
      {"unfold", FileKind::Model}, {"make", FileKind::Model},     {"learn", FileKind::Model},
      {"appt", FileKind::Model},   {"check", FileKind::Net},      {"features", FileKind::Net},
      {"plan", FileKind::Net},     {"export", FileKind::Net},     {"layout", FileKind::Net},
      {"simulate", FileKind::Net}, {"cut", FileKind::Layout},     {"kit", FileKind::Kit}};
  for (const auto& [name, kind] : kInputs)
    if (command == name) return kind;
  return FileKind::Unknown;
}

std::optional<std::string> wrong_kind_message(const std::string& command, const std::string& path) {
  const FileKind want = expected_input_kind(command);
  if (want == FileKind::Unknown || !std::filesystem::is_regular_file(path)) return std::nullopt;
  const FileKind have = sniff_file_kind(path);
  if (have == FileKind::Unknown || have == want) return std::nullopt;
  return path + " is " + kind_name(have) + ", but `foldkit " + command + "` reads " + wanted_name(want) + ": " +
         how_to_make(have, want, path);
}

std::string output_stem(const std::string& input) {
  std::filesystem::path p(input);
  std::string name = p.filename().string();
  for (const char* suffix : {".net.json", ".layout.json"})
    if (ends_with(lower(name), suffix)) {
      name.resize(name.size() - std::char_traits<char>::length(suffix));
      return (p.parent_path() / name).string();
    }
  return (p.parent_path() / p.stem()).string();
}

}  // namespace foldkit::cli
