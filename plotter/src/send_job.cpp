#include "foldkit/plotter/send_job.hpp"

#include <optional>
#include <thread>

namespace foldkit::plotter {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

class Session {
 public:
  Session(Transport& t, const EncodedJob& job, const SendOptions& o, SendResult& r)
      : t_(t), job_(job), o_(o), r_(r) {}

  // `begin`..`end`: the job bytes being sent when it failed (end == begin: between chunks).
  [[noreturn]] void fail(const std::string& what, std::size_t begin, std::size_t end) const {
    std::optional<PathSpan> span;
    const std::size_t last = std::max(end, begin + 1);
    for (const PathSpan& s : job_.spans)
      if (s.end > begin && s.begin < last) {
        span = s;
        break;
      }
    std::string where = "page " + std::to_string(job_.page_number + 1);
    auto describe = [](const PathSpan& s) {
      return "path " + std::to_string(s.source_path) + " (" + to_string(s.op) + ", #" +
             std::to_string(s.planned_index + 1) + " in cut order)";
    };
    if (span) {
      where += ", " + describe(*span);
    } else {
      for (const PathSpan& s : job_.spans)
        if (s.begin >= begin) {
          span = s;
          break;
        }
      if (span && span->planned_index == job_.spans.front().planned_index)
        where += ", before the first path";
      else if (span)
        where += ", before " + describe(*span);
      else
        where += ", after the last path";
    }
    throw SendError(where + ": " + what + " (" + std::to_string(r_.bytes_sent) + " of " +
                        std::to_string(job_.bytes.size()) + " job bytes sent)",
                    r_.bytes_sent, span);
  }
  [[noreturn]] void fail(const std::string& what, std::size_t at) const { fail(what, at, at); }

  // `at`: offset of `bytes` in the job (escapes and queries: the next job byte).
  void write(std::string_view bytes, std::size_t at, bool job_bytes = false) {
    try {
      t_.write(bytes);
    } catch (const DeviceError& e) {
      if (job_bytes)
        fail(std::string(e.what()) + " while sending job bytes " + std::to_string(at) + ".." +
                 std::to_string(at + bytes.size()),
             at, at + bytes.size());
      fail(e.what(), at);
    }
  }

  // Reads until an ETX arrives or the timeout passes; the reply without its ETX.
  std::optional<std::string> reply(milliseconds timeout, std::size_t at) {
    const auto deadline = Clock::now() + timeout;
    std::string got;
    while (true) {
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
      std::string part;
      try {
        part = t_.read(std::max(milliseconds(1), left));
      } catch (const DeviceError& e) {
        fail(e.what(), at);
      }
      got += part;
      if (const auto etx = got.find('\x03'); etx != std::string::npos) return got.substr(0, etx);
      if (Clock::now() >= deadline) return std::nullopt;
    }
  }

  void wait_ready(bool before_job, std::size_t at) {
    const auto deadline = Clock::now() + o_.ready_timeout;
    while (true) {
      write("\x1b\x05", at);
      ++r_.status_polls;
      const auto s = reply(o_.status_timeout, at);
      if (!s || s->empty()) fail("the plotter did not answer a status query", at);
      switch ((*s)[0]) {
        case '0': return;
        case '4':  // after power-up or a cancel: fine before the job, a cancel during it
          if (before_job) return;
          fail("the job was cancelled on the plotter", at);
        case '2': fail("no media loaded", at);
        case '1':
        case '3': break;  // moving or paused: wait
        default: fail("unexpected status \"" + *s + "\"", at);
      }
      if (Clock::now() >= deadline) fail("the plotter stayed busy too long", at);
      std::this_thread::sleep_for(o_.poll_interval);
    }
  }

 private:
  Transport& t_;
  const EncodedJob& job_;
  const SendOptions& o_;
  SendResult& r_;
};

bool is_marks_search(std::string_view command) {
  return command.rfind("TB123", 0) == 0 || command.rfind("TB23,", 0) == 0;
}

// Chunks of at most max_bytes that end on a command terminator; a command longer than that
// goes alone. A registration-mark search ends its chunk so the answer can be awaited.
struct Chunk {
  std::size_t begin, end;
  bool marks_search;
};
std::vector<Chunk> chunks_of(const std::string& bytes, char terminator, std::size_t max_bytes) {
  std::vector<Chunk> out;
  std::size_t begin = 0, pos = 0, last_end = 0;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find(terminator, pos);
    end = end == std::string::npos ? bytes.size() : end + 1;
    const bool marks = terminator == '\x03' && is_marks_search(std::string_view(bytes).substr(pos, end - pos));
    if (end - begin > max_bytes && last_end > begin) {
      out.push_back({begin, last_end, false});
      begin = last_end;
    }
    if (marks) {
      out.push_back({begin, end, true});
      begin = end;
    }
    last_end = end;
    pos = end;
  }
  if (begin < bytes.size()) out.push_back({begin, bytes.size(), false});
  return out;
}

}  // namespace

SendResult send_job(Transport& transport, const EncodedJob& job, const SendOptions& options,
                    const ProgressCallback& progress, const CancelToken* cancel) {
  SendResult result;
  Session s(transport, job, options, result);
  const bool gpgl = job.protocol == Protocol::Gpgl;
  const TransportStatus status = transport.status();
  const bool readable = status.can_read;
  const std::string stage = "send page " + std::to_string(job.page_number + 1);

  if (gpgl && options.init && !status.plain_file) s.write("\x1b\x04", 0);
  if (gpgl && readable) {
    s.wait_ready(true, 0);
    if (options.query_model) {
      s.write("FG\x03", 0);
      const auto fg = s.reply(options.fg_timeout, 0);
      if (!fg) s.fail("the plotter did not answer FG (model query)", 0);
      std::string m = *fg;
      while (!m.empty() && (m.back() == ' ' || m.back() == '\0')) m.pop_back();
      result.device_model = m;
    }
  }
  for (const Chunk& c : chunks_of(job.bytes, gpgl ? '\x03' : ';', options.chunk_bytes)) {
    if (cancel && cancel->cancelled()) s.fail("cancelled", c.begin);
    if (gpgl && readable && result.chunks > 0) s.wait_ready(false, c.begin);
    s.write(std::string_view(job.bytes).substr(c.begin, c.end - c.begin), c.begin, true);
    result.bytes_sent = c.end;
    ++result.chunks;
    if (c.marks_search && readable) {
      const auto r = s.reply(options.marks_timeout, c.end);
      if (!r || r->find_first_not_of(' ') == std::string::npos || (*r)[r->find_first_not_of(' ')] != '0')
        s.fail("registration marks not found" + (r ? " (answer \"" + *r + "\")" : std::string(" (no answer)")), c.end);
    }
    report(progress, stage, static_cast<double>(result.bytes_sent) / static_cast<double>(job.bytes.size()),
           std::to_string(result.bytes_sent) + " of " + std::to_string(job.bytes.size()) + " bytes");
  }
  try {
    transport.finish();
  } catch (const DeviceError& e) {
    s.fail(e.what(), job.bytes.size());
  }
  return result;
}

}  // namespace foldkit::plotter
