// The whole chain, as the issue asks: net -> layout (the real `foldkit` executable) -> cut job
// -> planned -> GPGL bytes -> sent to the mock plotter -> the strokes it cut, compared with the
// layout: every cut and score path must be cut once, by the right tool, within 0.05 mm.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "foldkit/plotter/cut_job.hpp"
#include "foldkit/plotter/encode_gpgl.hpp"
#include "foldkit/plotter/mock_transport.hpp"
#include "foldkit/plotter/plan_paths.hpp"
#include "foldkit/plotter/send_job.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

constexpr double kTolerance = 0.05;  // mm

double segment_distance(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + t * ab));
}

double polyline_distance(Vec2 p, const std::vector<Vec2>& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) best = std::min(best, segment_distance(p, line[i], line[i + 1]));
  if (line.size() == 1) best = norm(p - line[0]);
  return best;
}

double length(const std::vector<Vec2>& line) {
  double l = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) l += norm(line[i + 1] - line[i]);
  return l;
}

// Largest distance from a point of either polyline to the other (at the vertices and at the
// midpoints of segments, which catches a stroke that cuts a corner).
double deviation(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0;
  auto one_way = [&](const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
    for (std::size_t i = 0; i < from.size(); ++i) {
      worst = std::max(worst, polyline_distance(from[i], to));
      if (i + 1 < from.size()) worst = std::max(worst, polyline_distance(0.5 * (from[i] + from[i + 1]), to));
    }
  };
  one_way(a, b);
  one_way(b, a);
  return worst;
}

struct Model {
  std::string file;
  double height_mm;
};

struct Outcome {
  int paths = 0, pages = 0;
  double max_deviation_mm = 0;
};

// Runs the chain for one model and material; EXPECTs along the way.
Outcome run_chain(const Model& model, const std::string& material_name, const std::filesystem::path& dir) {
  Outcome out;
  const std::string bin = FOLDKIT_BINARY;
  const std::string stem = std::filesystem::path(model.file).stem().string();
  const std::string net = (dir / (stem + ".net.json")).string(), pdf = (dir / (stem + ".pdf")).string();
  const std::string source = std::string(FOLDKIT_SHARED_MODELS) + "/" + model.file;
  EXPECT_EQ(std::system((bin + " net " + source + " -o " + net + " >/dev/null 2>&1").c_str()), 0) << model.file;
  EXPECT_EQ(std::system((bin + " layout " + net + " -o " + pdf + " --height " + std::to_string(model.height_mm) +
                         " >/dev/null 2>&1")
                            .c_str()),
            0);
  const LayoutDocument layout = read_layout_file((dir / (stem + ".layout.json")).string());
  const Material material = test::material(material_name);
  const SilhouetteModel& cameo3 = *find_silhouette_model("cameo3");
  for (std::size_t page = 0; page < layout.pages.size(); ++page) {
    const PlannedJob plan = plan_paths(cut_job_from_layout(layout, static_cast<int>(page), material));
    const EncodedJob job = encode_gpgl(plan, cameo3);
    MockTransport mock;
    SendOptions fast;
    fast.poll_interval = std::chrono::milliseconds(0);
    const SendResult sent = send_job(mock, job, fast);
    EXPECT_EQ(sent.bytes_sent, job.bytes.size());
    EXPECT_TRUE(mock.device().rejected().empty());
    const DecodedGpgl cut = mock.device().decoded();
    EXPECT_TRUE(cut.ended);
    const Vec2 origin = plan.registration_marks ? Vec2{15, 20} : Vec2{0, 0};

    const LayoutPage& lp = layout.pages[page];
    std::vector<bool> used(cut.strokes.size(), false);
    int expected = 0;
    for (const LayoutPath& path : lp.paths) {
      if (path.op == PathOp::Draw) continue;
      ++expected;
      std::vector<Vec2> want = path.points;
      if (path.closed) want.push_back(want.front());
      const bool is_cut = path.op == PathOp::Cut;
      // The tool the material asks for.
      const bool tool_score = !is_cut && material.score_method == ScoreMethod::Tool;
      const int holder = tool_score ? material.score_holder : 1;
      const int force = is_cut ? material.cut_force : material.score_force;
      double best = std::numeric_limits<double>::infinity();
      std::size_t best_index = 0;
      for (std::size_t s = 0; s < cut.strokes.size(); ++s) {
        const DecodedStroke& stroke = cut.strokes[s];
        if (used[s] || stroke.holder != holder || stroke.force != force || stroke.blade == tool_score) continue;
        std::vector<Vec2> got = stroke.points;
        for (Vec2& q : got) q = q + origin;
        const double d = deviation(want, got);
        if (d < best) {
          best = d;
          best_index = s;
        }
      }
      EXPECT_LT(best, kTolerance) << model.file << " page " << page + 1 << ": no stroke within " << kTolerance
                                  << " mm of the " << to_string(path.op) << " path at " << path.points[0].x << ", "
                                  << path.points[0].y << " (nearest " << best << " mm)";
      if (!(best < kTolerance)) {
        out.max_deviation_mm = std::max(out.max_deviation_mm, best);
        continue;
      }
      used[best_index] = true;
      // The whole path is cut, closed cuts with their overcut on top (0.5 mm by default).
      const double got_length = length(cut.strokes[best_index].points);
      const double overcut = path.closed && is_cut ? PlanOptions{}.overcut_mm : 0;
      // Rounding to 0.05 mm device units moves each vertex by up to 0.035 mm.
      EXPECT_NEAR(got_length, length(want) + overcut, 0.071 * static_cast<double>(want.size()))
          << to_string(path.op) << " path length";
      out.max_deviation_mm = std::max(out.max_deviation_mm, best);
    }
    // Nothing else was cut, and every crease came before every cut.
    EXPECT_EQ(static_cast<int>(cut.strokes.size()), expected) << model.file << " page " << page + 1;
    bool cutting = false;
    for (const DecodedStroke& s : cut.strokes) {
      const bool is_cut = s.force == material.cut_force && s.holder == 1;
      cutting = cutting || is_cut;
      EXPECT_FALSE(cutting && !is_cut) << "a crease after a cut on page " << page + 1;
    }
    out.paths += expected;
    ++out.pages;
  }
  return out;
}

class EndToEnd : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(FOLDKIT_BINARY)) GTEST_SKIP() << "foldkit not built: " << FOLDKIT_BINARY;
    dir_ = std::filesystem::temp_directory_path() / ("foldkit-e2e-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path dir_;
};

TEST_F(EndToEnd, NetLayoutGpglMockMatchesTheLayoutWithinTolerance) {
  for (const Model& model :
       {Model{"classic/cube.off", 60}, Model{"classic/octahedron.off", 80}, Model{"classic/tripod.off", 120}}) {
    for (const char* material : {"card-160gsm", "copy-paper-80gsm"}) {
      const Outcome o = run_chain(model, material, dir_);
      EXPECT_GT(o.paths, 0);
      std::printf("e2e %s %s: %d pages, %d cut/score paths, max deviation %.4f mm\n", model.file.c_str(), material,
                  o.pages, o.paths, o.max_deviation_mm);
      EXPECT_LT(o.max_deviation_mm, kTolerance);
    }
  }
}

}  // namespace
}  // namespace foldkit::plotter
