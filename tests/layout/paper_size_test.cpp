// paper_from_spec: "WxH" sizes in mm, cm or in (spaces allowed around each word), preset names in
// any case, and a UsageError naming the problem for everything else.
#include "foldkit/layout/paper_size.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "foldkit/error.hpp"

namespace foldkit {
namespace {

// A templates folder with one preset, so the test does not depend on the shipped presets.
class PaperSizeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("foldkit-paper-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "a4.json") << R"({"name": "A4", "width_mm": 210, "height_mm": 297})";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  PaperSize parse(const std::string& spec) const { return paper_from_spec(spec, dir_.string()); }
  std::filesystem::path dir_;
};

TEST_F(PaperSizeTest, SizesInEachUnit) {
  const PaperSize mm = parse("210x297");
  EXPECT_DOUBLE_EQ(mm.width_mm, 210);
  EXPECT_DOUBLE_EQ(mm.height_mm, 297);
  EXPECT_EQ(mm.name, "210x297");
  const PaperSize cm = parse("21x29.7cm");
  EXPECT_DOUBLE_EQ(cm.width_mm, 210);
  EXPECT_DOUBLE_EQ(cm.height_mm, 297);
  const PaperSize in = parse("8.5X11IN");
  EXPECT_DOUBLE_EQ(in.width_mm, 8.5 * 25.4);
  EXPECT_DOUBLE_EQ(in.height_mm, 11 * 25.4);
  const PaperSize spaced = parse("  300 x 200 mm ");
  EXPECT_DOUBLE_EQ(spaced.width_mm, 300);
  EXPECT_DOUBLE_EQ(spaced.height_mm, 200);
  EXPECT_DOUBLE_EQ(parse("12.x3").width_mm, 12);
}

TEST_F(PaperSizeTest, PresetsInAnyCase) {
  for (const char* name : {"a4", "A4"}) {
    const PaperSize p = parse(name);
    EXPECT_EQ(p.name, "A4");
    EXPECT_DOUBLE_EQ(p.width_mm, 210);
  }
}

TEST_F(PaperSizeTest, BadSpecsSayWhatIsWrong) {
  const auto message = [&](const std::string& spec) {
    try {
      parse(spec);
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message("8.5x11ft").find("unknown unit 'ft'"), std::string::npos);
  EXPECT_NE(message("0x297").find("must be positive"), std::string::npos);
  for (const char* bad : {"", "x", "210x", "x297", ".5x3", "210x297x3", "210 297", "210x297 mm 2", "-1x3", "b5"})
    EXPECT_NE(message(bad).find("unknown paper"), std::string::npos) << "spec '" << bad << "'";
}

}  // namespace
}  // namespace foldkit
