#include "foldkit/kit/write_plotter_jobs.hpp"

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/encode_page.hpp"
#include "foldkit/plotter/layout_document.hpp"

namespace foldkit {

std::vector<std::string> write_plotter_jobs(const std::string& layout_json, const std::string& path_stem,
                                            const PlotterJobOptions& options) {
  using namespace plotter;
  const LayoutDocument layout = parse_layout(layout_json, path_stem + ".layout.json");
  PageEncoding gpgl;
  gpgl.model = options.device;
  PageEncoding hpgl;
  hpgl.protocol = Protocol::Hpgl;
  std::vector<std::string> written;
  for (int page = 0; page < static_cast<int>(layout.pages.size()); ++page) {
    const std::string stem = path_stem + "-p" + std::to_string(page + 1);
    write_file_atomic(stem + ".gpgl", encode_page(layout, page, options.material, gpgl).job.bytes);
    written.push_back(stem + ".gpgl");
    if (options.hpgl) {
      write_file_atomic(stem + ".hpgl", encode_page(layout, page, options.material, hpgl).job.bytes);
      written.push_back(stem + ".hpgl");
    }
  }
  return written;
}

}  // namespace foldkit
