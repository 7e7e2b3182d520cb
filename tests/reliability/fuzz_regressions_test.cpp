// Inputs that once crashed a fuzz target of the net, layout, kit or GPGL readers (tests/fuzz),
// replayed the way the target ran them: each must be read or give an InputError (never another
// exception, a crash or a sanitizer report). Mesh inputs are replayed by tests/mesh.
#include <gtest/gtest.h>

#include <filesystem>

#include "foldkit/error.hpp"
#include "foldkit/kit/read_kit_spec.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/decode_gpgl.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/fake_silhouette.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "foldkit/plotter/plan_paths.hpp"
#include "foldkit/plotter/silhouette_model.hpp"
#include "run_foldkit.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void replay_net(const std::string& text, const std::string& where) {
  try {
    const Net net = net_from_json(text, where);
    net_from_json(net_to_json(net), where + " (written again)");  // must not throw
  } catch (const InputError&) {
  }
}

void replay_layout(const std::string& text, const std::string& where) {
  using namespace plotter;
  try {
    const LayoutDocument doc = parse_layout(text, where);
    CutJobOptions options;
    options.draw = true;
    for (int page = 0; page < static_cast<int>(doc.pages.size()) && page < 4; ++page)
      decode_gpgl(
          encode_gpgl(plan_paths(cut_job_from_layout(doc, page, Material{}, options)), *find_silhouette_model("cameo3"))
              .bytes);
  } catch (const InputError&) {
  } catch (const UsageError&) {
  }
}

void replay_kit(const std::string& text, const std::string& where) {
  try {
    parse_kit_spec(text, "/fuzz/" + where);
  } catch (const InputError&) {
  }
}

void replay_gpgl(const std::string& bytes, const std::string&) {
  using namespace plotter;
  FakeSilhouette device;
  device.receive(std::string_view(bytes).substr(0, bytes.size() / 2));
  device.receive(std::string_view(bytes).substr(bytes.size() / 2));
  try {
    device.decoded();
  } catch (const InputError&) {
  }
  try {
    decode_gpgl(bytes);
  } catch (const InputError&) {
  }
}

TEST(FuzzRegressions, EveryKeptParserInputIsReadOrRefused) {
  const fs::path dir = fs::path(FOLDKIT_TEST_DATA) / "fuzz-regressions";
  int replayed = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const std::string text = testing::read_text(e.path());
    SCOPED_TRACE(name);
    if (ends_with(name, ".net.json")) replay_net(text, name);
    else if (ends_with(name, ".layout.json")) replay_layout(text, name);
    else if (ends_with(name, ".toml")) replay_kit(text, name);
    else if (ends_with(name, ".gpgl")) replay_gpgl(text, name);
    else continue;
    ++replayed;
  }
  EXPECT_GT(replayed, 0) << "no net/layout/kit/gpgl regression inputs in " << dir;
}

}  // namespace
}  // namespace foldkit
