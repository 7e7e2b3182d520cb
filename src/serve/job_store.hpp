// The server's work: uploaded models and net/kit jobs, run by a fixed number of worker threads
// from a bounded queue. Each job is a kit run (make_kit: prepare -> unfold -> certify -> layout
// -> render -> plotter jobs), a single-model net job being a kit of one model, so the server
// reuses the exact chain of `foldkit kit` instead of keeping a copy of it.
//
// Everything lives under the data folder with names the server makes (models/<id>/model.<ext>,
// jobs/<id>/...); nothing a client sends becomes part of a path except through these ids,
// which are checked to be the server's own hex strings.
#pragma once

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "foldkit/progress.hpp"

namespace foldkit::serve {

struct StoreOptions {
  std::string data_dir;                 // models/ and jobs/ are made inside
  std::string templates_dir;            // templates root (paper/, materials/)
  int workers = 1;                      // jobs run at once
  int max_queued = 16;                  // jobs waiting beyond that are refused (QueueFull)
  double job_time_limit_seconds = 300;  // a job running longer fails ("ran out of time")
  double max_age_hours = 24 * 7;        // jobs and models older than this are deleted
};

// The queue is full: the HTTP layer answers 429.
class QueueFull : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Something the client asked for does not exist: 404.
class NotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class JobState { Queued, Running, Done, Failed, Cancelled };
const char* to_string(JobState s);

class JobStore {
 public:
  explicit JobStore(StoreOptions options);  // loads jobs kept in data_dir, starts the workers
  ~JobStore();                              // shutdown()
  JobStore(const JobStore&) = delete;
  JobStore& operator=(const JobStore&) = delete;

  // Stores an uploaded model under a new id. `name` is the client's file name: only its
  // extension is used (to pick the reader). Returns {"id", "info"}. Throws InputError (bad
  // model; nothing is kept) or UsageError (unknown extension).
  nlohmann::json add_model(const std::string& name, const std::string& bytes);
  std::string model_path(const std::string& id) const;  // throws NotFound

  // Validates the request (UsageError with a message in words), queues it and returns the id.
  // Throws QueueFull when max_queued jobs are already waiting.
  std::string submit(const nlohmann::json& request);

  nlohmann::json status(const std::string& id) const;  // throws NotFound
  void cancel(const std::string& id);                  // throws NotFound; no-op when finished
  // The path of job file `name`, only when `name` is one of the job's listed files.
  std::optional<std::string> file_path(const std::string& id, const std::string& name) const;
  // Blocks until the job's status changes past `version` or `timeout` passes; returns the
  // current version (status() has it as "version").
  long wait_for_change(const std::string& id, long version, std::chrono::milliseconds timeout) const;

  // Cancels running jobs, stops the workers and waits for them. Idempotent.
  void shutdown();
  // Deletes jobs and models older than max_age_hours (finished jobs only).
  void clean_old();

 private:
  struct Job;
  void worker_loop();
  void run(Job& job);
  void run_cut(Job& job);
  // Lists the job's files and records how it ended (under the lock, then job.json).
  void finish(Job& job, JobState state, const std::string& message, const std::string& error,
              const nlohmann::json& models, const nlohmann::json& verdict);
  void persist(const Job& job) const;  // jobs/<id>/job.json
  void load_kept_jobs();
  std::shared_ptr<Job> find(const std::string& id) const;
  nlohmann::json status_locked(const Job& job) const;

  StoreOptions options_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::condition_variable work_;
  std::map<std::string, std::shared_ptr<Job>> jobs_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::vector<std::thread> threads_;
  bool stopping_ = false;
};

// A fresh random id: 16 lowercase hex digits.
std::string new_id();
// True when `id` looks like one new_id() makes (so it is safe in a path).
bool is_valid_id(const std::string& id);

}  // namespace foldkit::serve
