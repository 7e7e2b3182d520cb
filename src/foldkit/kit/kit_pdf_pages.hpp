// Pieces shared by the kit's PDFs (kit.pdf and each model's <name>.pdf): Cairo PDF surfaces
// that come out byte-identical on every run, and layout sheets drawn as vectors at 1:1.
#pragma once

#include <cairo.h>

#include <string>

#include "foldkit/layout/layout_result.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

// A PDF surface writing to `path` without the CreationDate Cairo would otherwise stamp in,
// so the same kit gives the same bytes. Throws OutputError when Cairo cannot open it.
cairo_surface_t* create_reproducible_pdf(const std::string& path, double width_pt, double height_pt,
                                         const std::string& title);

// Finishes and destroys `surface` (and `cr`); throws OutputError naming `path` on a Cairo error.
void finish_pdf(cairo_t* cr, cairo_surface_t* surface, const std::string& path);

// One layout page at 1:1 (user space in PDF points, origin at the page's top left).
void draw_sheet(cairo_t* cr, const LayoutResult& layout, const LayoutPage& page, const std::string& font);

// How to cut, crease, fold and glue a model (the paragraph under its storyboard): `pieces`
// printed pieces, `seams` glued edges, and whether folding every crease at once collides.
std::string folding_instructions(int pieces, int seams, bool linear_path_collides);

// The storyboard page of `net` ("<name>: how it folds", six moments of its linear path, then
// folding_instructions) on an A4 portrait page of `surface`.
void draw_instructions_page(cairo_t* cr, cairo_surface_t* surface, const Net& net, const std::string& name, int pieces,
                            const std::string& font);

// The model's sheets, one PDF page per layout page at its paper size, written atomically; with
// `instructions`, a last page with the storyboard of that net titled with `model_name`
// (foldkit make's one-file result).
void write_sheets_pdf(const LayoutResult& layout, const std::string& path, const std::string& font = "DejaVu Sans",
                      const Net* instructions = nullptr, const std::string& model_name = {});

}  // namespace foldkit
