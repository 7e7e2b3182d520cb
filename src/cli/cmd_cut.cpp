// foldkit cut LAYOUT.json [--page N|all] [--material NAME] [--device auto|cameo3|...|hpgl]
//            [--transport usb|file:PATH|mock] [--dry-run] [-o JOB.gpgl|JOB.hpgl] [--list-devices]
// Turns the pages of a layout into plotter jobs: plans the cut order, encodes GPGL or HPGL,
// then writes the job to a file or sends it to a plotter.
#include <unistd.h>

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "command_registry.hpp"
#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/file_transport.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "foldkit/plotter/usb_transport.hpp"

namespace foldkit::cli {
namespace {

namespace fs = std::filesystem;
using namespace foldkit::plotter;

struct CutArgs {
  std::string layout, page = "all", material = "card-160gsm", device = "auto", transport = "usb";
  std::string output, templates;
  bool dry_run = false, list_devices = false, list_materials = false, draw = false, no_score = false;
  bool no_optimise = false, feed = false, yes = false, skip_flat = false;
  double overcut_mm = 0.5, blade_offset_mm = -1, hpgl_units_per_mm = 40;
  int baud = 9600;
};

std::vector<std::string> template_candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return {(exe.parent_path().parent_path() / "share/foldkit/templates").string()};
}

std::string fixed(double v, int digits = 1) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

void list_devices() {
  std::cout << "Known Silhouette models (--device KEY):\n";
  for (const auto& m : silhouette_models()) {
    char id[16];
    std::snprintf(id, sizeof id, "%04x:%04x", m.vendor_id, m.product_id);
    std::cout << "  " << std::left << std::setw(14) << m.key << id << "  " << std::setw(40) << m.name
              << m.tool_holders << (m.tool_holders == 1 ? " holder, " : " holders, ") << "speed 1-"
              << m.speed_max << ", width " << fixed(m.cut_width_mm) << " mm"
              << (m.dialect == GpglDialect::Legacy ? " (legacy dialect, untested)" : "") << "\n";
  }
  std::cout << "  hpgl          HPGL cutter (use --transport file:/dev/ttyUSB0 or -o JOB.hpgl)\n";
  try {
    const auto found = list_usb_plotters();
    std::cout << "Connected plotters: " << (found.empty() ? "none" : "") << "\n";
    for (const auto& d : found) {
      char where[32];
      std::snprintf(where, sizeof where, "%03d:%03d", d.bus, d.address);
      std::cout << "  USB " << where << "  " << d.model->name << " (--device " << d.model->key << ")\n";
    }
  } catch (const DeviceError& e) {
    std::cout << "Connected plotters: cannot look (" << e.what() << ")\n";
  }
}

std::vector<int> pages_to_cut(const std::string& page, std::size_t count) {
  if (page == "all") {
    std::vector<int> all(count);
    for (std::size_t i = 0; i < count; ++i) all[i] = static_cast<int>(i);
    return all;
  }
  std::size_t used = 0;
  int n = 0;
  try {
    n = std::stoi(page, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != page.size() || n < 1) throw UsageError("--page must be a page number from 1 or \"all\", not \"" + page + "\"");
  if (static_cast<std::size_t>(n) > count)
    throw UsageError("--page " + page + ": the layout has " + std::to_string(count) + " page(s)");
  return {n - 1};
}

std::string page_output_path(const std::string& out, int page, bool several) {
  if (!several) return out;
  const fs::path p(out);
  return (p.parent_path() / (p.stem().string() + "-p" + std::to_string(page + 1) + p.extension().string())).string();
}

void run_cut(const CutArgs& a, CommandContext& ctx) {
  if (a.list_devices) {
    list_devices();
    return;
  }
  const std::string templates = find_templates_dir(a.templates, template_candidates());
  if (a.list_materials) {
    for (const auto& name : list_materials(templates)) {
      const Material m = load_material(templates, name);
      std::cout << std::left << std::setw(20) << name << m.description << "\n";
    }
    return;
  }
  if (a.layout.empty()) throw UsageError("cut: a LAYOUT file is required (or --list-devices)");
  if (a.dry_run && !a.output.empty()) throw UsageError("cut: --dry-run and -o exclude each other");
  if (a.overcut_mm < 0 || a.overcut_mm > 5) throw UsageError("--overcut must be 0..5 mm");

  const LayoutDocument layout = read_layout_file(a.layout);
  const Material material = load_material(templates, a.material);
  const std::vector<int> pages = pages_to_cut(a.page, layout.pages.size());
  const bool sending = a.output.empty() && !a.dry_run;

  // Which protocol and model; a connected USB plotter can answer "auto" itself.
  std::unique_ptr<Transport> transport;
  const SilhouetteModel* model = nullptr;
  bool hpgl = a.device == "hpgl";
  if (!hpgl && a.device != "auto") {
    model = find_silhouette_model(a.device);
    if (!model) throw UsageError("--device " + a.device + " is not known (see --list-devices)");
  }
  if (sending) {
    if (a.transport == "usb") {
      if (hpgl) throw UsageError("HPGL cutters are not driven over libusb: use --transport file:/dev/ttyUSB0");
      UsbOptions uo;
      uo.model = model ? model->key : "auto";
      auto usb = std::make_unique<UsbTransport>(uo);
      model = &usb->model();
      transport = std::move(usb);
    } else if (a.transport.rfind("file:", 0) == 0 && a.transport.size() > 5) {
      transport = std::make_unique<FileTransport>(a.transport.substr(5), FileTransportOptions{a.baud});
    } else if (a.transport == "mock" || a.transport.rfind("mock:vanish-after=", 0) == 0) {
      MockTransportOptions mo;
      if (a.transport != "mock") {
        const std::string n = a.transport.substr(std::string("mock:vanish-after=").size());
        try {
          mo.vanish_after_bytes = std::stoul(n);
        } catch (const std::exception&) {
          throw UsageError("--transport mock:vanish-after=N needs a byte count");
        }
      }
      transport = std::make_unique<MockTransport>(mo);
    } else {
      throw UsageError("--transport must be usb, file:PATH, mock or mock:vanish-after=N");
    }
  }
  if (!hpgl && !model) {
    const std::string ext = fs::path(a.output).extension().string();
    if (ext == ".hpgl" || ext == ".plt" || ext == ".hpg") hpgl = true;
    else model = find_silhouette_model("cameo3");
  }
  std::cout << "material " << material.name << ", device " << (hpgl ? "HPGL cutter" : model->name) << "\n";

  CutJobOptions co;
  co.draw = a.draw;
  co.score = !a.no_score;
  co.flat_creases = !a.skip_flat;
  PlanOptions po;
  po.optimise_order = !a.no_optimise;
  po.overcut_mm = a.overcut_mm;
  // Silhouette firmware compensates the drag knife itself; HPGL cutters need it done here.
  po.blade_offset_mm = hpgl ? (a.blade_offset_mm >= 0 ? a.blade_offset_mm : material.hpgl_blade_offset_mm) : 0;
  GpglOptions go;
  go.end = a.feed ? JobEnd::FeedPast : JobEnd::Home;
  HpglOptions ho;
  ho.units_per_mm = a.hpgl_units_per_mm;

  // Encode every page before sending anything, so a bad page stops the run up front.
  std::vector<EncodedJob> jobs;
  double before = 0, after = 0;
  for (int page : pages) {
    const CutJob job = cut_job_from_layout(layout, page, material, co);
    const PlannedJob plan = plan_paths(job, po);
    jobs.push_back(hpgl ? encode_hpgl(plan, ho) : encode_gpgl(plan, *model, go));
    int cuts = 0, scores = 0, draws = 0;
    for (const auto& p : plan.paths) (p.op == PathOp::Cut ? cuts : p.op == PathOp::Score ? scores : draws)++;
    before += plan.travel_before_mm;
    after += plan.travel_after_mm;
    std::cout << "page " << page + 1 << ": " << cuts << " cut, " << scores << " score, " << draws
              << " draw strokes" << (plan.registration_marks ? ", registration marks" : "")
              << "; tool-up travel " << fixed(plan.travel_before_mm) << " mm in layout order -> "
              << fixed(plan.travel_after_mm) << " mm planned";
    if (plan.travel_before_mm > 0) {
      // Can grow: creases go first even when the layout order was shorter.
      const double change = 100 * (plan.travel_after_mm / plan.travel_before_mm - 1);
      std::cout << " (" << (change >= 0 ? "+" : "") << fixed(change, 0) << "%)";
    }
    std::cout << "; tool down " << fixed(plan.tool_down_mm) << " mm; " << jobs.back().bytes.size() << " bytes\n";
  }
  if (pages.size() > 1)
    std::cout << "total tool-up travel " << fixed(before) << " mm -> " << fixed(after) << " mm\n";

  if (!a.output.empty()) {
    for (const EncodedJob& j : jobs) {
      const std::string path = page_output_path(a.output, j.page_number, jobs.size() > 1);
      write_file_atomic(path, j.bytes);
      std::cout << "wrote " << path << "\n";
    }
    return;
  }
  if (a.dry_run) {
    std::cout << "dry run: nothing written or sent\n";
    return;
  }

  const bool mock = a.transport.rfind("mock", 0) == 0;
  const bool ask = !a.yes && !mock && isatty(STDIN_FILENO);
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (ctx.cancel && ctx.cancel->cancelled()) {
      ctx.exit_code = kInterrupted;
      return;
    }
    if (i > 0 && ask) {
      std::cout << "Load the sheet for page " << jobs[i].page_number + 1 << " and press Enter..." << std::flush;
      std::string line;
      std::getline(std::cin, line);
    }
    try {
      const SendResult r = send_job(*transport, jobs[i], SendOptions{}, stderr_progress(ctx), ctx.cancel);
      std::cout << "sent page " << jobs[i].page_number + 1 << " to " << transport->status().description << " ("
                << r.bytes_sent << " bytes in " << r.chunks << " chunks"
                << (r.device_model.empty() ? "" : ", plotter says \"" + r.device_model + "\"") << ")\n";
    } catch (const DeviceError& e) {
      std::cerr << "foldkit cut: " << e.what() << "\n";
      ctx.exit_code = ctx.cancel && ctx.cancel->requested() ? kInterrupted : kBadInput;
      return;
    }
    if (auto* m = dynamic_cast<MockTransport*>(transport.get())) {
      // The mock keeps what it got: decode it back as a self-check of the whole chain.
      const DecodedGpgl d = hpgl ? DecodedGpgl{} : m->device().decoded();
      if (!hpgl)
        std::cout << "mock plotter decoded " << d.strokes.size() << " strokes so far"
                  << (d.ended ? ", end of job seen" : "") << "\n";
    }
  }
}

CommandRegistrar reg(70, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<CutArgs>();
  auto* cmd = app.add_subcommand("cut", "Cut a layout on a plotter (Silhouette GPGL over USB, HPGL) or write the job");
  cmd->add_option("LAYOUT", a->layout, "Layout file written by `foldkit layout` (docs/layout-format.md)");
  cmd->add_option("--page", a->page, "Page number (from 1) or all")->capture_default_str();
  cmd->add_option("--material", a->material, "Material preset from templates/materials")->capture_default_str();
  cmd->add_option("--templates", a->templates, "Templates folder (default: $FOLDKIT_TEMPLATES, installed, source tree)");
  cmd->add_option("--device", a->device, "auto, a model key (cameo3, portrait3, ... see --list-devices) or hpgl")
      ->capture_default_str();
  cmd->add_option("--transport", a->transport, "usb, file:PATH (/dev/usb/lp0, /dev/ttyUSB0, a file) or mock")
      ->capture_default_str();
  cmd->add_flag("--dry-run", a->dry_run, "Plan and encode, print the summary, send nothing");
  cmd->add_option("-o,--output", a->output, "Write the job to this file instead of sending (-pN added per page)");
  cmd->add_flag("--list-devices", a->list_devices, "List known models and connected plotters");
  cmd->add_flag("--list-materials", a->list_materials, "List material presets");
  cmd->add_flag("--draw", a->draw, "Also draw the layout's draw paths with the pen (material's pen holder)");
  cmd->add_flag("--no-score", a->no_score, "Leave out the creases");
  cmd->add_flag("--skip-flat-creases", a->skip_flat, "Leave out creases the layout marks flat");
  cmd->add_flag("--no-optimise", a->no_optimise, "Keep the layout's path order");
  cmd->add_option("--overcut", a->overcut_mm, "Overcut on closed cuts, mm")->capture_default_str();
  cmd->add_option("--blade-offset", a->blade_offset_mm, "HPGL drag-knife offset, mm (default: the material's)");
  cmd->add_option("--hpgl-units-per-mm", a->hpgl_units_per_mm, "HPGL resolution (40 = 1016/in; 40.1968 = 1021/in)")
      ->capture_default_str();
  cmd->add_option("--baud", a->baud, "Serial speed for tty transports")->capture_default_str();
  cmd->add_flag("--feed", a->feed, "GPGL: feed the sheet out past the job instead of returning home");
  cmd->add_flag("-y,--yes", a->yes, "Do not wait for Enter between pages");
  cmd->callback([a, &ctx]() {
    try {
      run_cut(*a, ctx);
    } catch (const DeviceError& e) {  // no plotter, no permission, unplugged: not a bug
      std::cerr << "foldkit cut: " << e.what() << "\n";
      ctx.exit_code = kBadInput;
    }
  });
});

}  // namespace
}  // namespace foldkit::cli
