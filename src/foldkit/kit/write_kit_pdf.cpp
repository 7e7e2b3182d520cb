#include "foldkit/kit/write_kit_pdf.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/render/draw_storyboard.hpp"

namespace foldkit {

namespace {

constexpr double kMm = 72.0 / 25.4;  // PDF points per mm
constexpr double kW = 210 * kMm, kH = 297 * kMm;  // A4 portrait

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Writer {
  cairo_t* cr;
  const std::string& font;
  double y = 0;
  void text(double x, double size, const std::string& s, bool bold = false) {
    cairo_select_font_face(cr, font.c_str(), CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
    cairo_set_source_rgb(cr, 0, 0, 0);
    y += size * 1.35;
    cairo_move_to(cr, x, y);
    cairo_show_text(cr, s.c_str());
  }
  // Splits at spaces so long descriptions stay on the page.
  void paragraph(double x, double size, const std::string& s, double width) {
    cairo_set_font_size(cr, size);
    std::string line, word;
    auto flush_word = [&] {
      const std::string trial = line.empty() ? word : line + " " + word;
      cairo_text_extents_t e;
      cairo_text_extents(cr, trial.c_str(), &e);
      if (e.x_advance > width && !line.empty()) {
        text(x, size, line);
        line = word;
      } else {
        line = trial;
      }
      word.clear();
    };
    for (char c : s) {
      if (c == ' ' || c == '\n') flush_word();
      else word += c;
    }
    if (!word.empty()) flush_word();
    if (!line.empty()) text(x, size, line);
  }
};

bool linear_ok(const KitModelResult& m) { return m.linear.status == PathVerdict::Status::Free; }

double minutes_per_copy(const KitPdfModel& m, const KitPdfOptions& o) {
  return o.minutes_base + o.minutes_per_seam * (m.net ? count_seams(*m.net) : 0);
}

std::string difficulty(int seams) {
  if (seams <= 10) return "easy";
  if (seams <= 40) return "medium";
  return "hard";
}

void cover(cairo_t* cr, const KitSpec& kit, const std::vector<KitPdfModel>& models, const KitPdfOptions& o) {
  Writer w{cr, o.font, 20 * kMm};
  w.text(20 * kMm, 26, kit.title, true);
  if (!kit.audience.empty()) w.text(20 * kMm, 13, "For: " + kit.audience);
  w.y += 8;
  if (!kit.description.empty()) w.paragraph(20 * kMm, 11, kit.description, kW - 40 * kMm);
  w.y += 14;
  w.text(20 * kMm, 14, "Models", true);
  w.y += 4;
  const double cols[] = {20, 70, 90, 110, 132};
  const char* heads[] = {"model", "faces", "seams", "pieces", "linearly foldable"};
  const double row_y = w.y;
  for (int c = 0; c < 5; ++c) {
    w.y = row_y;
    w.text(cols[c] * kMm, 10, heads[c], true);
  }
  for (const KitPdfModel& m : models) {
    const double y0 = w.y;
    const std::string cells[] = {m.result->name, std::to_string(m.result->faces),
                                 m.net ? std::to_string(count_seams(*m.net)) : "-",
                                 std::to_string(m.result->pieces),
                                 m.result->error.empty() ? (linear_ok(*m.result) ? "yes" : "no") : "not made"};
    for (int c = 0; c < 5; ++c) {
      w.y = y0;
      w.text(cols[c] * kMm, 10, cells[c]);
    }
  }
  w.y += 14;
  w.paragraph(20 * kMm, 9,
              "\"Linearly foldable\": foldkit proved that every crease of the net can be folded at the "
              "same steady rate from flat to closed without two faces ever passing through each other.",
              kW - 40 * kMm);
}

void sheet_page(cairo_t* cr, const KitPdfModel& m, const std::string& png, int page, const KitPdfOptions& o) {
  cairo_surface_t* img = cairo_image_surface_create_from_png(png.c_str());
  if (cairo_surface_status(img) == CAIRO_STATUS_SUCCESS) {
    const double iw = cairo_image_surface_get_width(img), ih = cairo_image_surface_get_height(img);
    const double top = 12 * kMm;  // room for the difficulty line
    const double s = std::min(kW / iw, (kH - top) / ih);
    cairo_save(cr);
    cairo_translate(cr, (kW - iw * s) / 2, top);
    cairo_scale(cr, s, s);
    cairo_set_source_surface(cr, img, 0, 0);
    cairo_paint(cr);
    cairo_restore(cr);
  }
  cairo_surface_destroy(img);
  Writer w{cr, o.font, 2 * kMm};
  const int seams = m.net ? count_seams(*m.net) : 0;
  w.text(10 * kMm, 10,
         m.result->name + " - sheet " + std::to_string(page + 1) + "/" + std::to_string(m.sheet_pngs.size()) +
             " - difficulty: " + difficulty(seams) + " (" + std::to_string(seams) + " seams, " +
             std::to_string(m.result->pieces) + " piece(s))" + (linear_ok(*m.result) ? ", folds linearly" : ""),
         true);
}

void storyboard_page(cairo_t* cr, const KitPdfModel& m, const KitPdfOptions& o) {
  StoryboardOptions so;
  so.font = o.font;
  draw_storyboard(cr, *m.net, m.result->name + ": how it folds",
                  "Crease every fold line first (mountain and valley as printed), then fold all creases "
                  "together a little at a time, as in the steps above (t = 0 flat, t = 1 closed). "
                  "Glue the seams in label order: the blue glue numbers on the sheets, 1, 2, 3, ... (" +
                      std::to_string(count_seams(*m.net)) + " seams).",
                  so);
}

void teacher_page(cairo_t* cr, const KitSpec& kit, const std::vector<KitPdfModel>& models, const KitPdfOptions& o) {
  Writer w{cr, o.font, 20 * kMm};
  w.text(20 * kMm, 18, "Teacher's page", true);
  w.y += 6;
  w.text(20 * kMm, 12, "Materials", true);
  int sheets = 0;
  for (const auto& m : models) sheets += static_cast<int>(m.sheet_pngs.size()) * m.result->copies;
  w.text(25 * kMm, 10, "- " + std::to_string(sheets) + " sheets of " + kit.paper + " " + kit.material +
                            " (" + std::to_string(kit.copies) + " kit copies)");
  w.text(25 * kMm, 10, "- scissors and glue (or a cutting plotter: the .gpgl / .hpgl files, one per sheet)");
  w.text(25 * kMm, 10, "- a blunt knife or empty ballpoint pen and a ruler to crease the fold lines");
  w.y += 10;
  w.text(20 * kMm, 12, "Time estimate", true);
  w.text(25 * kMm, 9, "per copy: " + fmt("%.1f", o.minutes_base) + " min + " + fmt("%.1f", o.minutes_per_seam) +
                          " min per seam");
  double total = 0;
  for (const auto& m : models) {
    const double one = minutes_per_copy(m, o);
    total += one * m.result->copies;
    w.text(25 * kMm, 10, m.result->name + ": " + fmt("%.0f", one) + " min each, x " +
                             std::to_string(m.result->copies) + " = " + fmt("%.0f", one * m.result->copies) +
                             " min");
  }
  w.y += 4;
  w.text(25 * kMm, 11, "total for the kit: " + fmt("%.0f", total) + " min (" + fmt("%.1f", total / 60) + " h)", true);
}

}  // namespace

int count_seams(const Net& net) {
  int creases = 0;
  for (int p : net.parent) creases += p >= 0;
  // A closed triangle mesh has 3F/2 edges; every edge that is not a crease is cut and glued.
  return 3 * net.num_faces() / 2 - creases;
}

int write_kit_pdf(const KitSpec& kit, const std::vector<KitPdfModel>& models, const std::string& path,
                  const KitPdfOptions& options) {
  int pages = 0;
  produce_file_atomic(path, [&](const std::string& temp) {
    cairo_surface_t* surface = cairo_pdf_surface_create(temp.c_str(), kW, kH);
    cairo_t* cr = cairo_create(surface);
    auto next = [&] {
      cairo_show_page(cr);
      ++pages;
    };
    cover(cr, kit, models, options);
    next();
    for (const KitPdfModel& m : models) {
      for (std::size_t p = 0; p < m.sheet_pngs.size(); ++p) {
        sheet_page(cr, m, m.sheet_pngs[p], static_cast<int>(p), options);
        next();
      }
      if (m.net && m.result->error.empty()) {
        storyboard_page(cr, m, options);
        next();
      }
    }
    teacher_page(cr, kit, models, options);
    next();
    cairo_destroy(cr);
    cairo_surface_finish(surface);
    const cairo_status_t st = cairo_surface_status(surface);
    cairo_surface_destroy(surface);
    if (st != CAIRO_STATUS_SUCCESS) throw OutputError(path, cairo_status_to_string(st));
  });
  return pages;
}

}  // namespace foldkit
