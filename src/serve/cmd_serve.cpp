// foldkit serve [--host 127.0.0.1] [--port 8080] [--data DIR] [--jobs N]: the local web app
// (docs/serve.md). Prints the URL, serves until Ctrl-C, then cancels running jobs and stops.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

#include "cli/command_registry.hpp"
#include "foldkit/error.hpp"
#include "cli/templates_root.hpp"
#include "serve/serve_app.hpp"

namespace foldkit::cli {
namespace {

struct ServeArgs {
  std::string host = "127.0.0.1", data, web;
  int port = 8080, jobs = 1, max_queued = 16, http_threads = 24;
  double job_time_limit = 300, max_upload_mb = 64, max_age_hours = 24 * 7;
};

std::string default_web_dir() {
  if (const char* env = std::getenv("FOLDKIT_WEB")) return env;
  const std::string source_web = std::string(FOLDKIT_SOURCE_DIR) + "/web";
#ifdef FOLDKIT_INSTALL_WEB
  // An installed binary whose source tree is gone serves the page `cmake --install` put in place.
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(fs::path(source_web) / "index.html") &&
      fs::is_regular_file(fs::path(FOLDKIT_INSTALL_WEB) / "index.html"))
    return FOLDKIT_INSTALL_WEB;
#endif
  return source_web;
}

CommandRegistrar reg(200, [](CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<ServeArgs>();
  auto* cmd = app.add_subcommand("serve", "The local web app: open a model, see it in 3D, get its net, sheets and kit");
  cmd->add_option("--host", a->host, "Address to listen on (127.0.0.1: only this computer)")->capture_default_str();
  cmd->add_option("--port", a->port, "Port (0: any free port, printed)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--data", a->data,
                  "Folder for uploads and jobs, kept across restarts (default: a temporary folder removed on exit)");
  cmd->add_option("--jobs", a->jobs, "Jobs run at once")->check(CLI::Range(1, 64))->capture_default_str();
  cmd->add_option("--max-queue", a->max_queued, "Jobs that may wait; more are refused with 429")
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  cmd->add_option("--job-time-limit", a->job_time_limit,
                  "Seconds a job may run (also the largest time_limit a job may ask)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-upload-mb", a->max_upload_mb, "Largest model upload, MiB")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--max-age-hours", a->max_age_hours, "Jobs and uploads older than this are deleted")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--http-threads", a->http_threads, "Connections served at once")
      ->check(CLI::Range(2, 256))
      ->capture_default_str();
  cmd->add_option("--web", a->web, "Folder of the page (default: the source tree's web/, or $FOLDKIT_WEB)");
  cmd->callback([a, &ctx]() {
    namespace fs = std::filesystem;
    serve::ServeOptions o;
    o.host = a->host;
    o.port = a->port;
    o.web_dir = a->web.empty() ? default_web_dir() : a->web;
    o.max_upload_bytes = static_cast<std::size_t>(a->max_upload_mb * 1024 * 1024);
    o.http_threads = a->http_threads;
    const bool temporary = a->data.empty();
    o.store.data_dir =
        temporary ? (fs::temp_directory_path() / ("foldkit-serve-" + std::to_string(getpid()))).string() : a->data;
    o.store.templates_dir = templates_root();
    o.store.workers = a->jobs;
    o.store.max_queued = a->max_queued;
    o.store.job_time_limit_seconds = a->job_time_limit;
    o.store.max_age_hours = a->max_age_hours;
    if (!fs::is_regular_file(fs::path(o.web_dir) / "index.html"))
      throw UsageError("--web " + o.web_dir + ": no index.html there");
    if (!fs::is_directory(fs::path(o.web_dir) / "node_modules" / "three"))
      std::fprintf(stderr,
                   "foldkit serve: %s/node_modules/three is missing, so the 3D view will not load; "
                   "run `npm ci --prefix %s` (scripts/install-deps.sh does)\n",
                   o.web_dir.c_str(), o.web_dir.c_str());
    {
      serve::ServeApp server(o);
      const int port = server.bind();
      std::printf("foldkit serve: http://%s:%d/ (data in %s; Ctrl-C stops)\n", a->host.c_str(), port,
                  o.store.data_dir.c_str());
      std::fflush(stdout);
      std::thread http([&] { server.run(); });
      while (!ctx.cancel->requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
      server.stop();
      http.join();
    }
    if (temporary) {
      std::error_code ec;
      fs::remove_all(o.store.data_dir, ec);
    }
    std::fprintf(stderr, "foldkit serve: stopped\n");
  });
});

}  // namespace
}  // namespace foldkit::cli
