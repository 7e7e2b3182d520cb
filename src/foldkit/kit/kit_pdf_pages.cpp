#include "foldkit/kit/kit_pdf_pages.hpp"

#include <cairo-pdf.h>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/kit/write_kit_pdf.hpp"
#include "foldkit/render/cairo_canvas.hpp"
#include "foldkit/render/draw_layout_page.hpp"
#include "foldkit/render/draw_storyboard.hpp"

namespace foldkit {

namespace {
constexpr double kPtPerMm = 72.0 / 25.4;
}

cairo_surface_t* create_reproducible_pdf(const std::string& path, double width_pt, double height_pt,
                                         const std::string& title) {
  cairo_surface_t* s = cairo_pdf_surface_create(path.c_str(), width_pt, height_pt);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(s));
    cairo_surface_destroy(s);
    throw OutputError(path, "cairo: " + why);
  }
  // An empty date is not a valid ISO 8601 date, so Cairo drops the entry instead of writing
  // the current time (Cairo 1.16 has no SOURCE_DATE_EPOCH).
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATE_DATE, "");
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(s, CAIRO_PDF_METADATA_CREATOR, "foldkit kit");
  return s;
}

void finish_pdf(cairo_t* cr, cairo_surface_t* surface, const std::string& path) {
  cairo_status_t st = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  if (st != CAIRO_STATUS_SUCCESS) throw OutputError(path, std::string("cairo: ") + cairo_status_to_string(st));
}

void draw_sheet(cairo_t* cr, const LayoutResult& layout, const LayoutPage& page, const std::string& font) {
  cairo_save(cr);
  cairo_scale(cr, kPtPerMm, kPtPerMm);
  CairoCanvas canvas(cr, font);
  PageStyle style;
  style.legend = true;
  draw_layout_page(canvas, layout, page, style);
  cairo_restore(cr);
}

std::string folding_instructions(int pieces, int seams, bool linear_path_collides) {
  std::string text = "Cut out the " + std::to_string(pieces) + " piece" + (pieces == 1 ? "" : "s") +
                     " and crease every fold line first (mountain and valley as printed), then fold all creases "
                     "together a little at a time, as in the steps above (t = 0 flat, t = 1 closed). "
                     "Glue the seams in label order: the glue numbers on the sheets, 1, 2, 3, ... (" +
                     std::to_string(seams) + " seams).";
  if (linear_path_collides)
    text +=
        " Folding all creases together collides for this net: fold it step by step instead, closing the "
        "seams in order.";
  return text;
}

void draw_instructions_page(cairo_t* cr, cairo_surface_t* surface, const Net& net, const std::string& name, int pieces,
                            const std::string& font) {
  cairo_pdf_surface_set_size(surface, kA4WidthPt, kA4HeightPt);
  StoryboardOptions so;
  so.font = font;
  const int seams = count_seams(net);
  auto is = [&](const char* path, PathVerdict::Status status) {
    const auto v = net.verdicts.find(path);
    return v != net.verdicts.end() && v->second.status == status;
  };
  // A net certified for the uniform path only (unfold/kit --path uniform) is shown folding
  // along it; then it collides only when that path does too.
  const bool uniform_only = !is("linear", PathVerdict::Status::Free) && is("uniform", PathVerdict::Status::Free);
  if (uniform_only) so.path = FoldPath::Uniform;
  const bool collides = !uniform_only && is("linear", PathVerdict::Status::Collides);
  draw_storyboard(cr, net, name + ": how it folds", folding_instructions(pieces, seams, collides), so);
}

void write_sheets_pdf(const LayoutResult& layout, const std::string& path, const std::string& font,
                      const Net* instructions, const std::string& model_name) {
  if (layout.pages.empty()) throw UsageError("the layout has no pages");
  produce_file_atomic(path, [&](const std::string& temp) {
    const LayoutPage& first = layout.pages.front();
    cairo_surface_t* s =
        create_reproducible_pdf(temp, first.width_mm * kPtPerMm, first.height_mm * kPtPerMm, layout.model + " net");
    cairo_t* cr = cairo_create(s);
    for (const LayoutPage& page : layout.pages) {
      cairo_pdf_surface_set_size(s, page.width_mm * kPtPerMm, page.height_mm * kPtPerMm);
      draw_sheet(cr, layout, page, font);
      cairo_show_page(cr);
    }
    if (instructions) {
      draw_instructions_page(cr, s, *instructions, model_name.empty() ? layout.model : model_name,
                             static_cast<int>(layout.pieces.size()), font);
      cairo_show_page(cr);
    }
    finish_pdf(cr, s, path);
  });
}

}  // namespace foldkit
