#include "foldkit/kit/make_kit.hpp"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <thread>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/kit/kit_report_json.hpp"
#include "foldkit/kit/write_kit_pdf.hpp"
#include "foldkit/learn/genetic_unfolder.hpp"
#include "foldkit/plotter/material.hpp"
#include "foldkit/plotter/silhouette_model.hpp"

namespace foldkit {

KitResult make_kit(const KitSpec& kit, const KitOptions& options) {
  if (options.jobs < 1) throw UsageError("jobs must be at least 1");
  const auto start = std::chrono::steady_clock::now();
  const PaperSize paper = paper_from_spec(kit.paper, options.paper_templates_dir);
  const plotter::Material material =
      plotter::load_material(plotter::find_templates_dir(options.templates_dir), kit.material);
  const plotter::SilhouetteModel* device = plotter::find_silhouette_model(options.device);
  if (!device) throw UsageError("device " + options.device + " is not a known Silhouette model");
  std::error_code ec;
  std::filesystem::create_directories(options.output_dir, ec);
  if (ec || !std::filesystem::is_directory(options.output_dir))
    throw OutputError(options.output_dir, "cannot create the output folder");

  std::mutex progress_mutex;
  KitProgressCallback progress;
  if (options.progress)
    progress = [&](const KitProgress& e) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      options.progress(e);
    };

  KitResult result;
  result.models.resize(kit.models.size());
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  const int jobs = std::min<int>(options.jobs, static_cast<int>(kit.models.size()));
  auto worker = [&] {
    for (std::size_t i = next++; i < kit.models.size(); i = next++) {
      const KitModel& model = kit.models[i];
      KitModelOptions mo;
      mo.output_dir = options.output_dir;
      mo.paper = paper;
      // Seeds depend only on the kit seed and the model's position, so --jobs never changes
      // the output.
      mo.seed = model.seed ? *model.seed : mix_seed(options.seed, i);
      static_cast<KitUnfolding&>(mo) = options;  // unfolder, stop, pieces, path, genetic settings
      mo.unfold_threads = jobs > 1 ? 1 : 0;
      mo.index = static_cast<int>(i);
      mo.material = material;
      mo.device = device;
      mo.progress = progress;
      try {
        result.models[i] = make_kit_model(kit, model, mo);
      } catch (...) {  // an output that cannot be written ends the kit
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = kit.models.size();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);

  result.kit_pdf_path = (std::filesystem::path(options.output_dir) / "kit.pdf").string();
  result.kit_pdf_pages = write_kit_pdf(kit, result.models, result.kit_pdf_path);
  for (const auto& m : result.models) result.sheets_to_print += m.pages * m.copies;

  result.all_made = true;
  for (const auto& m : result.models) result.all_made = result.all_made && m.error.empty();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.report_path = (std::filesystem::path(options.output_dir) / "report.json").string();
  write_file_atomic(result.report_path, kit_report_json(kit, result));
  return result;
}

}  // namespace foldkit
