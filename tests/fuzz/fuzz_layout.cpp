// libFuzzer target: the layout file reader and what `foldkit cut` does with a layout it
// accepted (cut job for every page, path planning, GPGL encoding, decoding the bytes again).
#include <cstdint>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "foldkit/plotter/plan_paths.hpp"
#include "foldkit/plotter/silhouette_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace foldkit::plotter;
  try {
    const LayoutDocument doc =
        parse_layout(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.layout.json");
    const SilhouetteModel* model = find_silhouette_model("cameo3");
    Material material;
    CutJobOptions options;
    options.draw = true;
    for (int page = 0; page < static_cast<int>(doc.pages.size()) && page < 4; ++page) {
      const CutJob job = cut_job_from_layout(doc, page, material, options);
      const PlannedJob planned = plan_paths(job);
      if (model) decode_gpgl(encode_gpgl(planned, *model).bytes);
    }
  } catch (const foldkit::InputError&) {
  } catch (const foldkit::UsageError&) {
  }
  return 0;
}
