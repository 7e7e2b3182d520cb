#include "foldkit/plotter/send_job.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

#include <cstdio>
#include <optional>
#include <thread>

namespace foldkit::plotter {

namespace {

using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

std::string seconds(milliseconds t) {
  if (t.count() >= 10000) return std::to_string((t.count() + 500) / 1000) + " s";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", static_cast<double>(t.count()) / 1000);
  return buf;
}

std::string describe(const PathSpan& s) {
  return "path " + std::to_string(s.source_path) + " (" + to_string(s.op) + ", #" +
         std::to_string(s.planned_index + 1) + " in cut order)";
}

class Session {
 public:
  Session(Transport& t, const EncodedJob& job, const SendOptions& o, SendResult& r, const ProgressCallback& progress,
          bool plain_file)
      : t_(t), job_(job), o_(o), r_(r), progress_(progress), plain_file_(plain_file),
        deadline_(o.stop.deadline_from(Stop::Clock::now())) {}

  std::size_t delivered() const { return delivered_; }
  void set_delivered(std::size_t d) {
    delivered_ = d;
    if (o_.on_delivered) o_.on_delivered(d);
  }

  // `begin`..`end`: the job bytes being sent when it failed (end == begin: between chunks).
  [[noreturn]] void fail(const std::string& what, std::size_t begin, std::size_t end, bool cancelled = false) const {
    std::optional<PathSpan> span;
    const std::size_t last = std::max(end, begin + 1);
    for (const PathSpan& s : job_.spans)
      if (s.end > begin && s.begin < last) {
        span = s;
        break;
      }
    std::string where = "page " + std::to_string(job_.page_number + 1);
    if (span) {
      where += ", " + describe(*span);
    } else {
      for (const PathSpan& s : job_.spans)
        if (s.begin >= begin) {
          span = s;
          break;
        }
      if (span && span->planned_index == job_.spans.front().planned_index) where += ", before the first path";
      else if (span) where += ", before " + describe(*span);
      else where += ", after the last path";
    }
    throw SendError(where + ": " + what + " (" + std::to_string(r_.bytes_sent) + " of " +
                        std::to_string(job_.bytes.size()) + " job bytes sent)",
                    r_.bytes_sent, span, delivered_, cancelled);
  }
  [[noreturn]] void fail(const std::string& what, std::size_t at) const { fail(what, at, at); }

  // Stops for a cancel request or at the time limit: the chunks sent so far end on whole
  // commands, so the end-of-job commands (tool up, home) can follow directly.
  void check_stop(std::size_t at) {
    const bool cancelled = o_.stop.cancelled();
    if (!cancelled && Stop::Clock::now() < deadline_) return;
    const std::string why = cancelled ? "interrupted" : "stopped at the time limit";
    if (plain_file_) fail(why + "; nothing written", at, at, cancelled);
    std::string what = why + ": tool lifted and parked";
    try {
      t_.write(job_.park_commands());
    } catch (const DeviceError& e) {
      what = why + "; lifting the tool failed: " + e.what();
    }
    fail(what, at, at, cancelled);
  }

  // `at`: offset of `bytes` in the job (escapes and queries: the next job byte).
  void write(std::string_view bytes, std::size_t at, bool job_bytes = false) {
    try {
      t_.write(bytes);
    } catch (const WriteError& e) {
      if (!job_bytes) fail(e.what(), at);
      // The commands that got through whole are the plotter's: a resume starts after them.
      const std::size_t got = at + std::min(e.accepted(), bytes.size());
      const char terminator = job_.protocol == Protocol::Gpgl ? gpgl::kEtx : ';';
      const std::size_t last = got > at ? job_.bytes.rfind(terminator, got - 1) : std::string::npos;
      if (last != std::string::npos && last >= at) delivered_ = last + 1;
      fail_write(e, at, bytes.size());
    } catch (const DeviceError& e) {
      if (!job_bytes) fail(e.what(), at);
      fail_write(e, at, bytes.size());
    }
  }
  // Names the path the plotter had got to: the one its next command belongs to.
  [[noreturn]] void fail_write(const DeviceError& e, std::size_t at, std::size_t n) const {
    fail(std::string(e.what()) + " while sending job bytes " + std::to_string(at) + ".." + std::to_string(at + n),
         std::max(at, delivered_), at + n);
  }

  // Reads until an ETX arrives or the timeout passes; the reply without its ETX. Bytes after
  // that ETX belong to the next reply and are kept for it.
  std::optional<std::string> reply(milliseconds timeout, std::size_t at) {
    const auto deadline = Clock::now() + timeout;
    while (true) {
      if (const auto etx = pending_.find(gpgl::kEtx); etx != std::string::npos) {
        std::string r = pending_.substr(0, etx);
        pending_.erase(0, etx + 1);
        return r;
      }
      if (Clock::now() >= deadline) return std::nullopt;
      const auto left = std::chrono::duration_cast<milliseconds>(deadline - Clock::now());
      try {
        pending_ += t_.read(std::max(milliseconds(1), left));
      } catch (const DeviceError& e) {
        fail(e.what(), at);
      }
    }
  }

  // Drops replies nobody waits for any more (a late answer, a duplicate), so that the next
  // status answer read is the one to the poll about to be sent. Bounded: a device that keeps
  // talking cannot hold the sender here.
  void drain_stale(std::size_t at) {
    bool dropped = !pending_.empty();
    pending_.clear();
    for (int i = 0; i < 16; ++i) {
      std::string part;
      try {
        part = t_.read(o_.drain_timeout);
      } catch (const DeviceError& e) {
        fail(e.what(), at);
      }
      if (part.empty()) break;
      dropped = true;
    }
    if (dropped) ++r_.stale_replies_dropped;
  }

  // Polls status until "0". Moving, paused and no-media each have their own bounded wait,
  // counted from when the machine entered that state.
  void wait_ready(bool before_job, std::size_t at) {
    char state = 0;
    Clock::time_point since{};
    while (true) {
      check_stop(at);
      if (o_.drain_stale_replies) drain_stale(at);
      write(gpgl::kStatusQuery, at);
      ++r_.status_polls;
      const auto s = reply(o_.status_timeout, at);
      if (!s) fail("the plotter did not answer a status query within " + seconds(o_.status_timeout), at);
      if (s->empty()) fail("the plotter answered a status query with nothing", at);
      const char now_state = (*s)[0];
      const auto now = Clock::now();
      if (now_state != state) {
        state = now_state;
        since = now;
        if (state == gpgl::kStatusPaused)
          report(progress_, "plotter", -1,
                 "paused on the plotter: press its pause button to go on (waiting up to " + seconds(o_.pause_timeout) +
                     ")");
        if (state == gpgl::kStatusNoMedia && o_.media_timeout.count() > 0)
          report(progress_, "plotter", -1,
                 "no media loaded: load the sheet on its mat and press Load (waiting up to " +
                     seconds(o_.media_timeout) + ")");
      }
      const auto waited = std::chrono::duration_cast<milliseconds>(now - since);
      switch (state) {
        case gpgl::kStatusReady: return;
        case gpgl::kStatusCancelled:  // after power-up or a cancel: fine before the job, a cancel during it
          if (before_job) return;
          fail("the job was cancelled on the plotter", at);
        case gpgl::kStatusNoMedia:
          if (o_.media_timeout.count() == 0)
            fail(
                "no media loaded: load the sheet on its mat, press Load on the plotter and run again "
                "(or give a media timeout to wait for it)",
                at);
          if (waited >= o_.media_timeout) fail("no media loaded after waiting " + seconds(o_.media_timeout), at);
          break;
        case gpgl::kStatusPaused:
          if (waited >= o_.pause_timeout) fail("the plotter stayed paused for " + seconds(o_.pause_timeout), at);
          break;
        case gpgl::kStatusMoving:
          if (waited >= o_.ready_timeout)
            fail("the plotter stayed busy (moving) for " + seconds(o_.ready_timeout) +
                     " (raise the busy timeout if a slow, dense job needs longer)",
                 at);
          break;
        default: fail("unexpected status \"" + *s + "\"", at);
      }
      std::this_thread::sleep_for(o_.poll_interval);
    }
  }

 private:
  Transport& t_;
  const EncodedJob& job_;
  const SendOptions& o_;
  SendResult& r_;
  const ProgressCallback& progress_;
  bool plain_file_;
  Stop::Clock::time_point deadline_;  // of the time limit; time_point::max() when there is none
  std::size_t delivered_ = 0;
  std::string pending_;  // bytes read past the last reply's ETX
};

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
    const bool marks =
        terminator == gpgl::kEtx && gpgl::is_marks_search(std::string_view(bytes).substr(pos, end - pos));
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

// "path 3 of 12 (cut)" for the last byte sent, or where the job stands.
std::string position(const EncodedJob& job, std::size_t sent) {
  if (job.spans.empty()) return {};
  if (sent <= job.spans.front().begin) return "set-up";
  if (sent >= job.end_begin) return "all " + std::to_string(job.spans.size()) + " paths, end of job";
  std::size_t index = 0;
  for (std::size_t i = 0; i < job.spans.size(); ++i)
    if (job.spans[i].begin < sent) index = i;
  return "path " + std::to_string(index + 1) + " of " + std::to_string(job.spans.size()) + " (" +
         to_string(job.spans[index].op) + ")";
}

}  // namespace

SendResult send_job(Transport& transport, const EncodedJob& job, const SendOptions& options,
                    const ProgressCallback& progress) {
  SendResult result;
  const TransportStatus status = transport.status();
  Session s(transport, job, options, result, progress, status.plain_file);
  const bool is_gpgl = job.protocol == Protocol::Gpgl;
  const bool readable = status.can_read;
  const std::string stage = "send page " + std::to_string(job.page_number + 1);

  if (is_gpgl && options.init && !status.plain_file) s.write(gpgl::kInitialize, 0);
  if (is_gpgl && readable) {
    s.wait_ready(true, 0);
    if (options.query_model) {
      s.write(std::string(gpgl::kModelQuery) + gpgl::kEtx, 0);
      const auto fg = s.reply(options.fg_timeout, 0);
      if (!fg) s.fail("the plotter did not answer FG (model query) within " + seconds(options.fg_timeout), 0);
      std::string m = *fg;
      while (!m.empty() && (m.back() == ' ' || m.back() == '\0')) m.pop_back();
      result.device_model = m;
    }
  }
  for (const Chunk& c : chunks_of(job.bytes, is_gpgl ? gpgl::kEtx : ';', options.chunk_bytes)) {
    s.check_stop(c.begin);
    if (is_gpgl && readable && result.chunks > 0) s.wait_ready(false, c.begin);
    s.write(std::string_view(job.bytes).substr(c.begin, c.end - c.begin), c.begin, true);
    result.bytes_sent = c.end;
    ++result.chunks;
    if (!status.plain_file) s.set_delivered(c.end);
    if (c.marks_search && readable) {
      const auto r = s.reply(options.marks_timeout, c.end);
      if (!r || r->find_first_not_of(' ') == std::string::npos || (*r)[r->find_first_not_of(' ')] != '0')
        s.fail("registration marks not found" + (r ? " (answer \"" + *r + "\")" : std::string(" (no answer)")), c.end);
    }
    report(progress, stage, static_cast<double>(result.bytes_sent) / static_cast<double>(job.bytes.size()),
           position(job, result.bytes_sent) + ", " + std::to_string(result.bytes_sent) + " of " +
               std::to_string(job.bytes.size()) + " bytes");
  }
  try {
    transport.finish();
  } catch (const DeviceError& e) {
    s.fail(e.what(), job.bytes.size());
  }
  return result;
}

}  // namespace foldkit::plotter
