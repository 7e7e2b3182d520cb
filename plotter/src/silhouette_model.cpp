#include "foldkit/plotter/silhouette_model.hpp"

namespace foldkit::plotter {

namespace {

// Vendor/product ids and holder counts from ../shared/docs/plotters.md. Cut widths are the
// machines' nominal widths (12", 15", 24"; Portrait 8"); mat codes beyond TG1/TG2/TG3 and the
// Legacy dialect of the oldest machines are not verified on hardware (docs/plotters.md).
SilhouetteModel row(std::string key, std::string name, std::uint16_t vid, std::uint16_t pid,
                    std::string fg, int holders, bool autoblade, int speed_max, int mat_small,
                    int mat_long, double width_mm, GpglDialect dialect) {
  SilhouetteModel m;
  m.key = std::move(key);
  m.name = std::move(name);
  m.vendor_id = vid;
  m.product_id = pid;
  m.fg_prefix = std::move(fg);
  m.tool_holders = holders;
  m.autoblade = autoblade;
  m.speed_max = speed_max;
  m.mat_small = mat_small;
  m.mat_long = mat_long;
  m.cut_width_mm = width_mm;
  m.dialect = dialect;
  return m;
}

std::vector<SilhouetteModel> make_table() {
  constexpr std::uint16_t G = 0x0b4d;
  using D = GpglDialect;
  return {
      row("cameo", "Silhouette Cameo", G, 0x1121, "CAMEO", 1, false, 10, 1, 2, 304.8, D::Legacy),
      row("cameo2", "Silhouette Cameo 2", G, 0x112b, "CAMEO 2", 1, false, 10, 1, 2, 304.8, D::Legacy),
      row("cameo3", "Silhouette Cameo 3", G, 0x112f, "CAMEO 3", 2, true, 10, 1, 2, 304.8, D::Modern),
      row("cameo4", "Silhouette Cameo 4", G, 0x1137, "CAMEO 4", 2, true, 30, 1, 2, 304.8, D::Modern),
      row("cameo4plus", "Silhouette Cameo 4 Plus", G, 0x1138, "CAMEO 4 PLUS", 2, true, 30, 1, 2, 381.0, D::Modern),
      row("cameo4pro", "Silhouette Cameo 4 Pro", G, 0x1139, "CAMEO 4 PRO", 2, true, 30, 1, 2, 609.6, D::Modern),
      row("cameo5", "Silhouette Cameo 5", G, 0x1140, "CAMEO 5", 2, true, 30, 1, 2, 304.8, D::Modern),
      row("cameo5plus", "Silhouette Cameo 5 Plus", G, 0x1141, "CAMEO 5 PLUS", 2, true, 30, 1, 2, 381.0, D::Modern),
      row("cameo5alpha", "Silhouette Cameo 5 Alpha", 0x3844, 0x0001, "CAMEO 5", 2, true, 30, 1, 2, 304.8, D::Modern),
      row("cameo5alpha-2", "Silhouette Cameo 5 Alpha (product 0002)", 0x3844, 0x0002, "CAMEO 5", 2, true, 30, 1, 2, 304.8, D::Modern),
      row("portrait", "Silhouette Portrait", G, 0x1123, "PORTRAIT", 1, false, 10, 3, 0, 203.2, D::Legacy),
      row("portrait2", "Silhouette Portrait 2", G, 0x1132, "PORTRAIT 2", 1, false, 10, 3, 0, 203.2, D::Legacy),
      row("portrait3", "Silhouette Portrait 3", G, 0x113a, "PORTRAIT 3", 1, true, 30, 3, 0, 203.2, D::Modern),
      row("portrait4", "Silhouette Portrait 4", G, 0x113f, "PORTRAIT 4", 1, true, 30, 3, 0, 203.2, D::Modern),
      row("curio", "Silhouette Curio", G, 0x112c, "CURIO", 1, false, 10, 1, 0, 215.9, D::Legacy),
  };
}

}  // namespace

const std::vector<SilhouetteModel>& silhouette_models() {
  static const std::vector<SilhouetteModel> table = make_table();
  return table;
}

const SilhouetteModel* find_silhouette_model(const std::string& key) {
  for (const auto& m : silhouette_models())
    if (m.key == key) return &m;
  return nullptr;
}

const SilhouetteModel* find_silhouette_model(std::uint16_t vendor_id, std::uint16_t product_id) {
  for (const auto& m : silhouette_models())
    if (m.vendor_id == vendor_id && m.product_id == product_id) return &m;
  return nullptr;
}

}  // namespace foldkit::plotter
