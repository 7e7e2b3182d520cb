#include "foldkit/kit/write_kit_pdf.hpp"

#include <cairo-pdf.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/kit/kit_pdf_pages.hpp"
#include "foldkit/render/draw_storyboard.hpp"

namespace foldkit {

namespace {

constexpr double kMm = 72.0 / 25.4;               // PDF points per mm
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
    // Measured in the face it is drawn in (a bold heading may have been the last face).
    cairo_select_font_face(cr, font.c_str(), CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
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
bool made(const KitModelResult& m) { return m.error.empty() && m.net && m.layout; }

double minutes_per_copy(const KitModelResult& m, const KitPdfOptions& o) {
  return o.minutes_base + o.minutes_per_seam * m.seams;
}

std::string difficulty(int seams) {
  if (seams <= 10) return "easy";
  if (seams <= 40) return "medium";
  return "hard";
}

std::string copies_text(int n) { return n == 1 ? "1 copy" : std::to_string(n) + " copies"; }

// Where each model's pages are in kit.pdf (1-based), worked out before drawing so the
// teacher's page can name them.
struct PagePlan {
  std::vector<int> first_sheet, storyboard;  // 0: the model has none
  int pages = 0;
};

PagePlan plan_pages(const std::vector<KitModelResult>& models) {
  PagePlan plan;
  int page = 1;  // the cover
  for (const KitModelResult& m : models) {
    const bool ok = made(m);
    plan.first_sheet.push_back(ok ? page + 1 : 0);
    if (ok) page += static_cast<int>(m.layout->pages.size());
    plan.storyboard.push_back(ok ? page + 1 : 0);
    if (ok) page += 1;
  }
  plan.pages = page + 1;  // the teacher's page
  return plan;
}

void cover(cairo_t* cr, const KitSpec& kit, const std::vector<KitModelResult>& models, const KitPdfOptions& o) {
  Writer w{cr, o.font, 20 * kMm};
  w.text(20 * kMm, 26, kit.title, true);
  if (!kit.audience.empty()) w.text(20 * kMm, 13, "For: " + kit.audience);
  w.y += 8;
  if (!kit.description.empty()) w.paragraph(20 * kMm, 11, kit.description, kW - 40 * kMm);
  w.y += 14;
  w.text(20 * kMm, 14, "Models", true);
  w.y += 4;
  const double cols[] = {20, 62, 80, 98, 118, 140};
  const char* heads[] = {"model", "faces", "seams", "pieces", "difficulty", "linearly foldable"};
  const double row_y = w.y;
  for (int c = 0; c < 6; ++c) {
    w.y = row_y;
    w.text(cols[c] * kMm, 10, heads[c], true);
  }
  for (const KitModelResult& m : models) {
    const double y0 = w.y;
    const bool ok = made(m);
    const std::string cells[] = {m.name,
                                 std::to_string(m.faces),
                                 ok ? std::to_string(m.seams) : "-",
                                 ok ? std::to_string(m.pieces) : "-",
                                 ok ? difficulty(m.seams) : "-",
                                 ok ? (linear_ok(m) ? "yes" : "no") : "not made"};
    for (int c = 0; c < 6; ++c) {
      w.y = y0;
      w.text(cols[c] * kMm, 10, cells[c]);
    }
  }
  w.y += 14;
  w.paragraph(20 * kMm, 9,
              "\"Linearly foldable\": foldkit proved that every crease of the net can be folded at the "
              "same steady rate from flat to closed without two faces ever passing through each other. "
              "Difficulty: easy up to 10 seams to glue, medium up to 40, hard above.",
              kW - 40 * kMm);
  w.y += 6;
  w.paragraph(20 * kMm, 9,
              "The teacher's page at the end says how many copies of each sheet to print (at 100 %, "
              "not \"fit to page\") or to cut with a plotter.",
              kW - 40 * kMm);
}

// The sheet at 1:1 on a page of its own size, so that it prints at the layout's scale and
// matches the plotter jobs; the header goes in the top margin, above the layout's title band.
void sheet_page(cairo_t* cr, cairo_surface_t* surface, const KitModelResult& m, int page, const KitPdfOptions& o) {
  const LayoutPage& lp = m.layout->pages[page];
  cairo_pdf_surface_set_size(surface, lp.width_mm * kMm, lp.height_mm * kMm);
  draw_sheet(cr, *m.layout, lp, o.font);
  const double margin = std::max(6.0, m.layout->margin_mm);
  Writer w{cr, o.font, (margin - 6) * kMm};
  w.text(margin * kMm, 8,
         m.name + ": sheet " + std::to_string(page + 1) + "/" + std::to_string(m.layout->pages.size()) + ", print " +
             copies_text(m.copies) + " - difficulty: " + difficulty(m.seams) + " (" + std::to_string(m.seams) +
             " seams, " + std::to_string(m.pieces) + " piece" + (m.pieces == 1 ? "" : "s") + ")" +
             (linear_ok(m) ? ", folds linearly" : ""),
         true);
}

void storyboard_page(cairo_t* cr, cairo_surface_t* surface, const KitModelResult& m, const KitPdfOptions& o) {
  // The net carries the same linear verdict as m.linear (make_kit_model records it there).
  draw_instructions_page(cr, surface, *m.net, m.name, m.pieces, o.font);
}

std::string page_range(int first, int count) {
  return count <= 1 ? std::to_string(first) : std::to_string(first) + "-" + std::to_string(first + count - 1);
}

// The plotter jobs of a model's sheets (<model>-p<sheet>), a long list shortened to its ends.
std::string plotter_jobs(const KitModelResult& m, int pages) {
  std::string jobs = made(m) ? "" : "-";
  for (int p = 1; made(m) && p <= pages; ++p) {
    if (p > 1 && pages > 3) {  // a long list as a range
      jobs += " ... " + m.name + "-p" + std::to_string(pages);
      break;
    }
    jobs += (p > 1 ? ", " : "") + m.name + "-p" + std::to_string(p);
  }
  return jobs;
}

// How to print or cut the sheets, and the table of each model's pages, copies and jobs.
void printing_section(Writer& w, const KitSpec& kit, const std::vector<KitModelResult>& models, const PagePlan& plan) {
  w.text(20 * kMm, 12, "Printing and cutting", true);
  w.paragraph(25 * kMm, 9,
              "For " + std::string(kit.copies == 1 ? "one kit" : std::to_string(kit.copies) + " kits") +
                  ": print each model's sheet pages of this PDF (or its own <model>.pdf) as many times as "
                  "the table says, at 100 % (actual size), or cut them with a plotter: one .gpgl (Silhouette) "
                  "or .hpgl job per sheet (<model>-p<sheet>), run that many times. The storyboard pages "
                  "are needed once per group.",
              kW - 45 * kMm);
  w.y += 2;
  const double cols[] = {25, 60, 85, 105, 125};
  const char* heads[] = {"model", "sheet pages", "print", "sheets", "plotter jobs (each run as often)"};
  double y0 = w.y;
  for (int c = 0; c < 5; ++c) {
    w.y = y0;
    w.text(cols[c] * kMm, 9, heads[c], true);
  }
  for (std::size_t i = 0; i < models.size(); ++i) {
    const KitModelResult& m = models[i];
    y0 = w.y;
    const int pages = made(m) ? static_cast<int>(m.layout->pages.size()) : 0;
    const std::string cells[] = {m.name, made(m) ? page_range(plan.first_sheet[i], pages) : "not made",
                                 made(m) ? "x " + std::to_string(m.copies) : "-", std::to_string(pages * m.copies),
                                 plotter_jobs(m, pages)};
    for (int c = 0; c < 5; ++c) {
      w.y = y0;
      w.text(cols[c] * kMm, 9, cells[c]);
    }
  }
}

// Seams without a glue tab on the net: each has a small glue strip (same label) on a sheet.
void glue_strip_note(Writer& w, const std::vector<KitModelResult>& models) {
  std::string strips;
  int untabbed = 0;
  for (const auto& m : models)
    if (made(m) && m.layout->untabbed_seams > 0) {
      untabbed += m.layout->untabbed_seams;
      strips += (strips.empty() ? "" : ", ") + m.name + " " + std::to_string(m.layout->untabbed_seams);
    }
  w.paragraph(25 * kMm, 9,
              untabbed == 0 ? std::string("Every seam has a glue tab.")
                            : "Seams without a glue tab: " + strips +
                                  ". Each has a glue strip on the sheets (a small grey piece with the seam's label): "
                                  "cut it out, fold it on its line and glue it under both edges of that seam.",
              kW - 45 * kMm);
}

void materials_section(Writer& w, const KitSpec& kit, int sheets) {
  w.text(20 * kMm, 12, "Materials", true);
  w.text(25 * kMm, 10, "- " + std::to_string(sheets) + " sheets of " + kit.paper + " " + kit.material);
  w.text(25 * kMm, 10, "- scissors and glue, or a cutting plotter with the .gpgl / .hpgl jobs");
  w.text(25 * kMm, 10, "- a blunt knife or empty ballpoint pen and a ruler to crease the fold lines");
}

void time_estimate_section(Writer& w, const std::vector<KitModelResult>& models, const KitPdfOptions& o) {
  w.text(20 * kMm, 12, "Time estimate", true);
  w.text(25 * kMm, 9,
         "per copy: " + fmt("%.1f", o.minutes_base) + " min + " + fmt("%.1f", o.minutes_per_seam) + " min per seam");
  double total = 0;
  for (const auto& m : models) {
    if (!made(m)) continue;
    const double one = minutes_per_copy(m, o);
    total += one * m.copies;
    w.text(25 * kMm, 10,
           m.name + ": " + fmt("%.0f", one) + " min each, x " + std::to_string(m.copies) + " = " +
               fmt("%.0f", one * m.copies) + " min");
  }
  w.y += 4;
  w.text(25 * kMm, 11, "total for the kit: " + fmt("%.0f", total) + " min (" + fmt("%.1f", total / 60) + " h)", true);
}

void teacher_page(cairo_t* cr, cairo_surface_t* surface, const KitSpec& kit, const std::vector<KitModelResult>& models,
                  const PagePlan& plan, const KitPdfOptions& o) {
  cairo_pdf_surface_set_size(surface, kW, kH);
  Writer w{cr, o.font, 20 * kMm};
  w.text(20 * kMm, 18, "Teacher's page", true);
  w.y += 6;
  int sheets = 0;
  for (const auto& m : models)
    if (made(m)) sheets += static_cast<int>(m.layout->pages.size()) * m.copies;
  printing_section(w, kit, models, plan);
  w.y += 2;
  w.text(25 * kMm, 10, "in all: " + std::to_string(sheets) + " sheets", true);
  glue_strip_note(w, models);
  w.y += 10;
  materials_section(w, kit, sheets);
  w.y += 10;
  time_estimate_section(w, models, o);
}

}  // namespace

int count_seams(const Net& net) {
  int creases = 0;
  for (int p : net.parent) creases += p >= 0;
  // A closed triangle mesh has 3F/2 edges; every edge that is not a crease is cut and glued.
  return 3 * net.num_faces() / 2 - creases;
}

int write_kit_pdf(const KitSpec& kit, const std::vector<KitModelResult>& models, const std::string& path,
                  const KitPdfOptions& options) {
  const PagePlan plan = plan_pages(models);
  int pages = 0;
  produce_file_atomic(path, [&](const std::string& temp) {
    cairo_surface_t* surface = create_reproducible_pdf(temp, kW, kH, kit.title);
    cairo_t* cr = cairo_create(surface);
    auto next = [&] {
      cairo_show_page(cr);
      ++pages;
    };
    cover(cr, kit, models, options);
    next();
    for (const KitModelResult& m : models) {
      if (!made(m)) continue;
      for (std::size_t p = 0; p < m.layout->pages.size(); ++p) {
        sheet_page(cr, surface, m, static_cast<int>(p), options);
        next();
      }
      storyboard_page(cr, surface, m, options);
      next();
    }
    teacher_page(cr, surface, kit, models, plan, options);
    next();
    finish_pdf(cr, surface, path);
  });
  return pages;
}

}  // namespace foldkit
