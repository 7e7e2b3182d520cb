// foldkit as a C++ library: one model from file to a printable PDF, the chain `foldkit make`
// runs, in the library's own calls. Build it against an installed foldkit (README.md).
//   fold_model MODEL OUT.pdf [FACES]
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "foldkit/fold/certify_path.hpp"
#include "foldkit/layout/layout_net.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_model.hpp"
#include "foldkit/render/render_layout.hpp"
#include "foldkit/unfold/unfolder.hpp"

int main(int argc, char** argv) try {
  if (argc < 3) return std::fprintf(stderr, "usage: %s MODEL OUT.pdf [FACES]\n", argv[0]), 2;
  const foldkit::TriangleMesh raw = foldkit::load_mesh(argv[1]);  // mm; glTF in metres
  foldkit::PrepareOptions prepare;                                // repair, choose the part, simplify to FACES
  prepare.target_faces = argc > 3 ? std::atoi(argv[3]) : 100;
  const foldkit::PreparedModel model = foldkit::prepare_model(raw, argv[1], prepare);
  std::printf("loaded %d faces, folding %d\n", model.input.faces, model.mesh.num_faces());

  foldkit::UnfolderOptions unfold;                 // the certified search for a linearly foldable net
  unfold.common.stop = foldkit::Stop::limits(60);  // seconds (and .budget: nets, .cancel: a CancelToken)
  const foldkit::UnfoldResult found = foldkit::unfold(model.mesh, unfold);
  std::printf("unfold: %s after %lld nets\n", foldkit::to_string(found.status),
              static_cast<long long>(found.evaluations));
  if (found.status != foldkit::Outcome::Found) return 3;

  for (foldkit::FoldPath path : {foldkit::FoldPath::Linear, foldkit::FoldPath::Uniform}) {
    const foldkit::PathVerdict v = foldkit::certify_path(found.net, path).verdict;
    std::printf("%s path: %s\n", foldkit::to_string(path), foldkit::to_string(v.status));
  }

  foldkit::LayoutOptions layout;  // A4, 100 mm tall
  layout.size = foldkit::LayoutOptions::Size::Height;
  layout.size_value = 100;
  const foldkit::LayoutResult sheets = foldkit::layout_net(found.net, layout);
  for (const auto& file : foldkit::render_layout(sheets, {}, argv[2]))
    std::printf("wrote %s (%zu pages)\n", file.c_str(), sheets.pages.size());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "fold_model: %s\n", e.what());
  return 1;
}
