#include "python_calls.hpp"

#include <chrono>
#include <condition_variable>
#include <thread>

namespace foldkit::python {

ProgressCallback LongCall::progress_callback() {
  if (progress_.is_none()) return {};
  return [this](const ProgressEvent& e) { report(e.stage, e.fraction, e.message); };
}

void LongCall::report(const std::string& stage, double fraction, const std::string& message) {
  if (progress_.is_none()) return;
  // One event at a time, and none after the callable failed (the call is stopping then).
  std::lock_guard<std::mutex> lock(callback_mutex_);
  if (callback_error_) return;
  py::gil_scoped_acquire gil;
  try {
    progress_(py::module_::import("foldkit").attr("Progress")(stage, fraction, message));
  } catch (...) {
    callback_error_ = std::current_exception();
    cancel_.request();
  }
}

void LongCall::run_on_worker(const std::function<void()>& body) {
  std::mutex m;
  std::condition_variable finished_cv;
  bool finished = false;
  std::exception_ptr library_error;
  // The thread state of this (Python) thread: released while the worker runs, taken back every
  // 50 ms to let Python run its signal handlers (PyErr_CheckSignals works on the main thread only).
  PyThreadState* saved = PyEval_SaveThread();
  std::thread worker([&] {
    try {
      body();
    } catch (...) {
      library_error = std::current_exception();
    }
    std::lock_guard<std::mutex> lock(m);
    finished = true;
    finished_cv.notify_one();
  });
  {
    std::unique_lock<std::mutex> lock(m);
    while (!finished_cv.wait_for(lock, std::chrono::milliseconds(50), [&] { return finished; })) {
      if (interrupted_) continue;  // already stopping: just wait for the library
      lock.unlock();
      PyEval_RestoreThread(saved);
      // A handler that raises (KeyboardInterrupt, by default) leaves its exception set on this
      // thread until the call has stopped and it is raised below.
      if (PyErr_CheckSignals() != 0) {
        interrupted_ = true;
        cancel_.request();
      }
      saved = PyEval_SaveThread();
      lock.lock();
    }
  }
  worker.join();
  PyEval_RestoreThread(saved);
  if (interrupted_) throw py::error_already_set();
  if (callback_error_) std::rethrow_exception(callback_error_);
  if (library_error) std::rethrow_exception(library_error);
}

}  // namespace foldkit::python
