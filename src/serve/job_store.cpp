#include "serve/job_store.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <random>

#include <cairo-svg.h>
#include <cairo.h>

#include "foldkit/error.hpp"
#include "foldkit/render/draw_storyboard.hpp"
#include "foldkit/fold/export_net.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/kit/make_kit.hpp"
#include "foldkit/layout/paper_size.hpp"
#include "foldkit/plotter/material.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "serve/model_info.hpp"
#include "serve/send_to_plotter.hpp"
#include "serve/zip_folder.hpp"

namespace fs = std::filesystem;

namespace foldkit::serve {

const char* to_string(JobState s) {
  switch (s) {
    case JobState::Queued: return "queued";
    case JobState::Running: return "running";
    case JobState::Done: return "done";
    case JobState::Failed: return "failed";
    case JobState::Cancelled: return "cancelled";
  }
  return "failed";
}

namespace {

JobState state_from_string(const std::string& s) {
  for (JobState st : {JobState::Queued, JobState::Running, JobState::Done, JobState::Failed, JobState::Cancelled})
    if (s == to_string(st)) return st;
  return JobState::Failed;
}

bool finished(JobState s) { return s == JobState::Done || s == JobState::Failed || s == JobState::Cancelled; }

double unix_now() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

// The model readers foldkit has, by extension (the upload keeps it so load_mesh picks the reader).
const std::vector<std::string> kModelExtensions = {"obj", "off", "ply", "stl", "gltf", "glb"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A kit model name (letters, digits, '-', '_'; used in the job's file names) from a file name.
std::string name_from_file(const std::string& file) {
  std::string stem = fs::path(file).stem().string(), out;
  for (char c : stem) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
    out += ok ? c : '-';
    if (out.size() >= 40) break;
  }
  return out.empty() ? "model" : out;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  if (from.empty()) return;
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

template <class T>
T number(const nlohmann::json& request, const char* key, T fallback, T low, T high) {
  if (!request.contains(key) || request[key].is_null()) return fallback;
  if (!request[key].is_number()) throw UsageError(std::string("\"") + key + "\" must be a number");
  const double v = request[key].get<double>();
  if (!(v >= static_cast<double>(low) && v <= static_cast<double>(high)))
    throw UsageError(std::string("\"") + key + "\" must be between " + std::to_string(low) + " and " +
                     std::to_string(high));
  return static_cast<T>(v);
}

std::string text(const nlohmann::json& request, const char* key, const std::string& fallback) {
  if (!request.contains(key) || request[key].is_null()) return fallback;
  if (!request[key].is_string()) throw UsageError(std::string("\"") + key + "\" must be a string");
  return request[key].get<std::string>();
}

// The folding storyboard (the kit's storyboard page) as an SVG of its own, for the page.
std::string storyboard_svg(const Net& net, const std::string& title, FoldPath path) {
  std::string out;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &out, kA4WidthPt, kA4HeightPt);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  StoryboardOptions so;
  so.path = path;
  draw_storyboard(cr, net, title,
                  path == FoldPath::Uniform
                      ? "Every crease turns at once, all at the same speed, from flat (t = 0) to folded (t = 1)."
                      : "Every crease turns at once, in proportion, from flat (t = 0) to folded (t = 1).",
                  so);
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  const bool ok = cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(surface);
  if (!ok) throw OutputError(title, "the storyboard could not be drawn");
  return out;
}

// ---- submit's steps: the request normalised, every option filled in ----------------------------

// The options every job kind has (kind, paper, material, device, limits, texts), checked.
// Defaults: the library's (KitOptions, KitSpec), not restated here.
nlohmann::json common_request(const nlohmann::json& in, const StoreOptions& options) {
  nlohmann::json r;
  r["kind"] = text(in, "kind", "net");
  if (r["kind"] != "net" && r["kind"] != "kit" && r["kind"] != "cut")
    throw UsageError("\"kind\" must be \"net\", \"kit\" or \"cut\"");
  r["paper"] = text(in, "paper", "A4");
  paper_from_spec(r["paper"], (fs::path(options.templates_dir) / "paper").string());  // throws UsageError
  r["material"] = text(in, "material", "card-160gsm");
  const std::string material = r["material"];
  if (material.empty() || !std::all_of(material.begin(), material.end(),
                                       [](unsigned char c) { return std::isalnum(c) || c == '-' || c == '_'; }))
    throw UsageError("\"material\" must be a name from templates/materials");
  plotter::load_material(options.templates_dir, material);  // throws InputError for an unknown one
  const KitOptions kit_defaults;
  r["device"] = text(in, "device", kit_defaults.device);
  if (!plotter::find_silhouette_model(r["device"]))
    throw UsageError("\"device\" " + r["device"].get<std::string>() + " is not a known Silhouette model");
  r["path"] = text(in, "path", to_string(kit_defaults.path));
  if (r["path"] != "linear" && r["path"] != "uniform") throw UsageError("\"path\" must be linear or uniform");
  r["seed"] = number<std::uint64_t>(in, "seed", kit_defaults.seed, 0, 1ull << 53);
  r["time_limit"] = number<double>(in, "time_limit", options.job_time_limit_seconds, 1, options.job_time_limit_seconds);
  r["max_nets"] = number<std::int64_t>(in, "max_nets", kit_defaults.stop.budget, 1, 1000000);
  r["max_pieces"] = number<int>(in, "max_pieces", kit_defaults.max_pieces, 1, 50);
  r["copies"] = number<int>(in, "copies", KitSpec{}.copies, 1, 100);
  r["title"] = text(in, "title", "");
  r["audience"] = text(in, "audience", "");
  r["description"] = text(in, "description", "");
  return r;
}

// One model of a net or kit job: its own options over the job's (`in`), over KitModel's.
nlohmann::json model_entry(const nlohmann::json& in, const nlohmann::json& m, const JobStore& store) {
  if (!m.is_object()) throw UsageError("each model must be an object with a \"model\" id");
  nlohmann::json e;
  e["model"] = text(m, "model", "");
  store.model_path(e["model"]);  // throws NotFound
  const KitModel defaults;
  e["faces"] = number<int>(m, "faces", number<int>(in, "faces", defaults.faces, 4, 5000), 4, 5000);
  e["height_mm"] =
      number<double>(m, "height_mm", number<double>(in, "height_mm", defaults.height_mm, 5, 3000), 5, 3000);
  e["copies"] = number<int>(m, "copies", defaults.copies, 1, 100);
  e["part"] = text(m, "part", text(in, "part", defaults.part));
  e["repair"] = text(m, "repair", text(in, "repair", defaults.repair));
  if (e["repair"] != "auto" && e["repair"] != "wrap" && e["repair"] != "none")
    throw UsageError("\"repair\" must be auto, wrap or none");
  return e;
}

// A kit job's "models": a list of 1 to 24 model entries.
nlohmann::json kit_models(const nlohmann::json& in, const JobStore& store) {
  if (!in.contains("models") || !in["models"].is_array() || in["models"].empty())
    throw UsageError("a kit job needs \"models\": a list of {\"model\": id, ...}");
  if (in["models"].size() > 24) throw UsageError("a kit takes at most 24 models");
  nlohmann::json models = nlohmann::json::array();
  for (const auto& m : in["models"]) models.push_back(model_entry(in, m, store));
  return models;
}

// A cut job's layout file: the one asked for, else the source job's first; it must be one of
// the finished source job's files.
std::string cut_layout(const nlohmann::json& in, const std::string& source_id, JobState source_state,
                       const std::vector<std::string>& source_files) {
  if (source_state != JobState::Done)
    throw UsageError("job " + source_id + " has no sheets yet (it is " + to_string(source_state) + ")");
  std::string layout = text(in, "layout", "");
  for (const std::string& f : source_files)
    if (layout.empty() && f.size() > 12 && f.ends_with(".layout.json")) layout = f;
  if (std::find(source_files.begin(), source_files.end(), layout) == source_files.end() ||
      !layout.ends_with(".layout.json"))
    throw UsageError("job " + source_id + " has no layout file " + layout);
  return layout;
}

// ---- run's steps: a net or kit job is a make_kit run ---------------------------------------------

// A kit model's name: the upload's (name.txt beside the model), made unique among `names`.
std::string unique_model_name(const std::string& mesh_path, std::vector<std::string>& names) {
  std::string base = "model";
  std::ifstream name_file(fs::path(mesh_path).parent_path() / "name.txt");
  std::getline(name_file, base);
  if (base.empty()) base = "model";
  std::string name = base;
  for (int n = 2; std::find(names.begin(), names.end(), name) != names.end(); ++n)
    name = base + "-" + std::to_string(n);
  names.push_back(name);
  return name;
}

// The kit the request describes (its job.json standing in for the kit file).
KitSpec kit_for_request(const nlohmann::json& r, const std::string& job_dir, const JobStore& store) {
  KitSpec kit;
  kit.paper = r["paper"];
  kit.material = r["material"];
  kit.copies = r["copies"];
  kit.audience = r["audience"];
  kit.description = r["description"];
  std::vector<std::string> names;
  for (const auto& m : r["models"]) {
    KitModel km;
    km.mesh_path = store.model_path(m["model"]);
    km.name = unique_model_name(km.mesh_path, names);
    km.mesh = fs::path(km.mesh_path).filename().string();
    km.faces = m["faces"];
    km.height_mm = m["height_mm"];
    km.copies = m["copies"];
    km.part = m["part"];
    km.repair = m["repair"];
    kit.models.push_back(km);
  }
  kit.title = r["title"].get<std::string>().empty() ? kit.models.front().name : r["title"].get<std::string>();
  kit.path = (fs::path(job_dir) / "job.json").string();
  return kit;
}

// make_kit's options for the request: one thread per job (the workers are the parallelism).
KitOptions kit_options_for_request(const nlohmann::json& r, const std::string& job_dir, const StoreOptions& options,
                                   double time_limit, CancelToken* cancel) {
  KitOptions ko;
  ko.output_dir = job_dir;
  ko.templates_dir = options.templates_dir;
  ko.paper_templates_dir = (fs::path(options.templates_dir) / "paper").string();
  ko.device = r["device"];
  ko.seed = r["seed"];
  ko.jobs = 1;
  ko.stop.budget = r["max_nets"];
  ko.stop.seconds = time_limit;
  ko.max_pieces = r["max_pieces"];
  ko.path = fold_path_from_string(r["path"]);
  ko.stop.cancel = cancel;
  return ko;
}

// The folding animation and the crease pattern, for the page's slider and the downloads.
void write_viewer_files(const KitResult& result, const std::string& job_dir, FoldPath path) {
  for (const KitModelResult& m : result.models) {
    if (!m.net) continue;
    AnimationOptions animation;
    animation.path = path;
    write_file_atomic((fs::path(job_dir) / (m.name + ".gltf")).string(), net_to_gltf_animation(*m.net, animation));
    write_file_atomic((fs::path(job_dir) / (m.name + ".fold")).string(), net_to_fold(*m.net));
    if (m.valid_net)
      write_file_atomic((fs::path(job_dir) / (m.name + "-storyboard.svg")).string(),
                        storyboard_svg(*m.net, "How " + m.name + " folds", path));
  }
}

// How a job ended, as finish() records it.
struct JobEnd {
  JobState state = JobState::Done;
  std::string error, message = "done";
  nlohmann::json models = nlohmann::json::array(), verdict = nlohmann::json::object();
};

// A finished kit: the report's models and the first one's verdicts; failed when no model could
// be made, done with a note when some could not.
void read_kit_outcome(const KitResult& result, const std::string& job_dir, JobEnd& end) {
  const nlohmann::json report = nlohmann::json::parse(read_file((fs::path(job_dir) / "report.json").string()));
  end.models = report.value("models", nlohmann::json::array());
  if (!end.models.empty() && end.models[0].contains("verdicts")) end.verdict = end.models[0]["verdicts"];
  int failed = 0;
  for (const KitModelResult& m : result.models)
    if (!m.error.empty()) {
      ++failed;
      if (end.error.empty()) end.error = m.error;
    }
  if (failed == static_cast<int>(result.models.size())) end.state = JobState::Failed;
  else if (failed > 0) end.message = "done; " + std::to_string(failed) + " model(s) could not be made: " + end.error;
}

// Replace the server's folder in messages: clients only ever see the job's own file names.
void hide_server_paths(JobEnd& end, const std::string& job_dir, const std::vector<KitModel>& models) {
  replace_all(end.error, job_dir + "/", "");
  replace_all(end.message, job_dir + "/", "");
  for (const auto& m : models) {
    replace_all(end.error, m.mesh_path, m.name);
    replace_all(end.message, m.mesh_path, m.name);
  }
}

}  // namespace

std::string new_id() {
  static std::mutex m;
  static std::mt19937_64 rng{std::random_device{}()};
  std::lock_guard<std::mutex> lock(m);
  static const char* hex = "0123456789abcdef";
  std::uint64_t v = rng();
  std::string id(16, '0');
  for (int i = 0; i < 16; ++i, v >>= 4) id[i] = hex[v & 15];
  return id;
}

bool is_valid_id(const std::string& id) {
  return id.size() == 16 &&
         std::all_of(id.begin(), id.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

struct JobStore::Job {
  std::string id, kind, dir;
  nlohmann::json request;  // normalised: every option filled in
  JobState state = JobState::Queued;
  double progress = 0;
  std::string stage, message, error;
  nlohmann::json verdict = nlohmann::json::object();
  nlohmann::json models = nlohmann::json::array();
  std::vector<std::string> files;
  double created = 0, started = 0, finished_at = 0;
  long version = 0;
  CancelToken cancel;
};

JobStore::JobStore(StoreOptions options) : options_(std::move(options)) {
  if (options_.workers < 1) throw UsageError("--jobs must be at least 1");
  std::error_code ec;
  fs::create_directories(fs::path(options_.data_dir) / "models", ec);
  fs::create_directories(fs::path(options_.data_dir) / "jobs", ec);
  if (!fs::is_directory(fs::path(options_.data_dir) / "jobs"))
    throw OutputError(options_.data_dir, "cannot create the data folder");
  load_kept_jobs();
  clean_old();
  for (int i = 0; i < options_.workers; ++i) threads_.emplace_back([this] { worker_loop(); });
}

JobStore::~JobStore() { shutdown(); }

void JobStore::shutdown() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ && threads_.empty()) return;
    stopping_ = true;
    for (auto& [id, job] : jobs_) {
      if (job->state == JobState::Running) job->cancel.request();
      if (job->state == JobState::Queued) {
        job->state = JobState::Cancelled;
        job->message = "the server stopped before this job started";
        job->finished_at = unix_now();
        ++job->version;
        persist(*job);
      }
    }
    queue_.clear();
  }
  work_.notify_all();
  changed_.notify_all();
  for (auto& t : threads_) t.join();
  threads_.clear();
}

nlohmann::json JobStore::add_model(const std::string& name, const std::string& bytes) {
  const std::string ext = lower(fs::path(name).extension().string());
  const std::string bare = ext.empty() ? "" : ext.substr(1);
  const bool zip = bare == "zip";
  if (!zip && std::find(kModelExtensions.begin(), kModelExtensions.end(), bare) == kModelExtensions.end())
    throw UsageError(
        name + ": not a model file foldkit reads (OBJ, OFF, PLY, STL, glTF, GLB, or a .zip of a .gltf with its files)");
  const std::string id = new_id();
  const fs::path dir = fs::path(options_.data_dir) / "models" / id;
  fs::create_directories(dir);
  std::string path = (dir / ("model." + bare)).string();
  std::string display = fs::path(name).filename().string();
  std::string model_name = name_from_file(name);
  try {
    if (zip) {
      // A .gltf with its .bin and textures: unpacked under files/ with the zip's own relative
      // names (checked: none leaves the folder), and the model is its first glTF/GLB (or other
      // model file) entry.
      const std::vector<std::string> entries = extract_zip(bytes, (dir / "files").string());
      std::string chosen;
      for (const char* wanted : {"gltf", "glb", "obj", "off", "ply", "stl"})
        for (const std::string& e : entries)
          if (chosen.empty() && lower(fs::path(e).extension().string()) == std::string(".") + wanted) chosen = e;
      if (chosen.empty())
        throw InputError(display, "the zip holds no model file (.gltf, .glb, .obj, .off, .ply, .stl)");
      path = (dir / "files" / chosen).string();
      write_file_atomic((dir / "entry.txt").string(), chosen);
      display += "/" + chosen;
      model_name = name_from_file(chosen);
    } else {
      write_file_atomic(path, bytes);
    }
  } catch (const std::exception&) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    throw;
  }
  write_file_atomic((dir / "name.txt").string(), model_name);
  try {
    nlohmann::json info = model_info_json(path, display);
    write_file_atomic((dir / "info.json").string(), info.dump());
    return {{"id", id}, {"name", model_name}, {"info", info}};
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(dir, ec);
    std::string message = e.what();  // the CLI's message, naming the client's file, not ours
    replace_all(message, path, display);
    replace_all(message, (dir / "files").string() + "/", fs::path(name).filename().string() + "/");
    throw InputError("", message);
  }
}

std::string JobStore::model_path(const std::string& id) const {
  if (!is_valid_id(id)) throw NotFound("no model " + id);
  const fs::path dir = fs::path(options_.data_dir) / "models" / id;
  for (const std::string& ext : kModelExtensions) {
    const fs::path p = dir / ("model." + ext);
    if (fs::is_regular_file(p)) return p.string();
  }
  // An unpacked zip: entry.txt names the model inside files/ (checked when it was unpacked).
  std::ifstream entry(dir / "entry.txt");
  std::string chosen;
  if (std::getline(entry, chosen) && !chosen.empty() && fs::is_regular_file(dir / "files" / chosen))
    return (dir / "files" / chosen).string();
  throw NotFound("no model " + id + " (it may have been cleaned up; upload it again)");
}

std::string JobStore::submit(const nlohmann::json& in) {
  if (!in.is_object()) throw UsageError("the job must be a JSON object");
  nlohmann::json r = common_request(in, options_);
  r["models"] = nlohmann::json::array();
  if (r["kind"] == "cut") {
    // One page of a finished job's layout, to a plotter (the page's "send to plotter" panel).
    r["job"] = text(in, "job", "");
    r["page"] = number<int>(in, "page", 1, 1, 10000);
    r["plotter"] = text(in, "plotter", "mock");
    if (r["plotter"] != "mock" && r["plotter"] != "usb") throw UsageError("\"plotter\" must be mock or usb");
    std::lock_guard<std::mutex> lock(mutex_);
    const auto source = find(r["job"]);
    r["layout"] = cut_layout(in, source->id, source->state, source->files);
  } else if (r["kind"] == "net") {
    r["models"].push_back(model_entry(in, in, *this));
  } else {
    r["models"] = kit_models(in, *this);
  }

  auto job = std::make_shared<Job>();
  job->id = new_id();
  job->kind = r["kind"];
  job->request = r;
  job->created = unix_now();
  job->dir = (fs::path(options_.data_dir) / "jobs" / job->id).string();
  job->message = "waiting for a worker";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) throw QueueFull("the server is stopping");
    if (static_cast<int>(queue_.size()) >= options_.max_queued)
      throw QueueFull(std::to_string(queue_.size()) + " jobs are already waiting; try again when one has finished");
    fs::create_directories(job->dir);
    jobs_[job->id] = job;
    queue_.push_back(job);
    persist(*job);
  }
  work_.notify_one();
  return job->id;
}

std::shared_ptr<JobStore::Job> JobStore::find(const std::string& id) const {
  auto it = is_valid_id(id) ? jobs_.find(id) : jobs_.end();
  if (it == jobs_.end()) throw NotFound("no job " + id);
  return it->second;
}

nlohmann::json JobStore::status_locked(const Job& job) const {
  return {{"id", job.id},
          {"kind", job.kind},
          {"state", to_string(job.state)},
          {"progress", job.progress},
          {"stage", job.stage},
          {"message", job.message},
          {"error", job.error},
          {"verdict", job.verdict},
          {"models", job.models},
          {"files", job.files},
          {"created", job.created},
          {"started", job.started},
          {"finished", job.finished_at},
          {"version", job.version},
          {"request", job.request}};
}

nlohmann::json JobStore::status(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_locked(*find(id));
}

void JobStore::cancel(const std::string& id) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto job = find(id);
    if (job->state == JobState::Running) {
      job->cancel.request();
      job->message = "cancelling";
      ++job->version;
    } else if (job->state == JobState::Queued) {
      queue_.erase(std::remove(queue_.begin(), queue_.end(), job), queue_.end());
      job->state = JobState::Cancelled;
      job->message = "cancelled before it started";
      job->finished_at = unix_now();
      ++job->version;
      persist(*job);
    }
  }
  changed_.notify_all();
}

std::optional<std::string> JobStore::file_path(const std::string& id, const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto job = find(id);
  if (std::find(job->files.begin(), job->files.end(), name) == job->files.end()) return std::nullopt;
  return (fs::path(job->dir) / name).string();
}

long JobStore::wait_for_change(const std::string& id, long version, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(mutex_);
  auto job = find(id);
  changed_.wait_for(lock, timeout, [&] { return job->version != version || stopping_; });
  return job->version;
}

void JobStore::worker_loop() {
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      work_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      job = queue_.front();
      queue_.pop_front();
      job->state = JobState::Running;
      job->started = unix_now();
      job->message = "starting";
      ++job->version;
    }
    changed_.notify_all();
    run(*job);
    changed_.notify_all();
    clean_old();
  }
}

void JobStore::run(Job& job) {
  if (job.kind == "cut") return run_cut(job);
  const nlohmann::json& r = job.request;
  const double time_limit = r["time_limit"];
  // The search stops itself at the time limit and keeps its best net; the token's deadline is
  // the hard stop for everything else (a layout or a check that would run on).
  job.cancel.set_deadline(std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(time_limit * 1.5 + 5)));
  const KitSpec kit = kit_for_request(r, job.dir, *this);
  std::vector<double> fractions(kit.models.size(), 0.0);
  KitOptions ko = kit_options_for_request(r, job.dir, options_, time_limit, &job.cancel);
  ko.progress = [&](const KitProgress& e) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (e.model >= 0 && e.model < static_cast<int>(fractions.size())) fractions[e.model] = e.fraction;
      double sum = 0;
      for (double f : fractions) sum += f;
      job.progress = std::clamp(0.98 * sum / fractions.size(), 0.0, 0.98);
      job.stage = e.stage;
      job.message = (kit.models.size() > 1 ? e.name + ": " : std::string()) + e.stage +
                    (e.message.empty() ? "" : " - " + e.message);
      ++job.version;
    }
    changed_.notify_all();
  };

  JobEnd end;
  try {
    const KitResult result = make_kit(kit, ko);
    write_viewer_files(result, job.dir, ko.path);
    read_kit_outcome(result, job.dir, end);
  } catch (const std::exception& e) {
    end.state = JobState::Failed;
    end.error = e.what();
  }
  if (job.cancel.requested()) {
    end.state = JobState::Cancelled;
    end.message = "cancelled";
  } else if (job.cancel.cancelled()) {
    end.state = JobState::Failed;
    end.error = "ran out of time (the job time limit is " + std::to_string(static_cast<int>(time_limit)) + " s)";
  }
  if (end.state == JobState::Failed) end.message = end.error;
  hide_server_paths(end, job.dir, kit.models);
  finish(job, end.state, end.message, end.error, end.models, end.verdict);
}

void JobStore::run_cut(Job& job) {
  const nlohmann::json& r = job.request;
  const double time_limit = r["time_limit"];
  job.cancel.set_deadline(
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(time_limit)));
  std::string layout_path;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    layout_path = (fs::path(find(r["job"])->dir) / r["layout"].get<std::string>()).string();
  }
  JobState state = JobState::Done;
  std::string message, error;
  const int page = r["page"];
  try {
    const plotter::Material material = plotter::load_material(options_.templates_dir, r["material"]);
    const ProgressCallback progress = [&](const ProgressEvent& e) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (e.fraction >= 0) job.progress = std::clamp(e.fraction, 0.0, 0.99);
        job.stage = e.stage;
        job.message = e.stage + (e.message.empty() ? "" : " - " + e.message);
        ++job.version;
      }
      changed_.notify_all();
    };
    Stop stop;
    stop.cancel = &job.cancel;
    const CutOutcome outcome =
        send_page_to_plotter(read_file(layout_path), page - 1, r["plotter"], material, progress, stop);
    message = "page " + std::to_string(page) + " cut on the " + outcome.device + ": " +
              std::to_string(outcome.bytes_sent) + " bytes in " + std::to_string(outcome.chunks) + " chunks";
  } catch (const std::exception& e) {
    state = JobState::Failed;
    error = e.what();
  }
  if (job.cancel.requested()) {
    state = JobState::Cancelled;
    message = "cancelled (the plotter's tool was lifted and parked)";
  } else if (state == JobState::Failed) {
    message = error;
  }
  finish(job, state, message, error, nlohmann::json::array(), nlohmann::json::object());
}

void JobStore::finish(Job& job, JobState state, const std::string& message, const std::string& error,
                      const nlohmann::json& models, const nlohmann::json& verdict) {
  std::vector<std::string> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(job.dir, ec))
    if (entry.is_regular_file() && entry.path().filename() != "job.json" &&
        entry.path().filename().string().find(".tmp") == std::string::npos)
      files.push_back(entry.path().filename().string());
  std::sort(files.begin(), files.end());
  // A kit's whole folder in one download, for the kit tab.
  if (job.kind == "kit" && state == JobState::Done) {
    std::vector<std::string> paths;
    for (const std::string& f : files) paths.push_back((fs::path(job.dir) / f).string());
    try {
      write_zip((fs::path(job.dir) / "kit.zip").string(), paths);
      files.push_back("kit.zip");
    } catch (const std::exception&) {
      // The files are still offered one by one.
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job.state = state;
    job.error = state == JobState::Done ? "" : error;
    job.message = message;
    job.models = models;
    job.verdict = verdict;
    job.files = files;
    job.progress = 1;
    job.stage = to_string(state);
    job.finished_at = unix_now();
    ++job.version;
    persist(job);
  }
}

void JobStore::persist(const Job& job) const {
  try {
    write_file_atomic((fs::path(job.dir) / "job.json").string(), status_locked(job).dump(1));
  } catch (const std::exception&) {
    // A full disk must not stop the server; the job is still answered from memory.
  }
}

void JobStore::load_kept_jobs() {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(options_.data_dir) / "jobs", ec)) {
    const std::string id = entry.path().filename().string();
    if (!is_valid_id(id)) continue;
    try {
      const nlohmann::json j = nlohmann::json::parse(read_file((entry.path() / "job.json").string()));
      auto job = std::make_shared<Job>();
      job->id = id;
      job->dir = entry.path().string();
      job->kind = j.value("kind", "net");
      job->request = j.value("request", nlohmann::json::object());
      job->state = state_from_string(j.value("state", "failed"));
      job->progress = j.value("progress", 0.0);
      job->stage = j.value("stage", "");
      job->message = j.value("message", "");
      job->error = j.value("error", "");
      job->verdict = j.value("verdict", nlohmann::json::object());
      job->models = j.value("models", nlohmann::json::array());
      job->files = j.value("files", std::vector<std::string>{});
      job->created = j.value("created", 0.0);
      job->started = j.value("started", 0.0);
      job->finished_at = j.value("finished", 0.0);
      if (!finished(job->state)) {
        job->state = JobState::Failed;
        job->error = job->message = "the server stopped before this job finished";
        job->finished_at = unix_now();
        persist(*job);
      }
      jobs_[id] = job;
    } catch (const std::exception&) {
      // An unreadable job folder (half-written at a crash) is left out, and cleaned with age.
    }
  }
}

void JobStore::clean_old() {
  const double cutoff = unix_now() - options_.max_age_hours * 3600;
  std::vector<std::string> dirs;
  std::vector<std::string> models_in_use;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = jobs_.begin(); it != jobs_.end();) {
      const Job& job = *it->second;
      if (!finished(job.state)) {
        for (const auto& m : job.request.value("models", nlohmann::json::array()))
          models_in_use.push_back(m.value("model", ""));
      }
      if (finished(job.state) && job.finished_at < cutoff) {
        dirs.push_back(job.dir);
        it = jobs_.erase(it);
      } else {
        ++it;
      }
    }
  }
  std::error_code ec;
  const auto file_cutoff =
      fs::file_time_type::clock::now() - std::chrono::duration_cast<fs::file_time_type::duration>(
                                             std::chrono::duration<double>(options_.max_age_hours * 3600));
  for (const auto& entry : fs::directory_iterator(fs::path(options_.data_dir) / "models", ec)) {
    const std::string id = entry.path().filename().string();
    if (!is_valid_id(id)) continue;
    if (std::find(models_in_use.begin(), models_in_use.end(), id) != models_in_use.end()) continue;
    std::error_code tec;
    const auto t = fs::last_write_time(entry.path() / "name.txt", tec);
    if (tec || t < file_cutoff) dirs.push_back(entry.path().string());
  }
  for (const auto& d : dirs) fs::remove_all(d, ec);
}

}  // namespace foldkit::serve
