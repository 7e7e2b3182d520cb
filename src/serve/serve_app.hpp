// `foldkit serve`: the HTTP side (cpp-httplib) of the local web app. Serves the page's static
// files from one folder and the JSON API of docs/serve.md over a JobStore. The library part of
// the command: it never prints, and the CLI (cmd_serve.cpp) only starts and stops it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "serve/job_store.hpp"

namespace foldkit::serve {

struct ServeOptions {
  std::string host = "127.0.0.1";  // only this machine unless told otherwise
  int port = 8080;                 // 0: any free port (tests)
  std::string web_dir;             // the page: index.html, app.js, node_modules/three, ...
  std::size_t max_upload_bytes = std::size_t(64) << 20;
  int http_threads = 24;  // connections served at once (event streams hold one each)
  StoreOptions store;
};

class ServeApp {
 public:
  explicit ServeApp(ServeOptions options);  // creates the data folder and starts the job workers
  ~ServeApp();                              // stop()
  ServeApp(const ServeApp&) = delete;
  ServeApp& operator=(const ServeApp&) = delete;

  // Binds host:port and returns the port (the chosen one when port is 0). Throws OutputError
  // when the address cannot be bound.
  int bind();
  // Serves until stop() (blocking). bind() first.
  void run();
  // Stops taking connections, cancels running jobs and waits for every thread. Idempotent;
  // safe from another thread than run()'s.
  void stop();

  JobStore& store();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace foldkit::serve
