#include "serve/serve_app.hpp"

#include <httplib.h>

#include <filesystem>
#include <functional>
#include <map>
#include <mutex>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "serve/model_info.hpp"
#include "serve/send_to_plotter.hpp"

namespace fs = std::filesystem;

namespace foldkit::serve {

namespace {

void send_json(httplib::Response& res, int status, const nlohmann::json& j) {
  res.status = status;
  res.set_content(j.dump(), "application/json");
}

void send_error(httplib::Response& res, int status, const std::string& message) {
  send_json(res, status, {{"error", message}});
}

// Every handler's exceptions become an HTTP status with the message in words.
void guarded(httplib::Response& res, const std::function<void()>& handler) {
  try {
    handler();
  } catch (const NotFound& e) {
    send_error(res, 404, e.what());
  } catch (const QueueFull& e) {
    res.set_header("Retry-After", "5");
    send_error(res, 429, e.what());
  } catch (const InputError& e) {
    send_error(res, 400, e.what());
  } catch (const UsageError& e) {
    send_error(res, 400, e.what());
  } catch (const nlohmann::json::exception& e) {
    send_error(res, 400, std::string("the request is not the JSON this call expects: ") + e.what());
  } catch (const OutputError& e) {
    send_error(res, 500, e.what());
  } catch (const std::exception& e) {
    send_error(res, 500, std::string("internal error: ") + e.what());
  }
}

std::string content_type_of(const std::string& name) {
  static const std::map<std::string, std::string> types = {{".pdf", "application/pdf"},
                                                           {".svg", "image/svg+xml"},
                                                           {".png", "image/png"},
                                                           {".json", "application/json"},
                                                           {".gltf", "model/gltf+json"},
                                                           {".fold", "application/json"},
                                                           {".gpgl", "text/plain; charset=utf-8"},
                                                           {".hpgl", "text/plain; charset=utf-8"},
                                                           {".zip", "application/zip"}};
  const auto it = types.find(fs::path(name).extension().string());
  return it == types.end() ? "application/octet-stream" : it->second;
}

bool is_write(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "DELETE" || method == "PATCH";
}

std::vector<std::string> template_names(const fs::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

struct ServeApp::Impl {
  ServeOptions options;
  JobStore store;
  httplib::Server http;
  std::mutex stop_mutex;
  bool stopped = false;

  explicit Impl(ServeOptions o) : options(std::move(o)), store(options.store) {}
  void routes();

 private:
  void guard_requests();
  void model_routes();
  void job_routes();
  void job_events_route();
};

// The routes in the order httplib matches them, then the web page's files.
void ServeApp::Impl::routes() {
  guard_requests();
  model_routes();
  job_routes();
  job_events_route();
  if (!options.web_dir.empty()) http.set_mount_point("/", options.web_dir);
}

// Worker threads, the upload limit, the refusal of cross-origin writes and the JSON body of
// every error httplib answers by itself.
void ServeApp::Impl::guard_requests() {
  const int threads = options.http_threads;
  http.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  http.set_payload_max_length(options.max_upload_bytes);

  // Cross-origin writes are refused: a page from another site must not upload or start jobs
  // on this machine. Browsers send Origin on such requests; same-origin ones match Host.
  http.set_pre_routing_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!is_write(req.method)) return httplib::Server::HandlerResponse::Unhandled;
    const std::string origin = req.get_header_value("Origin");
    const std::string site = req.get_header_value("Sec-Fetch-Site");
    const bool cross = (!origin.empty() && origin != "http://" + req.get_header_value("Host")) || site == "cross-site";
    if (!cross) return httplib::Server::HandlerResponse::Unhandled;
    send_error(res, 403, "cross-origin writes are refused (origin " + origin + ")");
    return httplib::Server::HandlerResponse::Handled;
  });
  const std::size_t limit = options.max_upload_bytes;
  http.set_error_handler(
      httplib::Server::HandlerWithResponse([limit](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
        std::string message = "HTTP status " + std::to_string(res.status);
        if (res.status == 413)
          message = "the upload is larger than the limit of " + std::to_string(limit >> 20) + " MiB";
        else if (res.status == 404) message = "nothing at " + req.path;
        send_error(res, res.status, message);
        return httplib::Server::HandlerResponse::Handled;
      }));
}

// Uploading a model and reading its information and mesh; the options and plotters a job can use.
void ServeApp::Impl::model_routes() {
  http.Post("/api/models", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const std::string name = req.get_param_value("name");
      if (name.empty()) throw UsageError("say the file's name: POST /api/models?name=FILE");
      send_json(res, 201, store.add_model(name, req.body));
    });
  });
  http.Get(R"(/api/models/([0-9a-f]{16}))", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const std::string path = store.model_path(req.matches[1]);
      send_json(res, 200, nlohmann::json::parse(read_file((fs::path(path).parent_path() / "info.json").string())));
    });
  });
  http.Get(R"(/api/models/([0-9a-f]{16})/mesh)", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] { send_json(res, 200, model_mesh_json(store.model_path(req.matches[1]))); });
  });
  http.Get("/api/options", [this](const httplib::Request&, httplib::Response& res) {
    guarded(res, [&] {
      const fs::path templates = options.store.templates_dir;
      std::vector<std::string> devices;
      for (const auto& m : plotter::silhouette_models()) devices.push_back(m.key);
      send_json(res, 200,
                {{"papers", template_names(templates / "paper")},
                 {"materials", template_names(templates / "materials")},
                 {"devices", devices},
                 {"paths", {"linear"}},
                 {"max_upload_bytes", options.max_upload_bytes},
                 {"job_time_limit", options.store.job_time_limit_seconds},
                 {"workers", options.store.workers},
                 {"max_queued", options.store.max_queued}});
    });
  });
  http.Get("/api/plotters", [](const httplib::Request&, httplib::Response& res) {
    guarded(res, [&] { send_json(res, 200, list_plotters()); });
  });
}

// Starting, following, cancelling a job and fetching its files.
void ServeApp::Impl::job_routes() {
  http.Post("/api/jobs", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const nlohmann::json request = nlohmann::json::parse(req.body);
      const std::string id = store.submit(request);
      res.set_header("Location", "/api/jobs/" + id);
      send_json(res, 202, {{"id", id}});
    });
  });
  http.Get(R"(/api/jobs/([0-9a-f]{16}))", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] { send_json(res, 200, store.status(req.matches[1])); });
  });
  http.Delete(R"(/api/jobs/([0-9a-f]{16}))", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      store.cancel(req.matches[1]);
      send_json(res, 200, store.status(req.matches[1]));
    });
  });
  // Only names the job lists are served, so no request can name another file.
  http.Get(R"(/api/jobs/([0-9a-f]{16})/files/([^/]+))", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const std::string name = req.matches[2];
      const auto path = store.file_path(req.matches[1], name);
      if (!path) throw NotFound("job " + std::string(req.matches[1]) + " has no file " + name);
      res.set_content(read_file(*path), content_type_of(name));
      if (req.has_param("download")) res.set_header("Content-Disposition", "attachment; filename=\"" + name + "\"");
    });
  });
}

void ServeApp::Impl::job_events_route() {
  // Server-sent events: the job's status each time it changes, until it has finished.
  http.Get(R"(/api/jobs/([0-9a-f]{16})/events)", [this](const httplib::Request& req, httplib::Response& res) {
    guarded(res, [&] {
      const std::string id = req.matches[1];
      store.status(id);  // 404 before the stream starts
      res.set_header("Cache-Control", "no-cache");
      auto version = std::make_shared<long>(-1);
      res.set_chunked_content_provider("text/event-stream", [this, id, version](std::size_t, httplib::DataSink& sink) {
        try {
          const long now = store.wait_for_change(id, *version, std::chrono::milliseconds(500));
          const nlohmann::json status = store.status(id);
          if (now != *version) {
            *version = now;
            const std::string event = "data: " + status.dump() + "\n\n";
            if (!sink.write(event.data(), event.size())) return false;
          } else {
            static const std::string keep_alive = ": waiting\n\n";
            if (!sink.write(keep_alive.data(), keep_alive.size())) return false;
          }
          const std::string state = status["state"];
          if (state == "done" || state == "failed" || state == "cancelled" || !http.is_running()) sink.done();
          return true;
        } catch (const std::exception&) {
          return false;
        }
      });
    });
  });
}

ServeApp::ServeApp(ServeOptions options) : impl_(std::make_unique<Impl>(std::move(options))) { impl_->routes(); }

ServeApp::~ServeApp() { stop(); }

int ServeApp::bind() {
  const auto& o = impl_->options;
  if (o.port == 0) {
    const int port = impl_->http.bind_to_any_port(o.host);
    if (port <= 0) throw OutputError(o.host, "cannot listen on any port");
    return port;
  }
  if (!impl_->http.bind_to_port(o.host, o.port))
    throw OutputError(o.host + ":" + std::to_string(o.port),
                      "cannot listen there (in use, or not this machine's address)");
  return o.port;
}

void ServeApp::run() { impl_->http.listen_after_bind(); }

void ServeApp::stop() {
  std::lock_guard<std::mutex> lock(impl_->stop_mutex);
  if (impl_->stopped) return;
  impl_->stopped = true;
  // Jobs first, so event streams see their jobs end and close; then the HTTP threads.
  impl_->store.shutdown();
  impl_->http.stop();
}

JobStore& ServeApp::store() { return impl_->store; }

}  // namespace foldkit::serve
