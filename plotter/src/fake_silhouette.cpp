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
        } else if (script_at_ < options_.status_script.size()) {
          replies_ += options_.status_script[script_at_++];
          replies_ += '\x03';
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

namespace {

// The commands of the GPGL dialects we send, longest prefixes first.
bool known_command(const std::string& c) {
  for (const char* prefix : {"FG", "TG", "FN", "TB", "TF", "FX", "FE", "FF", "FC", "SO", "L", "\\", "Z",
                             "J", "!", "M", "D", "H"})
    if (c.rfind(prefix, 0) == 0) return true;
  return false;
}

bool parses(const std::string& command) {
  try {
    decode_gpgl(command + '\x03');
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

void FakeSilhouette::on_command(const std::string& command) {
  if (!known_command(command) || !parses(command)) {
    job_.resize(job_.size() - command.size() - 1);
    rejected_.push_back(command);
    return;
  }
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
