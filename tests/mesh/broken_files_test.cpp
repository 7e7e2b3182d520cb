// Every model in shared/models/broken must give an InputError naming the file, never a crash,
// a hang or a silently accepted mesh; every good model must load.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "foldkit/error.hpp"
#include "foldkit/mesh/load_mesh.hpp"
#include "foldkit/mesh/prepare_mesh.hpp"
#include "mesh_test_support.hpp"

namespace foldkit {
namespace {

namespace fs = std::filesystem;

bool is_model(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".obj" || e == ".off" || e == ".ply" || e == ".stl" || e == ".gltf" || e == ".glb";
}

std::vector<fs::path> models_under(const std::string& rel) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(test::model(rel)))
    if (e.is_regular_file() && is_model(e.path())) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(BrokenFiles, EachGivesAnInputErrorNamingTheFile) {
  const auto files = models_under("broken");
  ASSERT_GE(files.size(), 12u);
  for (const fs::path& f : files) {
    try {
      load_mesh(f.string());
      ADD_FAILURE() << f << " loaded";
    } catch (const InputError& e) {
      const std::string w = e.what();
      EXPECT_EQ(w.rfind(f.string() + ": ", 0), 0u) << w;
      EXPECT_GT(w.size(), f.string().size() + 10) << "a real explanation: " << w;
    }
  }
}

TEST(BrokenFiles, SpecificMessages) {
  auto message = [](const std::string& rel) {
    try {
      load_mesh(test::model(rel));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  EXPECT_NE(message("broken/RecursiveNodes/RecursiveNodes.gltf").find("cycle"), std::string::npos);
  EXPECT_NE(message("broken/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb").find("non-finite"), std::string::npos);
  EXPECT_NE(message("broken/IndexOutOfRange/IndexOutOfRange.gltf").find("out of range"), std::string::npos);
  EXPECT_NE(message("broken/MissingBin/BoxTextured.gltf").find("missing file"), std::string::npos);
  EXPECT_NE(message("broken/wrongTypes/badString.gltf").find("must be a string"), std::string::npos);
  EXPECT_NE(message("broken/wrongTypes/badUint.gltf").find("non-negative integer"), std::string::npos);
  EXPECT_NE(message("broken/number_formats.obj").find("malformed number"), std::string::npos);
}

TEST(BrokenFiles, TruncatedCopiesOfGoodFilesNeverCrash) {
  // Cut every good file at several lengths; each must load or throw InputError.
  const auto dir = test::temp_dir("truncated");
  int refused = 0, loaded = 0;
  for (const std::string rel : {"classic", "gltf", "organs", "paper", "atlas"})
    for (const fs::path& f : models_under(rel)) {
      std::ifstream in(f, std::ios::binary);
      std::stringstream ss;
      ss << in.rdbuf();
      const std::string bytes = ss.str();
      for (double frac : {0.0, 0.1, 0.5, 0.9, 0.999}) {
        const fs::path cut = dir / f.filename();
        test::write_text(cut, bytes.substr(0, static_cast<std::size_t>(bytes.size() * frac)));
        try {
          const TriangleMesh m = load_mesh(cut.string());
          analyze_mesh(m);
          ++loaded;
        } catch (const InputError&) {
          ++refused;
        }
      }
    }
  EXPECT_GT(refused, 50);
  fs::remove_all(dir);
}

TEST(GoodFiles, EveryModelLoads) {
  int count = 0;
  for (const std::string rel : {"classic", "gltf", "organs", "paper", "atlas"})
    for (const fs::path& f : models_under(rel)) {
      EXPECT_NO_THROW({
        const TriangleMesh m = load_mesh(f.string());
        EXPECT_GT(m.num_faces(), 0) << f;
      }) << f;
      ++count;
    }
  EXPECT_GE(count, 25);
}

}  // namespace
}  // namespace foldkit
