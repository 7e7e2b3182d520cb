// How the Python module runs a long library call: on a worker thread with the GIL released,
// while the calling thread (Python's main thread, the only one that sees signals) polls for
// Ctrl-C and the library's progress events reach a Python callable.
#pragma once

#include <pybind11/pybind11.h>

#include <exception>
#include <functional>
#include <optional>
#include <type_traits>
#include <mutex>
#include <string>

#include "foldkit/progress.hpp"

namespace foldkit::python {

namespace py = pybind11;

// One long call: its cancel token (handed to the library), the Python progress callable (or
// None) and what stopped it. Progress events may come from any library thread.
class LongCall {
 public:
  explicit LongCall(py::object progress) : progress_(std::move(progress)) {}

  CancelToken& cancel() { return cancel_; }
  // A ProgressCallback for the library that forwards each event to the Python callable.
  ProgressCallback progress_callback();
  // Forwards one event (takes the GIL). An exception raised by the callable cancels the call
  // and is raised again by run() once the library has stopped.
  void report(const std::string& stage, double fraction, const std::string& message);

  // Runs `work` (no Python objects inside: the GIL is released) and returns its result. On
  // Ctrl-C (SIGINT while it runs) the cancel token is requested, and KeyboardInterrupt is raised
  // once `work` has returned. Library exceptions pass through to pybind11's translators.
  template <class Work>
  auto run(Work&& work) -> decltype(work());

 private:
  void run_on_worker(const std::function<void()>& body);

  py::object progress_;
  CancelToken cancel_;
  std::mutex callback_mutex_;
  std::exception_ptr callback_error_;  // from the Python callable, raised after the call
  bool interrupted_ = false;           // Ctrl-C seen while the call ran
};

template <class Work>
auto LongCall::run(Work&& work) -> decltype(work()) {
  using Result = decltype(work());
  if constexpr (std::is_void_v<Result>) {
    run_on_worker([&] { work(); });
  } else {
    std::optional<Result> result;
    run_on_worker([&] { result.emplace(work()); });
    return std::move(*result);
  }
}

}  // namespace foldkit::python
