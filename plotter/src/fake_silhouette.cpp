#include "foldkit/plotter/fake_silhouette.hpp"

namespace foldkit::plotter {

FakeSilhouette::FakeSilhouette(FakeSilhouetteOptions options)
    : options_(std::move(options)), busy_left_(options_.busy_polls) {}

void FakeSilhouette::receive(std::string_view bytes) {
  received_.append(bytes);
  for (const char c : bytes) {
    if (after_escape_) {
      after_escape_ = false;
      if (c == '\x05') {
        ++status_polls_;
        if (busy_left_ > 0) {
          --busy_left_;
          replies_ += "1\x03";
        } else {
          replies_ += options_.idle_status;
          replies_ += '\x03';
        }
      } else if (c == '\x04') {
        ++inits_;
      }
      continue;
    }
    if (c == '\x1b' && pending_.empty()) {
      after_escape_ = true;
      continue;
    }
    job_ += c;
    if (c == '\x03') {
      on_command(pending_);
      pending_.clear();
    } else {
      pending_ += c;
    }
  }
}

void FakeSilhouette::on_command(const std::string& command) {
  if (command == "FG") {
    // FG is a query, not part of the job: a real job file never contains it.
    job_.resize(job_.size() - 3);
    replies_ += options_.fg_reply + "\x03";
  } else if (command.rfind("TB123", 0) == 0 || command.rfind("TB23,", 0) == 0) {
    replies_ += options_.marks_found ? "    0\x03" : "    1\x03";
  }
}

std::string FakeSilhouette::take_replies() {
  std::string r;
  r.swap(replies_);
  return r;
}

}  // namespace foldkit::plotter
