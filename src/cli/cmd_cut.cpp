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
#include <optional>
#include <sstream>

#include "command_registry.hpp"
#include "length_option.hpp"
#include "templates_root.hpp"
#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/device_spec.hpp"
#include "foldkit/plotter/encode_page.hpp"
#include "foldkit/plotter/file_transport.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/render_cut_preview.hpp"
#include "foldkit/plotter/resume_job.hpp"
#include "foldkit/plotter/resume_state.hpp"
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

std::string fixed(double v, int digits = 1) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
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
  if (used != page.size() || n < 1)
    throw UsageError("--page must be a page number from 1 or \"all\", not \"" + page + "\"");
  if (static_cast<std::size_t>(n) > count)
    throw UsageError("--page " + page + ": the layout has " + std::to_string(count) + " page(s)");
  return {n - 1};
}

std::string page_output_path(const std::string& out, int page, bool several) {
  if (!several) return out;
  const fs::path p(out);
  return (p.parent_path() / (p.stem().string() + "-p" + std::to_string(page + 1) + p.extension().string())).string();
}

void check_cut_args(const CutArgs& a) {
  if (a.layout.empty()) throw UsageError("cut: a LAYOUT file is required (or --list-materials)");
  if (a.dry_run && !a.output.empty()) throw UsageError("cut: --dry-run and -o exclude each other");
  if (a.overcut_mm < 0 || a.overcut_mm > 5) throw UsageError("--overcut must be 0..5 mm");
  if (a.wait_media_s < 0 || a.pause_timeout_s < 0) throw UsageError("--wait-media and --pause-timeout must be >= 0");
  if (!(a.busy_timeout_s > 0)) throw UsageError("--busy-timeout must be more than 0 seconds");
}

// Before --device named where the job goes it named the model (and --transport the way);
// old command lines keep working.
void translate_old_device_options(CutArgs& a) {
  if (a.transport.empty() && a.device != "hpgl" && a.device != "auto" && !find_silhouette_model(a.device)) return;
  if (a.device == "hpgl") {
    if (a.protocol.empty()) a.protocol = "hpgl";
  } else if (a.device != "auto" && a.device != "usb") {
    if (a.model.empty()) a.model = a.device;
  }
  std::string way = a.transport.empty() ? "usb" : a.transport;
  if (way == "usb" && a.output.empty() && !a.model.empty() && find_silhouette_model(a.model)) way = "usb:" + a.model;
  a.device = way;
}

// Where the job goes, in which protocol, for which machine.
struct Destination {
  DeviceSpec dev;
  bool to_file = false;  // a job file (-o or --device file:PATH)
  bool sending = false;  // to a device, not a dry run
  bool hpgl = false;
  const SilhouetteModel* model = nullptr;  // GPGL; set once known (USB: what is connected)
};

Destination choose_destination(CutArgs& a) {
  if (!a.output.empty() && a.device != "usb")
    throw UsageError("cut: -o and --device exclude each other (-o X is --device file:X)");
  const bool writing_file = !a.output.empty();
  Destination d;
  d.dev = parse_device_spec(writing_file ? "file:" + a.output : a.device);
  DeviceSpec& dev = d.dev;
  if (writing_file) dev.kind = DeviceSpec::JobFile;
  if (dev.kind == DeviceSpec::JobFile && !writing_file) a.output = dev.path;
  d.to_file = dev.kind == DeviceSpec::JobFile;
  d.sending = !d.to_file && !a.dry_run;
  if (!a.preview.empty() && (dev.kind != DeviceSpec::Mock || a.dry_run))
    throw UsageError("--preview shows what the mock plotter cut: use it with --device mock");
  if (a.resume && !d.sending)
    throw UsageError("--resume continues sending to a device; it does nothing with files or --dry-run");

  // Protocol: --protocol, else the job file's extension, else GPGL.
  d.hpgl = a.protocol == "hpgl";
  if (a.protocol.empty() && d.to_file) {
    const std::string ext = fs::path(dev.path).extension().string();
    d.hpgl = ext == ".hpgl" || ext == ".plt" || ext == ".hpg";
  }
  if (d.hpgl && dev.kind == DeviceSpec::Usb)
    throw UsageError("HPGL cutters are not driven over libusb: use --device tty:/dev/ttyUSB0 or file:/dev/usb/lp0");
  if (d.hpgl && dev.kind == DeviceSpec::Mock) throw UsageError("the mock plotter is a Silhouette: it speaks GPGL only");
  if (!a.model.empty()) {
    d.model = find_silhouette_model(a.model);
    if (!d.model) throw UsageError("--model " + a.model + " is not known (see foldkit plotters --models)");
    if (d.hpgl) throw UsageError("--model names a Silhouette (GPGL) machine; it does not go with HPGL");
    if (dev.kind == DeviceSpec::Usb && dev.usb_model != "auto" && dev.usb_model != a.model)
      throw UsageError("--device " + dev.text + " and --model " + a.model + " disagree");
  }
  if (dev.kind == DeviceSpec::Usb && dev.usb_model != "auto") d.model = find_silhouette_model(dev.usb_model);
  return d;
}

// The material preset, with the tools mounted today in place of the material's (Studio sends
// `TF` only for an AutoBlade).
Material cut_material(const std::string& templates, const CutArgs& a) {
  Material material = load_material(templates, a.material);
  for (const auto& [holder, name] : {std::pair{0, a.tool1}, std::pair{1, a.tool2}}) {
    if (name.empty()) continue;
    const auto tool = holder_tool_from_string(name);
    if (!tool)
      throw UsageError("--tool" + std::to_string(holder + 1) +
                       " must be autoblade, ratchet, scoring-tool or pen, not \"" + name + "\"");
    material.holder_tools[static_cast<std::size_t>(holder)] = *tool;
  }
  return material;
}

struct Connection {
  std::unique_ptr<Transport> transport;
  MockTransport* mock = nullptr;
};

// Opens the device. A connected USB plotter says which model it is (d.model).
Connection connect(Destination& d, const CutArgs& a) {
  Connection c;
  if (!d.sending) return c;
  if (d.dev.kind == DeviceSpec::Usb) {
    UsbOptions uo;
    uo.model = d.model ? d.model->key : "auto";
    auto usb = std::make_unique<UsbTransport>(uo);
    d.model = &usb->model();
    c.transport = std::move(usb);
  } else if (d.dev.kind == DeviceSpec::Node) {
    c.transport = std::make_unique<FileTransport>(d.dev.path, FileTransportOptions{a.baud});
  } else {
    if (const SilhouetteModel* m = d.model ? d.model : find_silhouette_model("cameo3")) {
      const FakeSilhouetteOptions profile = fake_options_for(*m);
      d.dev.mock.device.tool_holders = profile.tool_holders;
      d.dev.mock.device.speed_max = profile.speed_max;
      d.dev.mock.device.force_max = profile.force_max;
      d.dev.mock.device.autoblade_in_holder1 = profile.autoblade_in_holder1;
    }
    auto m = std::make_unique<MockTransport>(d.dev.mock);
    c.mock = m.get();
    c.transport = std::move(m);
  }
  return c;
}

PageEncoding page_encoding(const CutArgs& a, const Destination& d) {
  PageEncoding e;
  e.protocol = d.hpgl ? Protocol::Hpgl : Protocol::Gpgl;
  e.model = d.model;
  e.cut.draw = a.draw;
  e.cut.score = !a.no_score;
  e.cut.flat_creases = !a.skip_flat;
  e.plan.optimise_order = !a.no_optimise;
  e.plan.overcut_mm = a.overcut_mm;
  e.blade_offset_mm = a.blade_offset_mm;
  e.gpgl.end = a.feed ? JobEnd::FeedPast : JobEnd::Home;
  e.gpgl.mat = a.mat;
  e.hpgl.units_per_mm = a.hpgl_units_per_mm;
  e.hpgl.swap_xy = a.hpgl_swap_xy;
  return e;
}

// "page 1: 12 cut, 30 score, 0 draw strokes; tool-up travel ... mm planned; ... bytes".
void print_page_summary(const EncodedPage& page, int page_number) {
  const PlannedJob& plan = page.plan;
  int cuts = 0, scores = 0, draws = 0;
  for (const auto& p : plan.paths) (p.op == PathOp::Cut ? cuts : p.op == PathOp::Score ? scores : draws)++;
  std::cout << "page " << page_number + 1 << ": " << cuts << " cut, " << scores << " score, " << draws
            << " draw strokes" << (plan.registration_marks ? ", registration marks" : "") << "; tool-up travel "
            << fixed(plan.travel_before_mm) << " mm in layout order -> " << fixed(plan.travel_after_mm)
            << " mm planned";
  if (plan.travel_before_mm > 0) {
    // Can grow: creases go first even when the layout order was shorter.
    const double change = 100 * (plan.travel_after_mm / plan.travel_before_mm - 1);
    std::cout << " (" << (change >= 0 ? "+" : "") << fixed(change, 0) << "%)";
  }
  std::cout << "; tool down " << fixed(plan.tool_down_mm) << " mm; " << page.job.bytes.size() << " bytes\n";
}

// The jobs of every page to cut, encoded before anything is sent so that a bad page stops the
// run up front; and whether each page has registration marks.
struct EncodedPages {
  std::vector<EncodedJob> jobs;
  std::vector<bool> marks;
};
EncodedPages encode_pages(const LayoutDocument& layout, const std::vector<int>& pages, const Material& material,
                          const PageEncoding& encoding) {
  EncodedPages out;
  double before = 0, after = 0;
  for (int page : pages) {
    EncodedPage encoded = encode_page(layout, page, material, encoding);
    out.marks.push_back(encoded.plan.registration_marks);
    before += encoded.plan.travel_before_mm;
    after += encoded.plan.travel_after_mm;
    print_page_summary(encoded, page);
    out.jobs.push_back(std::move(encoded.job));
  }
  if (pages.size() > 1) std::cout << "total tool-up travel " << fixed(before) << " mm -> " << fixed(after) << " mm\n";
  return out;
}

// Sends the encoded jobs page by page, keeping the resume file up to date, and resumes an
// interrupted run (--resume).
class CutSender {
 public:
  CutSender(const CutArgs& a, const Destination& d, Connection& c, const LayoutDocument& layout,
            const std::string& layout_text, const EncodedPages& pages, const PageEncoding& encoding,
            CommandContext& ctx)
      : a_(a), d_(d), c_(c), layout_(layout), pages_(pages), encoding_(encoding), ctx_(ctx),
        // The mock keeps progress only when asked to (--resume-file): it is a rehearsal.
        keep_progress_(d.dev.kind != DeviceSpec::Mock || !a.resume_file.empty()),
        resume_path_(a.resume_file.empty() ? a.layout + ".cut-resume.json" : a.resume_file) {
    start_state(layout_text);
    so_.media_timeout = std::chrono::milliseconds(static_cast<long>(a.wait_media_s * 1000));
    so_.pause_timeout = std::chrono::milliseconds(static_cast<long>(a.pause_timeout_s * 1000));
    so_.ready_timeout = std::chrono::milliseconds(static_cast<long>(a.busy_timeout_s * 1000));
    so_.stop.cancel = ctx_.cancel;
  }

  void send_all() {
    const std::vector<EncodedJob>& jobs = pages_.jobs;
    const bool ask = !a_.yes && d_.dev.kind != DeviceSpec::Mock && isatty(STDIN_FILENO);
    bool first_sent = true;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const int page = jobs[i].page_number;
      if (std::find(state_.pages_done.begin(), state_.pages_done.end(), page) != state_.pages_done.end()) {
        std::cout << "page " << page + 1 << ": cut before the interruption, skipped\n";
        continue;
      }
      if (ctx_.cancel && ctx_.cancel->cancelled()) {
        ctx_.exit_code = kInterrupted;
        record_mock();
        return;
      }
      if (!first_sent && ask) {
        std::cout << "Load the sheet for page " << page + 1 << " and press Enter..." << std::flush;
        std::string line;
        std::getline(std::cin, line);
      }
      first_sent = false;
      if (!send_page(i)) return;
      if (i + 1 < jobs.size()) {
        state_.page = jobs[i + 1].page_number;
        save_state(jobs[i + 1]);
      }
    }
    record_mock();
    std::error_code ec;
    if (keep_progress_ && fs::remove(resume_path_, ec) && a_.resume)
      std::cout << "all pages cut; removed " << resume_path_ << "\n";
  }

 private:
  // The resume file ties progress to these exact bytes: other options, another layout -> refused.
  void start_state(const std::string& layout_text) {
    if (a_.resume && !keep_progress_)
      throw UsageError("--resume with --device mock needs the --resume-file of the interrupted run");
    state_.layout_hash = layout_fingerprint(layout_text);
    state_.jobs_hash = jobs_fingerprint(pages_.jobs);
    if (a_.resume) {
      if (!fs::exists(resume_path_))
        throw UsageError("--resume: there is no resume file " + resume_path_ +
                         " (nothing was interrupted, or it was cut already)");
      const ResumeState saved = read_resume_state(resume_path_);
      if (saved.layout_hash != state_.layout_hash)
        throw UsageError("--resume: " + a_.layout + " changed since the interrupted run (" + resume_path_ + ")");
      if (saved.jobs_hash != state_.jobs_hash)
        throw UsageError(
            "--resume: these options make different jobs than the interrupted run; give the same "
            "--page, --material, --model/--device, --protocol and planning options as then");
      state_.pages_done = saved.pages_done;
      state_.page = saved.page;
      state_.delivered = saved.delivered;
    } else if (keep_progress_ && fs::exists(resume_path_)) {
      throw UsageError("an interrupted run left " + resume_path_ +
                       ": add --resume to carry on from where it stopped, or delete the file to start over");
    }
  }

  void save_state(const EncodedJob& job) {
    if (keep_progress_)
      write_file_atomic(resume_path_,
                        resume_state_json(state_, a_.layout, resume_position_text(job, state_.delivered)));
  }

  // The mock's received bytes, for tests and --device mock:record=PATH (even after a failure).
  void record_mock() {
    if (c_.mock && !d_.dev.mock_record.empty()) write_file_atomic(d_.dev.mock_record, c_.mock->device().job_bytes());
  }

  // Sends job i; false when the send failed (the exit code is set, progress saved).
  bool send_page(std::size_t i) {
    const EncodedJob& job = pages_.jobs[i];
    const int page = job.page_number;
    // Carry on inside the page that was interrupted, else the whole page.
    ResumedJob resumed = resume_job(job, a_.resume && page == state_.page ? state_.delivered : 0);
    if (resumed.from > 0)
      std::cout << "resuming " << resume_position_text(job, resumed.from) << ": " << resumed.from << " of "
                << job.bytes.size() << " bytes reached the plotter before; they are not sent again\n";
    state_.page = page;
    state_.delivered = resumed.from;
    so_.on_delivered = [&](std::size_t d) {
      state_.delivered = resumed.original_offset(d);
      save_state(job);
    };
    Transport& transport = *c_.transport;
    const std::size_t mock_before = c_.mock ? c_.mock->device().job_bytes().size() : 0;
    try {
      const SendResult r = send_job(transport, resumed.job, so_, stderr_progress(ctx_));
      std::cout << "sent page " << page + 1 << " to " << transport.status().description << " (" << r.bytes_sent
                << " bytes in " << r.chunks << " chunks"
                << (r.device_model.empty() ? "" : ", plotter says \"" + r.device_model + "\"") << ")\n";
    } catch (const SendError& e) {
      if (e.delivered() > 0) state_.delivered = resumed.original_offset(e.delivered());
      save_state(job);
      record_mock();
      std::cerr << "foldkit cut: " << e.what() << "\n";
      std::cerr << "foldkit cut: reached " << resume_position_text(job, state_.delivered) << " (" << state_.delivered
                << " of " << job.bytes.size() << " bytes delivered)";
      if (keep_progress_)
        std::cerr << "; progress saved in " << resume_path_ << ": run the same command with --resume to carry on";
      std::cerr << "\n";
      ctx_.exit_code = e.cancelled() || (ctx_.cancel && ctx_.cancel->requested()) ? kInterrupted : kBadInput;
      return false;
    }
    state_.pages_done.push_back(page);
    state_.delivered = 0;
    if (c_.mock) report_mock_page(i, mock_before);
    return true;
  }

  // What the fake plotter made of page i's bytes: its strokes per tool (and --preview).
  void report_mock_page(std::size_t i, std::size_t mock_before) {
    const int page = pages_.jobs[i].page_number;
    const DecodedGpgl d = decode_gpgl(c_.mock->device().job_bytes().substr(mock_before));
    std::cout << "mock plotter cut " << d.strokes.size() << " strokes" << (d.ended ? ", end of job seen" : "");
    if (!c_.mock->device().rejected().empty())
      std::cout << ", rejected " << c_.mock->device().rejected().size() << " malformed commands";
    std::cout << "\n";
    if (a_.preview.empty()) return;
    const plotter::RegistrationMarks& marks = encoding_.gpgl.marks;
    CutPreviewOptions pv;
    const LayoutPage& lp = layout_.pages[static_cast<std::size_t>(page)];
    pv.width_mm = lp.width_mm;
    pv.height_mm = lp.height_mm;
    if (pages_.marks[i] && marks.relative_to_marks) pv.origin_mm = {marks.left_mm, marks.top_mm};
    pv.title = fs::path(a_.layout).filename().string() + " page " + std::to_string(page + 1) + ": what the mock " +
               d_.model->name + " cut";
    const std::string out = page_output_path(a_.preview, page, pages_.jobs.size() > 1);
    write_cut_preview(out, d.strokes, pv);
    std::cout << "wrote " << out << "\n";
  }

  const CutArgs& a_;
  const Destination& d_;
  Connection& c_;
  const LayoutDocument& layout_;
  const EncodedPages& pages_;
  const PageEncoding& encoding_;
  CommandContext& ctx_;
  const bool keep_progress_;
  const std::string resume_path_;
  ResumeState state_;
  SendOptions so_;
};

void run_cut(CutArgs a, CommandContext& ctx) {
  if (a.list_devices) {
    print_plotter_models(std::cout);
    return;
  }
  const std::string templates = find_templates_dir(a.templates, {installed_templates_beside_executable()});
  if (a.list_materials) {
    for (const auto& name : list_materials(templates)) {
      const Material m = load_material(templates, name);
      std::cout << std::left << std::setw(20) << name << m.description << "\n";
    }
    return;
  }
  check_cut_args(a);
  translate_old_device_options(a);
  Destination dest = choose_destination(a);

  const std::string layout_text = read_file(a.layout);
  const LayoutDocument layout = parse_layout(layout_text, a.layout);
  const Material material = cut_material(templates, a);
  const std::vector<int> pages = pages_to_cut(a.page, layout.pages.size());

  Connection connection = connect(dest, a);
  if (!dest.hpgl && !dest.model) dest.model = find_silhouette_model("cameo3");
  std::cout << "material " << material.name << ", " << (dest.hpgl ? "HPGL cutter" : dest.model->name) << " ("
            << (dest.hpgl ? "HPGL" : "GPGL") << ")"
            << (a.dry_run      ? ""
                : dest.to_file ? ", to " + dest.dev.path
                               : ", to " + connection.transport->status().description)
            << "\n";

  const PageEncoding encoding = page_encoding(a, dest);
  const EncodedPages encoded = encode_pages(layout, pages, material, encoding);
  if (dest.to_file) {
    for (const EncodedJob& j : encoded.jobs) {
      const std::string path = page_output_path(a.output, j.page_number, encoded.jobs.size() > 1);
      write_file_atomic(path, j.bytes);
      std::cout << "wrote " << path << "\n";
    }
    return;
  }
  if (a.dry_run) {
    std::cout << "dry run: nothing written or sent\n";
    return;
  }
  CutSender(a, dest, connection, layout, layout_text, encoded, encoding, ctx).send_all();
}

CommandRegistrar reg(70, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<CutArgs>();
  auto* cmd = app.add_subcommand("cut", "Cut a layout on a plotter (Silhouette GPGL over USB, HPGL) or write the job");
  cmd->add_option("LAYOUT", a->layout, "Layout file written by `foldkit layout` (docs/layout-format.md)");
  cmd->add_option("--device", a->device,
                  "Where the job goes: usb (the first plotter found), usb:MODEL, mock[:OPTIONS] (in-process fake "
                  "Cameo 3), file:PATH (a job file, or /dev/usb/lp0), tty:PATH (/dev/ttyUSB0)")
      ->capture_default_str();
  cmd->add_option("--protocol", a->protocol,
                  "gpgl or hpgl (default: from the job file's extension .gpgl/.hpgl/.plt, else gpgl)")
      ->check(CLI::IsMember({"gpgl", "hpgl"}));
  cmd->add_option("--model", a->model, "Silhouette model the GPGL is for (default: what USB finds, else cameo3)");
  cmd->add_option("--page", a->page, "Page number (from 1) or all")->capture_default_str();
  cmd->add_option("--material", a->material, "Material preset from templates/materials")->capture_default_str();
  cmd->add_option("--templates", a->templates,
                  "Templates folder (default: $FOLDKIT_TEMPLATES, installed, source tree)");
  cmd->add_flag("--dry-run", a->dry_run, "Plan and encode, print the summary, send nothing");
  cmd->add_option("-o,--output", a->output, "Write the job to this file instead of sending (-pN added per page)");
  cmd->add_option("--preview", a->preview,
                  "With --device mock: draw what it cut, per tool (.svg or .png; -pN per page)");
  cmd->add_flag("--resume", a->resume, "Carry on an interrupted run from where the plotter stopped");
  cmd->add_option("--resume-file", a->resume_file, "Progress file (default: LAYOUT.cut-resume.json)");
  cmd->add_option("--wait-media", a->wait_media_s, "Seconds to wait for a sheet when the plotter has none (0: stop)")
      ->capture_default_str();
  cmd->add_option("--pause-timeout", a->pause_timeout_s, "Seconds to wait while the plotter is paused")
      ->capture_default_str();
  cmd->add_option("--busy-timeout", a->busy_timeout_s,
                  "Seconds the plotter may stay busy (moving) before a chunk; dense slow jobs need long")
      ->capture_default_str();
  cmd->add_option("--tool1", a->tool1,
                  "What holder 1 holds: autoblade, ratchet, scoring-tool or pen (default: the material's)");
  cmd->add_option("--tool2", a->tool2, "What holder 2 holds (default: the material's, scoring-tool)");
  cmd->add_option("--mat", a->mat,
                  "GPGL mat code TG: 0 none, 1 12x12, 2 12x24, 3 Portrait 8x12, 8 15x15, 9 24x24 "
                  "(default: the model's standard mat, or its long mat for long sheets)")
      ->check(CLI::IsMember(std::vector<int>{0, 1, 2, 3, 8, 9}));
  cmd->add_flag("--hpgl-swap-xy", a->hpgl_swap_xy,
                "HPGL: send x along the feed (cutters that take the sheet sideways)");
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
