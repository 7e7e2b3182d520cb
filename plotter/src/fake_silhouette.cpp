#include "foldkit/plotter/fake_silhouette.hpp"

#include <charconv>

#include "foldkit/plotter/silhouette_model.hpp"
#include "foldkit/plotter/silhouette_protocol.hpp"

namespace foldkit::plotter {

FakeSilhouetteOptions fake_options_for(const SilhouetteModel& model) {
  FakeSilhouetteOptions o;
  o.tool_holders = model.tool_holders;
  o.speed_max = model.speed_max;
  o.force_max = model.force_max;
  o.autoblade_in_holder1 = model.autoblade;
  return o;
}

FakeSilhouette::FakeSilhouette(FakeSilhouetteOptions options)
    : options_(std::move(options)), busy_left_(options_.busy_polls) {}

void FakeSilhouette::receive(std::string_view bytes) {
  received_.append(bytes);
  for (const char c : bytes) {
    if (after_escape_) {
      after_escape_ = false;
      if (c == gpgl::kStatusByte) {
        ++status_polls_;
        char answer = options_.idle_status;
        if (busy_left_ > 0) {
          --busy_left_;
          answer = gpgl::kStatusMoving;
        } else if (script_at_ < options_.status_script.size()) {
          answer = options_.status_script[script_at_++];
        }
        replies_ += answer;
        replies_ += gpgl::kEtx;
        moving_ = answer == gpgl::kStatusMoving;
        if (status_polls_ == options_.stale_ready_after_poll) (replies_ += gpgl::kStatusReady) += gpgl::kEtx;
      } else if (c == gpgl::kInitByte) {
        ++inits_;
      }
      continue;
    }
    if (c == gpgl::kEsc && pending_.empty()) {
      after_escape_ = true;
      continue;
    }
    if (moving_) ++bytes_while_moving_;
    job_ += c;
    if (c == gpgl::kEtx) {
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
  for (const char* prefix : {"FG", "FW", "FY", "TG", "FN", "TB", "TF", "TJ", "FX", "FE", "FF",
                             "FC", "SO", "L",  "\\", "Z",  "J",  "!",  "M",  "D",  "H"})
    if (c.rfind(prefix, 0) == 0) return true;
  return false;
}

bool parses(const std::string& command) {
  try {
    decode_gpgl(command + gpgl::kEtx);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The comma-separated numbers after a command's letters (parses() has checked them).
std::vector<long> args(const std::string& command, std::size_t letters) {
  std::vector<long> out;
  std::size_t pos = letters;
  while (pos < command.size()) {
    const std::size_t comma = std::min(command.find(',', pos), command.size());
    long v = 0;
    std::from_chars(command.data() + pos, command.data() + comma, v);
    out.push_back(v);
    pos = comma + 1;
  }
  return out;
}

}  // namespace

std::optional<std::string> FakeSilhouette::refusal(const std::string& c) const {
  if (c.rfind("TB72", 0) == 0 || c.rfind("FB", 0) == 0) return "calibration command";
  if (!known_command(c) || !parses(c)) return "unknown or malformed command";
  auto has = [&](const char* prefix) { return c.rfind(prefix, 0) == 0; };
  auto holder_ok = [&](long h) { return h >= 0 && h <= options_.tool_holders; };
  if (has("D") && args(c, 1).size() > 2 * static_cast<std::size_t>(options_.max_pairs_per_draw))
    return "D with more than " + std::to_string(options_.max_pairs_per_draw) + " coordinate pair(s)";
  if (has("J") && !holder_ok(args(c, 1).front())) return "no such tool holder";
  if (has("!")) {
    const auto v = args(c, 1);
    if (v[0] < 1 || v[0] > options_.speed_max) return "speed out of range";
    if (v.size() > 1 && !holder_ok(v[1])) return "no such tool holder";
  }
  if (has("FX")) {
    const auto v = args(c, 2);
    if (v[0] < 1 || v[0] > options_.force_max) return "force out of range";
    if (v.size() > 1 && !holder_ok(v[1])) return "no such tool holder";
  }
  if (has("FC") || has("FF")) {
    const auto v = args(c, 2);
    if (v.size() > 2 && !holder_ok(v[2])) return "no such tool holder";
  }
  if (has("FE")) {
    const auto v = args(c, 2);
    if (v.size() > 1 && !holder_ok(v[1])) return "no such tool holder";
  }
  if (has("TF")) {
    const auto v = args(c, 2);
    if (v.size() != 2 || v[1] != 1) return "AutoBlade depth for a holder other than 1";
    if (!options_.autoblade_in_holder1) return "AutoBlade depth without an AutoBlade in holder 1";
    if (v[0] < 0 || v[0] > 10) return "AutoBlade depth out of range";
  }
  return std::nullopt;
}

void FakeSilhouette::on_command(const std::string& command) {
  if (const auto why = refusal(command)) {
    job_.resize(job_.size() - command.size() - 1);
    rejected_.push_back(command);
    reasons_.push_back(*why);
    return;
  }
  if (command == gpgl::kModelQuery) {
    // FG is a query, not part of the job: a real job file never contains it.
    job_.resize(job_.size() - gpgl::kModelQuery.size() - 1);
    replies_ += options_.fg_reply + gpgl::kEtx;
  } else if (gpgl::is_marks_search(command)) {
    replies_ += options_.marks_found ? gpgl::kMarksFoundAnswer : gpgl::kMarksMissingAnswer;
  }
}

std::string FakeSilhouette::take_replies() {
  std::string r;
  r.swap(replies_);
  return r;
}

std::string FakeSilhouette::take_reply() {
  const std::size_t etx = replies_.find(gpgl::kEtx);
  const std::size_t n = etx == std::string::npos ? replies_.size() : etx + 1;
  std::string r = replies_.substr(0, n);
  replies_.erase(0, n);
  return r;
}

}  // namespace foldkit::plotter
