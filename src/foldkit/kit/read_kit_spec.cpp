#include "foldkit/kit/read_kit_spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit {

namespace {

// Messages point at "file:line" so a teacher editing a kit can find the spot.
class KitReader {
 public:
  explicit KitReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& what) const {
    if (node && node->source().begin.line > 0)
      throw InputError(path_ + ":" + std::to_string(node->source().begin.line), what);
    throw InputError(path_, what);
  }
  [[noreturn]] void fail_at(const toml::source_region& where, const std::string& what) const {
    if (where.begin.line > 0) throw InputError(path_ + ":" + std::to_string(where.begin.line), what);
    throw InputError(path_, what);
  }

  // Rejects keys the format does not define (a misspelt "hieght_mm" would otherwise be
  // ignored and the default used without a word).
  void only_keys(const toml::table& table, std::initializer_list<const char*> allowed,
                 const std::string& context) const {
    for (auto&& [key, node] : table) {
      const std::string_view name = key.str();  // clang 14 cannot capture a structured binding
      const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return name == a; });
      if (!known) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail_at(key.source(), "unknown key '" + context + std::string(key.str()) + "' (expected one of: " + list + ")");
      }
    }
  }

  static std::string type_name(const toml::node& node) {
    std::ostringstream s;
    s << node.type();
    return s.str();
  }

  std::optional<std::string> string(const toml::table& t, const char* key, const std::string& context) const {
    const toml::node* node = t.get(key);
    if (!node) return std::nullopt;
    if (!node->is_string()) fail(node, context + key + " must be a string, not " + type_name(*node));
    return node->value<std::string>();
  }

  std::optional<std::int64_t> integer(const toml::table& t, const char* key, std::int64_t lo, std::int64_t hi,
                                      const std::string& context) const {
    const toml::node* node = t.get(key);
    if (!node) return std::nullopt;
    if (!node->is_integer()) fail(node, context + key + " must be a whole number, not " + type_name(*node));
    const std::int64_t v = *node->value<std::int64_t>();
    if (v < lo || v > hi)
      fail(node, context + key + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + " (got " +
                     std::to_string(v) + ")");
    return v;
  }

  std::optional<double> number(const toml::table& t, const char* key, double lo, double hi,
                               const std::string& context) const {
    const toml::node* node = t.get(key);
    if (!node) return std::nullopt;
    if (!node->is_number()) fail(node, context + key + " must be a number, not " + type_name(*node));
    const double v = *node->value<double>();
    if (!std::isfinite(v) || v <= lo || v > hi) {
      std::ostringstream s;
      s << context << key << " must be greater than " << lo << " and at most " << hi << " (got " << v << ")";
      fail(node, s.str());
    }
    return v;
  }

  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

bool is_identifier(const std::string& s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
  });
}

// "A4", "letter" or "300x200" (mm); the kit command looks the name up.
bool is_paper_spec(const std::string& s) {
  if (is_identifier(s)) return true;
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos || x == 0 || x + 1 == s.size()) return false;
  auto numeric = [](const std::string& part) {
    return !part.empty() && std::all_of(part.begin(), part.end(),
                                        [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; });
  };
  return numeric(s.substr(0, x)) && numeric(s.substr(x + 1));
}

void check_unit(const KitReader& r, const toml::table& t, const std::string& unit, const std::string& context) {
  if (unit != "auto" && unit != "mm" && unit != "cm" && unit != "m" && unit != "in")
    r.fail(t.get("unit"), context + "unit must be one of auto, mm, cm, m, in (got '" + unit + "')");
}

toml::table parse_toml(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ":" + std::to_string(e.source().begin.column),
                     "not valid TOML: " + std::string(e.description()));
  }
}

// The top-level keys other than [defaults] and [[models]].
void read_kit_fields(const KitReader& r, const toml::table& root, KitSpec& kit) {
  if (auto format = r.string(root, "format", ""); format && *format != "foldkit-kit")
    r.fail(root.get("format"), "format must be \"foldkit-kit\" (got \"" + *format + "\")");
  r.integer(root, "version", 1, 1, "");  // only version 1 exists
  kit.title = r.string(root, "title", "").value_or("");
  if (kit.title.empty()) r.fail(root.get("title"), "title is missing or empty");
  kit.description = r.string(root, "description", "").value_or("");
  kit.audience = r.string(root, "audience", "").value_or("");
  kit.paper = r.string(root, "paper", "").value_or(kit.paper);
  if (!is_paper_spec(kit.paper))
    r.fail(root.get("paper"),
           "paper must be a preset name such as \"A4\" or a size \"WxH\" in mm "
           "(got \"" +
               kit.paper + "\")");
  kit.material = r.string(root, "material", "").value_or(kit.material);
  if (!is_identifier(kit.material))
    r.fail(root.get("material"),
           "material must be a template name such as \"card-160gsm\" (got \"" + kit.material + "\")");
  kit.copies = static_cast<int>(r.integer(root, "copies", 1, 1000, "").value_or(1));
}

// [defaults] fill in what a model leaves out.
KitModel read_defaults(const KitReader& r, const toml::table& root) {
  KitModel defaults;
  if (const toml::node* node = root.get("defaults")) {
    const toml::table* t = node->as_table();
    if (!t) r.fail(node, "defaults must be a table ([defaults])");
    r.only_keys(*t, {"unit", "height_mm", "faces", "copies"}, "defaults.");
    defaults.unit = r.string(*t, "unit", "defaults.").value_or(defaults.unit);
    check_unit(r, *t, defaults.unit, "defaults.");
    defaults.height_mm = r.number(*t, "height_mm", 0, 5000, "defaults.").value_or(defaults.height_mm);
    defaults.faces = static_cast<int>(r.integer(*t, "faces", 4, 1'000'000, "defaults.").value_or(defaults.faces));
    defaults.copies = static_cast<int>(r.integer(*t, "copies", 1, 1000, "defaults.").value_or(defaults.copies));
  }
  return defaults;
}

// The [[models]] sections: a non-empty array of tables.
const toml::array& models_array(const KitReader& r, const toml::table& root) {
  const toml::node* models_node = root.get("models");
  if (!models_node) r.fail(nullptr, "no models: add at least one [[models]] table");
  const toml::array* models = models_node->as_array();
  if (models && models->empty()) r.fail(models_node, "no models: add at least one [[models]] table");
  if (!models || !models->is_array_of_tables())
    r.fail(models_node, "models must be an array of tables ([[models]] sections)");
  return *models;
}

// One [[models]] table over the defaults; `context` ("models[i].") prefixes its messages,
// `names` holds the earlier models' names, `base` is the kit file's folder (mesh paths are
// relative to it).
KitModel read_model(const KitReader& r, const toml::table& t, const std::string& context, const KitModel& defaults,
                    const std::filesystem::path& base, std::set<std::string>& names) {
  r.only_keys(t, {"name", "mesh", "unit", "height_mm", "faces", "copies", "seed", "part", "repair"}, context);
  KitModel m = defaults;
  m.name = r.string(t, "name", context).value_or("");
  if (m.name.empty()) r.fail(&t, context + "name is missing or empty");
  if (!is_identifier(m.name))
    r.fail(t.get("name"),
           context + "name \"" + m.name + "\" may only use letters, digits, '-' and '_' (it names output files)");
  if (!names.insert(m.name).second)
    r.fail(t.get("name"), context + "name \"" + m.name + "\" is used by an earlier model");
  m.mesh = r.string(t, "mesh", context).value_or("");
  if (m.mesh.empty()) r.fail(&t, context + "mesh is missing or empty (model \"" + m.name + "\")");
  const std::filesystem::path mesh(m.mesh);
  m.mesh_path = (mesh.is_absolute() ? mesh : (base / mesh).lexically_normal()).string();
  m.unit = r.string(t, "unit", context).value_or(m.unit);
  check_unit(r, t, m.unit, context);
  m.height_mm = r.number(t, "height_mm", 0, 5000, context).value_or(m.height_mm);
  m.faces = static_cast<int>(r.integer(t, "faces", 4, 1'000'000, context).value_or(m.faces));
  m.copies = static_cast<int>(r.integer(t, "copies", 1, 1000, context).value_or(m.copies));
  m.part = r.string(t, "part", context).value_or(m.part);
  m.repair = r.string(t, "repair", context).value_or(m.repair);
  if (m.repair != "auto" && m.repair != "wrap" && m.repair != "none")
    r.fail(t.get("repair"), context + "repair must be one of auto, wrap, none (got '" + m.repair + "')");
  if (auto seed = r.integer(t, "seed", 0, std::numeric_limits<std::int64_t>::max(), context))
    m.seed = static_cast<std::uint64_t>(*seed);
  return m;
}

}  // namespace

KitSpec parse_kit_spec(const std::string& text, const std::string& path) {
  const KitReader r(path);
  const toml::table root = parse_toml(text, path);
  r.only_keys(
      root,
      {"format", "version", "title", "description", "audience", "paper", "material", "copies", "defaults", "models"},
      "");

  KitSpec kit;
  kit.path = path;
  read_kit_fields(r, root, kit);
  const KitModel defaults = read_defaults(r, root);
  const toml::array& models = models_array(r, root);
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  std::set<std::string> names;
  for (std::size_t i = 0; i < models.size(); ++i) {
    const std::string context = "models[" + std::to_string(i + 1) + "].";
    kit.models.push_back(read_model(r, *models.get(i)->as_table(), context, defaults, base, names));
  }
  return kit;
}

KitSpec read_kit_spec(const std::string& path) {
  if (std::filesystem::is_directory(path)) throw InputError(path, "is a directory, not a kit file");
  return parse_kit_spec(read_file(path, std::size_t(1) << 20), path);
}

}  // namespace foldkit
