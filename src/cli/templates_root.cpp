#include "templates_root.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace foldkit::cli {

namespace fs = std::filesystem;

std::string installed_templates_beside_executable() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path().parent_path() / "share/foldkit/templates").string();
}

std::string templates_root() {
  const std::string source = std::string(FOLDKIT_SOURCE_DIR) + "/templates";
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("FOLDKIT_TEMPLATES"); env && *env) candidates.emplace_back(env);
  if (std::string beside = installed_templates_beside_executable(); !beside.empty()) candidates.push_back(beside);
  candidates.push_back(source);
  candidates.emplace_back(FOLDKIT_INSTALL_TEMPLATES);
  std::error_code ec;
  for (const std::string& c : candidates)
    if (fs::is_directory(c, ec)) return c;
  return source;
}

}  // namespace foldkit::cli
