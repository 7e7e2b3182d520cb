// Limits that turn hostile or absurd inputs into clear errors instead of exhausted memory,
// stack or time (docs/reliability.md lists them).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"
#include "foldkit/io/json_nesting.hpp"
#include "foldkit/kit/read_kit_spec.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/net/net_file.hpp"
#include "foldkit/plotter/layout_document.hpp"
#include "run_foldkit.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::run_foldkit;
using testing::write_text;

const std::string kExamples = std::string(FOLDKIT_SOURCE_DIR) + "/examples/geometry/";

fs::path temp(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("foldkit-limits-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A sparse file of `bytes` (no disk used): enough to test a size limit without writing it.
fs::path sparse_file(const std::string& name, std::uintmax_t bytes) {
  const fs::path p = temp(name);
  write_text(p, "{");
  fs::resize_file(p, bytes);
  return p;
}

template <class F>
std::string input_error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST(Limits, FileSizesAreCheckedBeforeReading) {
  EXPECT_NE(input_error_of([] {
              read_net_file(sparse_file("big.net.json", kMaxNetFileBytes + 1).string());
            }).find("larger than the limit"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              plotter::read_layout_file(sparse_file("big.layout.json", (256u << 20) + 1).string());
            }).find("larger than the limit"),
            std::string::npos);
  EXPECT_NE(input_error_of([] {
              read_kit_spec(sparse_file("big.toml", (1u << 20) + 1).string());
            }).find("larger than the limit"),
            std::string::npos);
  LoadOptions small;
  small.max_file_bytes = 100;
  EXPECT_NE(input_error_of([&] { load_mesh(kExamples + "icosahedron.off", small); }).find("limit"), std::string::npos);
}

TEST(Limits, VertexAndFaceCountsAreCapped) {
  LoadOptions o;
  o.max_faces = 10;
  EXPECT_NE(input_error_of([&] { load_mesh(kExamples + "icosahedron.off", o); }), "");  // 20 faces
  o = LoadOptions{};
  o.max_vertices = 5;
  EXPECT_NE(input_error_of([&] { load_mesh(kExamples + "icosahedron.off", o); }), "");  // 12 vertices
  EXPECT_EQ(input_error_of([&] { load_mesh(kExamples + "icosahedron.off"); }), "");
}

TEST(Limits, GltfBuffersLargerThanTheFileLimitAreRefused) {
  const fs::path bin = temp("big.bin");
  write_text(bin, "");
  fs::resize_file(bin, 4096);
  const fs::path gltf = temp("big-buffer.gltf");
  write_text(gltf, R"({"asset":{"version":"2.0"},"buffers":[{"uri":"big.bin","byteLength":4096}],)"
                   R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
                   R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
                   R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],)"
                   R"("scenes":[{"nodes":[0]}]})");
  LoadOptions o;
  o.max_file_bytes = 1024;
  const std::string e = input_error_of([&] { load_mesh(gltf.string(), o); });
  EXPECT_NE(e.find("limit"), std::string::npos) << e;
}

TEST(Limits, JsonNestingIsCappedForNetAndLayoutFiles) {
  const std::string deep = nested(kMaxJsonNesting + 1);
  EXPECT_NE(input_error_of([&] { check_json_nesting(deep, "x"); }).find("nested deeper"), std::string::npos);
  EXPECT_EQ(input_error_of([&] { check_json_nesting(nested(kMaxJsonNesting), "x"); }), "");
  // Brackets inside strings do not count.
  EXPECT_EQ(input_error_of([&] { check_json_nesting("[\"" + std::string(1000, '[') + "\"]", "x"); }), "");
  // A net whose "extras" nest 100 000 deep would overflow the stack when written again.
  const std::string hostile = "{\"vertices\":[],\"faces\":[],\"extras\":" + nested(100'000) + "}";
  EXPECT_NE(input_error_of([&] { net_from_json(hostile, "deep.net.json"); }).find("nested deeper"), std::string::npos);
  const std::string layout = R"({"format":"foldkit-layout","version":1,"pages":)" + nested(100'000) + "}";
  EXPECT_NE(input_error_of([&] { plotter::parse_layout(layout, "deep.layout.json"); }).find("nested deeper"),
            std::string::npos);
}

TEST(Limits, TomlNestingIsCapped) {
  const std::string kit = "format = \"foldkit-kit\"\nversion = 1\ntitle = \"t\"\nx = " + nested(10'000) + "\n";
  EXPECT_NE(input_error_of([&] { parse_kit_spec(kit, "/kits/deep.toml"); }), "");
}

TEST(Limits, PngPagesLargerThanThePixelLimitAreRefused) {
  const fs::path net = temp("octa.net.json");
  ASSERT_EQ(run_foldkit({"net", kExamples + "octahedron.off", "-o", net.string()}).code, 0);
  const fs::path png = temp("huge.png");
  // A4 at 2400 dpi would be 19843 x 28063 pixels (2.2 GB).
  const auto r = run_foldkit({"layout", net.string(), "-o", png.string(), "--dpi", "2400"});
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("pixels"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_EQ(run_foldkit({"layout", net.string(), "-o", png.string(), "--dpi", "100"}).code, 0);
}

// Searches end at their time limit and still write the best net they have.
TEST(Limits, UnfoldAndLearnStopAtTheTimeLimitAndWriteTheirBestNet) {
  const std::string star = kExamples + "star.off";  // no single linearly foldable net
  const fs::path unfolded = temp("star-unfold.net.json");
  const auto u = run_foldkit({"unfold", star, "--time-limit", "2", "--polish", "0", "-o", unfolded.string()});
  EXPECT_EQ(u.code, 3) << u.err;
  EXPECT_LT(u.seconds, 2 + 90);  // generous: CI machines and sanitizer builds are slow
  EXPECT_EQ(read_net_file(unfolded.string()).num_faces(), 24);

  const fs::path learned = temp("star-learn.net.json");
  const auto l = run_foldkit({"learn", star, "--time-limit", "2", "-o", learned.string()});
  EXPECT_EQ(l.code, 3) << l.err;
  // learn finishes the CMA-ES iteration it is in (the best net needs one), so it overshoots more.
  EXPECT_LT(l.seconds, 2 + 90);
  EXPECT_EQ(read_net_file(learned.string()).num_faces(), 24);
}

TEST(AtomicFile, DevicesAreWrittenInPlaceNotReplaced) {
  // /dev/null takes the write; /dev/full fails it like a full disk. Neither is replaced by a file.
  EXPECT_NO_THROW(write_file_atomic("/dev/null", "hello"));
  EXPECT_THROW(write_file_atomic("/dev/full", "hello"), OutputError);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

}  // namespace
}  // namespace foldkit
