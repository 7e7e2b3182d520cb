// foldkit cut LAYOUT.json [--device usb[:MODEL]|mock[:OPTIONS]|file:PATH|tty:PATH] [--protocol gpgl|hpgl]
//            [--model KEY] [--page N|all] [--material NAME] [--dry-run] [-o JOB.gpgl|JOB.hpgl]
//            [--preview OUT.svg|png] [--resume] [--wait-media S] [--pause-timeout S] [--busy-timeout S]
//            [--tool1 KIND] [--tool2 KIND] [--mat CODE] [--hpgl-swap-xy]
// Turns the pages of a layout into plotter jobs: plans the cut order, encodes GPGL or HPGL,
// then writes the job to a file or sends it to a plotter. A send that stops part-way (cable
// pulled, Ctrl-C, no media) leaves a small resume file; `--resume` carries on from the last
// command the plotter received whole.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "command_registry.hpp"
#include "length_option.hpp"
#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/encode_hpgl.hpp"
#include "foldkit/plotter/file_transport.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/render_cut_preview.hpp"
#include "foldkit/plotter/resume_job.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "foldkit/plotter/usb_transport.hpp"

namespace foldkit::cli {

void print_plotter_models(std::ostream& out);  // cmd_plotters.cpp

namespace {

namespace fs = std::filesystem;
using namespace foldkit::plotter;

struct CutArgs {
  std::string layout, page = "all", material = "card-160gsm", device = "usb", protocol, model;
  std::string output, templates, preview, resume_file, transport, tool1, tool2;
  bool dry_run = false, list_devices = false, list_materials = false, draw = false, no_score = false;
  bool no_optimise = false, feed = false, yes = false, skip_flat = false, resume = false, hpgl_swap_xy = false;
  double overcut_mm = 0.5, blade_offset_mm = -1, hpgl_units_per_mm = 40;
  double wait_media_s = 0, pause_timeout_s = 300, busy_timeout_s = 1800;
  int baud = 9600, mat = -1;
};

// Where the job goes, from --device.
struct Device {
  enum Kind { Usb, Mock, JobFile, Node } kind = Usb;  // JobFile: a plain file; Node: /dev/...
  std::string usb_model = "auto";
  std::string path;
  bool tty = false;
  MockTransportOptions mock;
  std::string mock_record;  // mock: write the bytes it received here
  std::string text;         // as given, for messages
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

std::size_t to_count(const std::string& v, const std::string& what) {
  std::size_t used = 0;
  unsigned long n = 0;
  try {
    n = std::stoul(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size()) throw UsageError(what + " needs a whole number, not \"" + v + "\"");
  return n;
}

// mock[:key=value,...]: vanish-after=BYTES, status=SEQ (status answers, e.g. 332: paused twice,
// then no media), no-media, busy=N, delay-ms=N, record=PATH.
Device parse_mock(const std::string& spec) {
  Device d;
  d.kind = Device::Mock;
  if (spec == "mock") return d;
  std::stringstream items(spec.substr(5));
  std::string item;
  while (std::getline(items, item, ',')) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq), value = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (key == "vanish-after") d.mock.vanish_after_bytes = to_count(value, "mock:vanish-after=");
    else if (key == "status" && value.find_first_not_of("01234") == std::string::npos) d.mock.device.status_script = value;
    else if (key == "no-media" && value.empty()) d.mock.device.idle_status = '2';
    else if (key == "busy") d.mock.device.busy_polls = static_cast<int>(to_count(value, "mock:busy="));
    else if (key == "delay-ms") d.mock.write_delay = std::chrono::milliseconds(to_count(value, "mock:delay-ms="));
    else if (key == "record" && !value.empty()) d.mock_record = value;
    else
      throw UsageError("--device mock: unknown option \"" + item +
                       "\" (vanish-after=BYTES, status=DIGITS, no-media, busy=N, delay-ms=N, record=PATH)");
  }
  return d;
}

Device parse_device(const std::string& spec) {
  Device d;
  if (spec == "usb" || spec.rfind("usb:", 0) == 0) {
    d.kind = Device::Usb;
    if (spec.size() > 4) {
      d.usb_model = spec.substr(4);
      if (!find_silhouette_model(d.usb_model))
        throw UsageError("--device " + spec + ": unknown model \"" + d.usb_model + "\" (see foldkit plotters --models)");
    }
  } else if (spec == "mock" || spec.rfind("mock:", 0) == 0) {
    d = parse_mock(spec);
  } else if ((spec.rfind("file:", 0) == 0 || spec.rfind("tty:", 0) == 0) && spec.find(':') + 1 < spec.size()) {
    d.tty = spec[0] == 't';
    d.path = spec.substr(spec.find(':') + 1);
    std::error_code ec;
    const auto st = fs::status(d.path, ec);
    const bool node = !ec && fs::exists(st) && !fs::is_regular_file(st);
    if (d.tty && !node) throw UsageError("--device " + spec + ": no such device (is the cutter plugged in?)");
    d.kind = node ? Device::Node : Device::JobFile;
  } else {
    throw UsageError("--device must be usb, usb:MODEL, mock[:OPTIONS], file:PATH or tty:PATH, not \"" + spec +
                     "\" (see foldkit plotters)");
  }
  d.text = spec;
  return d;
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

std::uint64_t fnv1a(std::string_view bytes, std::uint64_t h = 1469598103934665603ull) {
  for (const unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}
std::string hex(std::uint64_t v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

// Where an interrupted run got to, kept in a small JSON file beside the layout (written
// atomically after every chunk) so `--resume` sends nothing twice.
struct ResumeState {
  std::string layout_hash, jobs_hash;
  std::vector<int> pages_done;
  int page = -1;              // page being sent (0-based), -1: none started
  std::size_t delivered = 0;  // bytes of that page's job the plotter received whole
};

std::string resume_json(const ResumeState& s, const std::string& layout, const std::string& reached) {
  nlohmann::json j;
  j["format"] = "foldkit-cut-resume";
  j["version"] = 1;
  j["layout"] = fs::absolute(layout).string();
  j["layout_hash"] = s.layout_hash;
  j["jobs_hash"] = s.jobs_hash;
  j["pages_done"] = nlohmann::json::array();
  for (int p : s.pages_done) j["pages_done"].push_back(p + 1);
  j["page"] = s.page + 1;
  j["delivered_bytes"] = s.delivered;
  j["reached"] = reached;
  return j.dump(2) + "\n";
}

ResumeState read_resume(const std::string& path) {
  if (!fs::exists(path))
    throw UsageError("--resume: there is no resume file " + path + " (nothing was interrupted, or it was cut already)");
  ResumeState s;
  try {
    const auto j = nlohmann::json::parse(read_file(path, 1 << 20));
    if (j.at("format") != "foldkit-cut-resume" || j.at("version") != 1) throw InputError(path, "not a foldkit resume file");
    s.layout_hash = j.at("layout_hash").get<std::string>();
    s.jobs_hash = j.at("jobs_hash").get<std::string>();
    for (const auto& p : j.at("pages_done")) s.pages_done.push_back(p.get<int>() - 1);
    s.page = j.at("page").get<int>() - 1;
    s.delivered = j.at("delivered_bytes").get<std::size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("broken resume file: ") + e.what());
  }
  return s;
}

// "page 2, inside path 7 (cut, #3 in cut order)" for a resume point in `job`.
std::string reached_text(const EncodedJob& job, std::size_t delivered) {
  std::string s = "page " + std::to_string(job.page_number + 1) + ", ";
  if (delivered <= job.setup_end) return s + "before the first path";
  if (delivered >= job.end_begin) return s + "after the last path";
  for (const PathSpan& p : job.spans) {
    if (p.end <= delivered) continue;
    return s + (delivered > p.begin ? "inside" : "before") + " path " + std::to_string(p.source_path) + " (" +
           to_string(p.op) + ", #" + std::to_string(p.planned_index + 1) + " of " + std::to_string(job.spans.size()) +
           " in cut order)";
  }
  return s + "after the last path";
}

void run_cut(CutArgs a, CommandContext& ctx) {
  if (a.list_devices) {
    print_plotter_models(std::cout);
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
  if (a.layout.empty()) throw UsageError("cut: a LAYOUT file is required (or --list-materials)");
  if (a.dry_run && !a.output.empty()) throw UsageError("cut: --dry-run and -o exclude each other");
  if (a.overcut_mm < 0 || a.overcut_mm > 5) throw UsageError("--overcut must be 0..5 mm");
  if (a.wait_media_s < 0 || a.pause_timeout_s < 0) throw UsageError("--wait-media and --pause-timeout must be >= 0");
  if (!(a.busy_timeout_s > 0)) throw UsageError("--busy-timeout must be more than 0 seconds");

  // Before --device named where the job goes it named the model (and --transport the way);
  // old command lines keep working.
  if (!a.transport.empty() || a.device == "hpgl" || a.device == "auto" || find_silhouette_model(a.device)) {
    if (a.device == "hpgl") {
      if (a.protocol.empty()) a.protocol = "hpgl";
    } else if (a.device != "auto" && a.device != "usb") {
      if (a.model.empty()) a.model = a.device;
    }
    std::string way = a.transport.empty() ? "usb" : a.transport;
    if (way == "usb" && a.output.empty() && !a.model.empty() && find_silhouette_model(a.model)) way = "usb:" + a.model;
    a.device = way;
  }
  if (!a.output.empty() && a.device != "usb") throw UsageError("cut: -o and --device exclude each other (-o X is --device file:X)");
  const bool writing_file = !a.output.empty();
  Device dev = writing_file ? parse_device("file:" + a.output) : parse_device(a.device);
  if (writing_file) dev.kind = Device::JobFile;
  if (dev.kind == Device::JobFile && !writing_file) a.output = dev.path;
  const bool to_file = dev.kind == Device::JobFile;
  const bool sending = !to_file && !a.dry_run;
  if (!a.preview.empty() && (dev.kind != Device::Mock || a.dry_run))
    throw UsageError("--preview shows what the mock plotter cut: use it with --device mock");
  if (a.resume && !sending) throw UsageError("--resume continues sending to a device; it does nothing with files or --dry-run");

  // Protocol: --protocol, else the job file's extension, else GPGL.
  bool hpgl = a.protocol == "hpgl";
  if (a.protocol.empty() && to_file) {
    const std::string ext = fs::path(dev.path).extension().string();
    hpgl = ext == ".hpgl" || ext == ".plt" || ext == ".hpg";
  }
  if (hpgl && dev.kind == Device::Usb)
    throw UsageError("HPGL cutters are not driven over libusb: use --device tty:/dev/ttyUSB0 or file:/dev/usb/lp0");
  if (hpgl && dev.kind == Device::Mock) throw UsageError("the mock plotter is a Silhouette: it speaks GPGL only");
  const SilhouetteModel* model = nullptr;
  if (!a.model.empty()) {
    model = find_silhouette_model(a.model);
    if (!model) throw UsageError("--model " + a.model + " is not known (see foldkit plotters --models)");
    if (hpgl) throw UsageError("--model names a Silhouette (GPGL) machine; it does not go with HPGL");
    if (dev.kind == Device::Usb && dev.usb_model != "auto" && dev.usb_model != a.model)
      throw UsageError("--device " + dev.text + " and --model " + a.model + " disagree");
  }
  if (dev.kind == Device::Usb && dev.usb_model != "auto") model = find_silhouette_model(dev.usb_model);

  const std::string layout_text = read_file(a.layout);
  const LayoutDocument layout = parse_layout(layout_text, a.layout);
  Material material = load_material(templates, a.material);
  // The tools mounted today override the material's (Studio sends `TF` only for an AutoBlade).
  for (const auto& [holder, name] : {std::pair{0, a.tool1}, std::pair{1, a.tool2}}) {
    if (name.empty()) continue;
    const auto tool = holder_tool_from_string(name);
    if (!tool)
      throw UsageError("--tool" + std::to_string(holder + 1) + " must be autoblade, ratchet, scoring-tool or pen, not \"" +
                       name + "\"");
    material.holder_tools[static_cast<std::size_t>(holder)] = *tool;
  }
  const std::vector<int> pages = pages_to_cut(a.page, layout.pages.size());

  // A connected USB plotter says which model it is.
  std::unique_ptr<Transport> transport;
  MockTransport* mock = nullptr;
  if (sending) {
    if (dev.kind == Device::Usb) {
      UsbOptions uo;
      uo.model = model ? model->key : "auto";
      auto usb = std::make_unique<UsbTransport>(uo);
      model = &usb->model();
      transport = std::move(usb);
    } else if (dev.kind == Device::Node) {
      transport = std::make_unique<FileTransport>(dev.path, FileTransportOptions{a.baud});
    } else {
      if (const SilhouetteModel* m = model ? model : find_silhouette_model("cameo3")) {
        const FakeSilhouetteOptions profile = fake_options_for(*m);
        dev.mock.device.tool_holders = profile.tool_holders;
        dev.mock.device.speed_max = profile.speed_max;
        dev.mock.device.force_max = profile.force_max;
        dev.mock.device.autoblade_in_holder1 = profile.autoblade_in_holder1;
      }
      auto m = std::make_unique<MockTransport>(dev.mock);
      mock = m.get();
      transport = std::move(m);
    }
  }
  if (!hpgl && !model) model = find_silhouette_model("cameo3");
  std::cout << "material " << material.name << ", " << (hpgl ? "HPGL cutter" : model->name) << " ("
            << (hpgl ? "HPGL" : "GPGL") << ")"
            << (a.dry_run ? "" : to_file ? ", to " + dev.path : ", to " + transport->status().description) << "\n";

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
  go.mat = a.mat;
  HpglOptions ho;
  ho.units_per_mm = a.hpgl_units_per_mm;
  ho.swap_xy = a.hpgl_swap_xy;

  // Encode every page before sending anything, so a bad page stops the run up front.
  std::vector<EncodedJob> jobs;
  std::vector<bool> marks;
  double before = 0, after = 0;
  for (int page : pages) {
    const CutJob job = cut_job_from_layout(layout, page, material, co);
    const PlannedJob plan = plan_paths(job, po);
    jobs.push_back(hpgl ? encode_hpgl(plan, ho) : encode_gpgl(plan, *model, go));
    marks.push_back(plan.registration_marks);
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

  if (to_file) {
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

  // The resume file ties progress to these exact bytes: other options, another layout -> refused.
  // The mock keeps progress only when asked to (--resume-file): it is a rehearsal.
  const bool keep_progress = dev.kind != Device::Mock || !a.resume_file.empty();
  if (a.resume && !keep_progress) throw UsageError("--resume with --device mock needs the --resume-file of the interrupted run");
  const std::string resume_path = a.resume_file.empty() ? a.layout + ".cut-resume.json" : a.resume_file;
  ResumeState state;
  state.layout_hash = hex(fnv1a(layout_text));
  std::uint64_t h = fnv1a(std::to_string(jobs.size()));
  for (const EncodedJob& j : jobs) h = fnv1a(j.bytes, fnv1a(std::to_string(j.page_number), h));
  state.jobs_hash = hex(h);
  if (a.resume) {
    const ResumeState saved = read_resume(resume_path);
    if (saved.layout_hash != state.layout_hash)
      throw UsageError("--resume: " + a.layout + " changed since the interrupted run (" + resume_path + ")");
    if (saved.jobs_hash != state.jobs_hash)
      throw UsageError("--resume: these options make different jobs than the interrupted run; give the same "
                       "--page, --material, --model/--device, --protocol and planning options as then");
    state.pages_done = saved.pages_done;
    state.page = saved.page;
    state.delivered = saved.delivered;
  } else if (keep_progress && fs::exists(resume_path)) {
    throw UsageError("an interrupted run left " + resume_path +
                     ": add --resume to carry on from where it stopped, or delete the file to start over");
  }
  auto save_state = [&](const EncodedJob& job) {
    if (keep_progress) write_file_atomic(resume_path, resume_json(state, a.layout, reached_text(job, state.delivered)));
  };
  // The mock's received bytes, for tests and --device mock:record=PATH (even after a failure).
  auto record_mock = [&]() {
    if (mock && !dev.mock_record.empty()) write_file_atomic(dev.mock_record, mock->device().job_bytes());
  };

  SendOptions so;
  so.media_timeout = std::chrono::milliseconds(static_cast<long>(a.wait_media_s * 1000));
  so.pause_timeout = std::chrono::milliseconds(static_cast<long>(a.pause_timeout_s * 1000));
  so.ready_timeout = std::chrono::milliseconds(static_cast<long>(a.busy_timeout_s * 1000));
  const bool ask = !a.yes && dev.kind != Device::Mock && isatty(STDIN_FILENO);
  bool first_sent = true;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const EncodedJob& job = jobs[i];
    const int page = job.page_number;
    if (std::find(state.pages_done.begin(), state.pages_done.end(), page) != state.pages_done.end()) {
      std::cout << "page " << page + 1 << ": cut before the interruption, skipped\n";
      continue;
    }
    if (ctx.cancel && ctx.cancel->cancelled()) {
      ctx.exit_code = kInterrupted;
      record_mock();
      return;
    }
    if (!first_sent && ask) {
      std::cout << "Load the sheet for page " << page + 1 << " and press Enter..." << std::flush;
      std::string line;
      std::getline(std::cin, line);
    }
    first_sent = false;
    // Carry on inside the page that was interrupted, else the whole page.
    ResumedJob resumed = resume_job(job, a.resume && page == state.page ? state.delivered : 0);
    if (resumed.from > 0)
      std::cout << "resuming " << reached_text(job, resumed.from) << ": " << resumed.from << " of " << job.bytes.size()
                << " bytes reached the plotter before; they are not sent again\n";
    state.page = page;
    state.delivered = resumed.from;
    so.on_delivered = [&](std::size_t d) {
      state.delivered = resumed.original_offset(d);
      save_state(job);
    };
    const std::size_t mock_before = mock ? mock->device().job_bytes().size() : 0;
    try {
      const SendResult r = send_job(*transport, resumed.job, so, stderr_progress(ctx), ctx.cancel);
      std::cout << "sent page " << page + 1 << " to " << transport->status().description << " (" << r.bytes_sent
                << " bytes in " << r.chunks << " chunks"
                << (r.device_model.empty() ? "" : ", plotter says \"" + r.device_model + "\"") << ")\n";
    } catch (const SendError& e) {
      if (e.delivered() > 0) state.delivered = resumed.original_offset(e.delivered());
      save_state(job);
      record_mock();
      std::cerr << "foldkit cut: " << e.what() << "\n";
      std::cerr << "foldkit cut: reached " << reached_text(job, state.delivered) << " (" << state.delivered << " of "
                << job.bytes.size() << " bytes delivered)";
      if (keep_progress)
        std::cerr << "; progress saved in " << resume_path << ": run the same command with --resume to carry on";
      std::cerr << "\n";
      ctx.exit_code = e.cancelled() || (ctx.cancel && ctx.cancel->requested()) ? kInterrupted : kBadInput;
      return;
    }
    state.pages_done.push_back(page);
    state.delivered = 0;
    if (mock) {
      // What the fake plotter made of this page's bytes: its strokes per tool.
      const DecodedGpgl d = decode_gpgl(mock->device().job_bytes().substr(mock_before));
      std::cout << "mock plotter cut " << d.strokes.size() << " strokes" << (d.ended ? ", end of job seen" : "");
      if (!mock->device().rejected().empty())
        std::cout << ", rejected " << mock->device().rejected().size() << " malformed commands";
      std::cout << "\n";
      if (!a.preview.empty()) {
        CutPreviewOptions pv;
        const LayoutPage& lp = layout.pages[static_cast<std::size_t>(page)];
        pv.width_mm = lp.width_mm;
        pv.height_mm = lp.height_mm;
        if (marks[i] && go.marks.relative_to_marks) pv.origin_mm = {go.marks.left_mm, go.marks.top_mm};
        pv.title = fs::path(a.layout).filename().string() + " page " + std::to_string(page + 1) + ": what the mock " +
                   model->name + " cut";
        const std::string out = page_output_path(a.preview, page, jobs.size() > 1);
        write_cut_preview(out, d.strokes, pv);
        std::cout << "wrote " << out << "\n";
      }
    }
    if (i + 1 < jobs.size()) {
      state.page = jobs[i + 1].page_number;
      save_state(jobs[i + 1]);
    }
  }
  record_mock();
  std::error_code ec;
  if (keep_progress && fs::remove(resume_path, ec) && a.resume) std::cout << "all pages cut; removed " << resume_path << "\n";
}

CommandRegistrar reg(70, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<CutArgs>();
  auto* cmd = app.add_subcommand("cut", "Cut a layout on a plotter (Silhouette GPGL over USB, HPGL) or write the job");
  cmd->add_option("LAYOUT", a->layout, "Layout file written by `foldkit layout` (docs/layout-format.md)");
  cmd->add_option("--device", a->device,
                  "Where the job goes: usb (the first plotter found), usb:MODEL, mock[:OPTIONS] (in-process fake "
                  "Cameo 3), file:PATH (a job file, or /dev/usb/lp0), tty:PATH (/dev/ttyUSB0)")
      ->capture_default_str();
  cmd->add_option("--protocol", a->protocol, "gpgl or hpgl (default: from the job file's extension .gpgl/.hpgl/.plt, else gpgl)")
      ->check(CLI::IsMember({"gpgl", "hpgl"}));
  cmd->add_option("--model", a->model, "Silhouette model the GPGL is for (default: what USB finds, else cameo3)");
  cmd->add_option("--page", a->page, "Page number (from 1) or all")->capture_default_str();
  cmd->add_option("--material", a->material, "Material preset from templates/materials")->capture_default_str();
  cmd->add_option("--templates", a->templates, "Templates folder (default: $FOLDKIT_TEMPLATES, installed, source tree)");
  cmd->add_flag("--dry-run", a->dry_run, "Plan and encode, print the summary, send nothing");
  cmd->add_option("-o,--output", a->output, "Write the job to this file instead of sending (-pN added per page)");
  cmd->add_option("--preview", a->preview, "With --device mock: draw what it cut, per tool (.svg or .png; -pN per page)");
  cmd->add_flag("--resume", a->resume, "Carry on an interrupted run from where the plotter stopped");
  cmd->add_option("--resume-file", a->resume_file, "Progress file (default: LAYOUT.cut-resume.json)");
  cmd->add_option("--wait-media", a->wait_media_s, "Seconds to wait for a sheet when the plotter has none (0: stop)")
      ->capture_default_str();
  cmd->add_option("--pause-timeout", a->pause_timeout_s, "Seconds to wait while the plotter is paused")
      ->capture_default_str();
  cmd->add_option("--busy-timeout", a->busy_timeout_s,
                  "Seconds the plotter may stay busy (moving) before a chunk; dense slow jobs need long")
      ->capture_default_str();
  cmd->add_option("--tool1", a->tool1, "What holder 1 holds: autoblade, ratchet, scoring-tool or pen (default: the material's)");
  cmd->add_option("--tool2", a->tool2, "What holder 2 holds (default: the material's, scoring-tool)");
  cmd->add_option("--mat", a->mat, "GPGL mat code TG: 0 none, 1 12x12, 2 12x24, 3 Portrait 8x12, 8 15x15, 9 24x24 "
                                   "(default: the model's standard mat, or its long mat for long sheets)")
      ->check(CLI::IsMember(std::vector<int>{0, 1, 2, 3, 8, 9}));
  cmd->add_flag("--hpgl-swap-xy", a->hpgl_swap_xy, "HPGL: send x along the feed (cutters that take the sheet sideways)");
  cmd->add_flag("--list-devices", a->list_devices, "List known plotter models (as `foldkit plotters --models`)");
  cmd->add_flag("--list-materials", a->list_materials, "List material presets");
  cmd->add_flag("--draw", a->draw, "Also draw the layout's draw paths with the pen (material's pen holder)");
  cmd->add_flag("--no-score", a->no_score, "Leave out the creases");
  cmd->add_flag("--skip-flat-creases", a->skip_flat, "Leave out creases the layout marks flat");
  cmd->add_flag("--no-optimise", a->no_optimise, "Keep the layout's path order");
  add_length_option(cmd, "--overcut", a->overcut_mm, "Overcut on closed cuts")->capture_default_str();
  add_length_option(cmd, "--blade-offset", a->blade_offset_mm, "HPGL drag-knife offset (default: the material's)");
  cmd->add_option("--hpgl-units-per-mm", a->hpgl_units_per_mm, "HPGL resolution (40 = 1016/in; 40.1968 = 1021/in)")
      ->capture_default_str();
  cmd->add_option("--baud", a->baud, "Serial speed for tty devices")->capture_default_str();
  cmd->add_flag("--feed", a->feed, "GPGL: feed the sheet out past the job instead of returning home");
  cmd->add_flag("-y,--yes", a->yes, "Do not wait for Enter between pages");
  // Before --device named the destination: --device MODEL --transport usb|file:PATH|mock.
  cmd->add_option("--transport", a->transport)->group("");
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
