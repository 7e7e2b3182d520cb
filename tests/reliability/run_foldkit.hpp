// Runs the foldkit binary (FOLDKIT_BINARY) as a user would, with the faults the reliability
// tests need: a file-size limit (a full disk for regular files), SIGINT once the run is under
// way, and a slow device on a FIFO. Every run has a wall-clock cap, so a hang fails the test
// instead of blocking the suite.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace foldkit::testing {

struct RunResult {
  int code = -1;  // exit status, or 128 + signal when killed by a signal
  bool timed_out = false;
  std::string out, err;
  double seconds = 0;
};

struct RunFaults {
  long file_size_limit = -1;                   // RLIMIT_FSIZE in bytes (SIGXFSZ ignored: writes fail with EFBIG)
  std::string interrupt_when_stderr_has;       // send SIGINT once stderr contains this
  int slow_reader_fd = -1;                     // drain this FIFO slowly (4 KiB every 20 ms) while the run lasts
  std::size_t interrupt_after_fifo_bytes = 0;  // with slow_reader_fd: SIGINT once this many bytes were read
  double max_seconds = 240;                    // SIGKILL after this
};

inline RunResult run_foldkit(const std::vector<std::string>& args, const RunFaults& faults = {}) {
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) return {};
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_pipe[1], 1);
    dup2(err_pipe[1], 2);
    close(out_pipe[0]);
    close(err_pipe[0]);
    const int devnull = open("/dev/null", O_RDONLY);
    dup2(devnull, 0);
    if (faults.slow_reader_fd >= 0) close(faults.slow_reader_fd);
    if (faults.file_size_limit >= 0) {
      signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec
      rlimit r{static_cast<rlim_t>(faults.file_size_limit), static_cast<rlim_t>(faults.file_size_limit)};
      setrlimit(RLIMIT_FSIZE, &r);
    }
    std::vector<char*> argv;
    std::string bin = FOLDKIT_BINARY;
    argv.push_back(bin.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  RunResult r;
  bool out_open = true, err_open = true, interrupted = false;
  std::size_t fifo_bytes = 0;
  char buf[4096];
  while (out_open || err_open) {
    pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
    poll(fds, 2, 20);
    for (int k = 0; k < 2; ++k) {
      if (!(k == 0 ? out_open : err_open) || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = read(fds[k].fd, buf, sizeof buf);
      if (n <= 0) (k == 0 ? out_open : err_open) = false;
      else (k == 0 ? r.out : r.err).append(buf, static_cast<std::size_t>(n));
    }
    if (faults.slow_reader_fd >= 0) {
      const ssize_t n = read(faults.slow_reader_fd, buf, sizeof buf);
      if (n > 0) fifo_bytes += static_cast<std::size_t>(n);
      if (!interrupted && faults.interrupt_after_fifo_bytes > 0 && fifo_bytes >= faults.interrupt_after_fifo_bytes) {
        kill(pid, SIGINT);
        interrupted = true;
      }
    }
    if (!interrupted && !faults.interrupt_when_stderr_has.empty() &&
        r.err.find(faults.interrupt_when_stderr_has) != std::string::npos) {
      kill(pid, SIGINT);
      interrupted = true;
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (r.seconds > faults.max_seconds && !r.timed_out) {
      kill(pid, SIGKILL);
      r.timed_out = true;
    }
  }
  close(out_pipe[0]);
  close(err_pipe[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1;
  return r;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace foldkit::testing
