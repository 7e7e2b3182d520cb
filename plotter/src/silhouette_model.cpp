#include "foldkit/plotter/silhouette_model.hpp"

namespace foldkit::plotter {

const char* to_string(GpglDialect d) {
  switch (d) {
    case GpglDialect::Legacy: return "legacy";
    case GpglDialect::Cameo3: return "cameo3";
    case GpglDialect::Cameo4: return "cameo4";
  }
  return "?";
}

namespace {

// Sources, cited per row below:
//  [S]   Silhouette Studio -> Cameo 3 V1.60 USB captures (../shared/docs/plotter-captures/,
//        from fablabnbg/inkscape-silhouette logs/*.pcapng): Cameo 3 dialect, TG1/TG2/TG0.
//  [G]   fablabnbg/inkscape-silhouette silhouette/Graphtec.py (2021-06 revision, "Adding Cameo4
//        Pro"): DEVICE width_mm, CAMEO_MATS (TG 0/1/2/3/8/9), PRODUCT_LINE_CAMEO4 (Cameo 4,
//        4 Plus, 4 Pro, Portrait 3), PRODUCTS_WITH_TWO_TOOLS, speed 1..30 on the Cameo 4 line,
//        force 1..33, TF only on the Cameo 3 and later.
//  [D]   mpowell3bb/inkscape-silhouette silhouette/definitions.py (a later Graphtec.py split):
//        Cameo 5 330.2 mm, Cameo 5 Plus 372 mm, both in PRODUCT_LINE_CAMEO4.
//  [P3]  mpowell3bb/inkscape-silhouette logs/silhouette_portrait3_8x12_cutting_mat_reg_marks.txt
//        (Studio -> Portrait 3 V1.04): TG3, one holder, no `J`.
//  [PY]  mossblaser/py_silhouette py_silhouette/device.py: widths in inches (Cameo 1-4 12",
//        Portrait 8.5", Portrait 2 8").
//  [IDS] ../shared/docs/plotters.md: USB ids (Curio 0x112c from one source only).
// Rows marked unconfirmed have a value no capture or reference driver we read gives.
SilhouetteModel row(std::string key, std::string name, std::uint16_t vid, std::uint16_t pid, std::string fg,
                    int holders, bool autoblade, int speed_max, int mat_small, double mat_small_length_mm, int mat_long,
                    double width_mm, GpglDialect dialect, bool confirmed = true) {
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
  m.mat_small_length_mm = mat_small_length_mm;
  m.mat_long = mat_long;
  m.cut_width_mm = width_mm;
  m.dialect = dialect;
  m.confirmed = confirmed;
  return m;
}

std::vector<SilhouetteModel> make_table() {
  constexpr std::uint16_t G = 0x0b4d;
  constexpr double in12 = 304.8, in15 = 381.0, in24 = 609.6;
  using D = GpglDialect;
  return {
      // Legacy: no TG (set_cutting_mat() returns early, [G]), so the mat codes are unused.
      // [G] 304 mm, [PY] 12"; one holder, no TF ([G] sends TF only from the Cameo 3 on).
      row("cameo", "Silhouette Cameo", G, 0x1121, "CAMEO", 1, false, 10, 0, in12, 0, 304.0, D::Legacy),
      row("cameo2", "Silhouette Cameo 2", G, 0x112b, "CAMEO 2", 1, false, 10, 0, in12, 0, 304.0, D::Legacy),
      // [S] TG1 12x12 (Z6096,6096), TG2 12x24; [G] 304.8 mm, two tools, AutoBlade.
      row("cameo3", "Silhouette Cameo 3", G, 0x112f, "CAMEO 3", 2, true, 10, 1, in12, 2, 304.8, D::Cameo3),
      // [G] 304.8 mm, [PY] 12"; speed 1..30.
      row("cameo4", "Silhouette Cameo 4", G, 0x1137, "CAMEO 4", 2, true, 30, 1, in12, 2, 304.8, D::Cameo4),
      // [G] 372 mm ("a bit of a guess" in [G] itself), mat TG8 cameo_plus_15x15.
      row("cameo4plus", "Silhouette Cameo 4 Plus", G, 0x1138, "CAMEO 4 PLUS", 2, true, 30, 8, in15, 2, 372.0,
          D::Cameo4),
      // [G] 600 mm (24" less the margin Studio shows), mat TG9 cameo_pro_24x24.
      row("cameo4pro", "Silhouette Cameo 4 Pro", G, 0x1139, "CAMEO 4 PRO", 2, true, 30, 9, in24, 0, 600.0, D::Cameo4),
      // [D] 330.2 mm, in PRODUCT_LINE_CAMEO4 ("given the similarities between Cameo 4 and 5").
      row("cameo5", "Silhouette Cameo 5", G, 0x1140, "CAMEO 5", 2, true, 30, 1, in12, 2, 330.2, D::Cameo4),
      // [D] 372 mm, mat TG8 as the Cameo 4 Plus.
      row("cameo5plus", "Silhouette Cameo 5 Plus", G, 0x1141, "CAMEO 5 PLUS", 2, true, 30, 8, in15, 2, 372.0,
          D::Cameo4),
      // Unconfirmed: ids from [IDS]; width, mats and dialect taken over from the Cameo 5 row.
      row("cameo5alpha", "Silhouette Cameo 5 Alpha", 0x3844, 0x0001, "CAMEO 5", 2, true, 30, 1, in12, 2, 330.2,
          D::Cameo4, false),
      row("cameo5alpha-2", "Silhouette Cameo 5 Alpha (product 0002)", 0x3844, 0x0002, "CAMEO 5", 2, true, 30, 1, in12,
          2, 330.2, D::Cameo4, false),
      // Unconfirmed: id 0b4d:1146 from the issue (not in the references we could read); width
      // 600 mm and TG9 taken over from the Cameo 4 Pro, the 24" machine the references know.
      row("cameopromk2", "Silhouette Cameo Pro MK II", G, 0x1146, "CAMEO PRO", 2, true, 30, 9, in24, 0, 600.0,
          D::Cameo4, false),
      // [G] 206 mm ([PY] 8.5"), Legacy.
      row("portrait", "Silhouette Portrait", G, 0x1123, "PORTRAIT", 1, false, 10, 0, 304.8, 0, 206.0, D::Legacy),
      // [G] 203 mm ([PY] 8"), Legacy.
      row("portrait2", "Silhouette Portrait 2", G, 0x1132, "PORTRAIT 2", 1, false, 10, 0, 304.8, 0, 203.0, D::Legacy),
      // [G] 203 mm, one holder, PRODUCT_LINE_CAMEO4; [P3] TG3 (8x12 mat), no J.
      row("portrait3", "Silhouette Portrait 3", G, 0x113a, "PORTRAIT 3", 1, true, 30, 3, 304.8, 0, 203.0, D::Cameo4),
      // Unconfirmed: not in [G]/[D]/[PY]; the Portrait 3's row (203 mm, TG3, one holder).
      row("portrait4", "Silhouette Portrait 4", G, 0x113f, "PORTRAIT 4", 1, true, 30, 3, 304.8, 0, 203.0, D::Cameo4,
          false),
      // Unconfirmed: only [IDS]; 8.5" nominal width, Legacy like the machines of its time.
      row("curio", "Silhouette Curio", G, 0x112c, "CURIO", 1, false, 10, 0, 304.8, 0, 215.9, D::Legacy, false),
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
