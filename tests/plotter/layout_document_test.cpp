#include "foldkit/plotter/layout_document.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "foldkit/error.hpp"
#include "test_helpers.hpp"

namespace foldkit::plotter {
namespace {

using ::testing::HasSubstr;

TEST(LayoutDocument, ReadsTheHandWrittenExample) {
  const LayoutDocument doc = test::two_pieces();
  ASSERT_EQ(doc.pages.size(), 2u);
  EXPECT_EQ(doc.pages[0].paths.size(), 7u);
  EXPECT_DOUBLE_EQ(doc.pages[0].width_mm, 210);
  EXPECT_FALSE(doc.pages[0].registration_marks);
  EXPECT_TRUE(doc.pages[1].registration_marks);
  const LayoutPath& hole = doc.pages[0].paths[2];
  EXPECT_EQ(hole.op, PathOp::Cut);
  EXPECT_TRUE(hole.closed);
  ASSERT_EQ(hole.points.size(), 4u);
  EXPECT_DOUBLE_EQ(hole.points[1].x, 80);
  EXPECT_EQ(doc.pages[0].paths[3].kind, ScoreKind::Mountain);
  EXPECT_EQ(doc.pages[0].paths[4].kind, ScoreKind::Valley);
  EXPECT_EQ(doc.pages[0].paths[5].op, PathOp::Draw);
  EXPECT_FALSE(doc.pages[0].paths[4].flat);
  EXPECT_TRUE(doc.pages[0].paths[6].flat);
}

std::string page_with(const std::string& path_json, const std::string& page_extra = "") {
  return R"({"format":"foldkit-layout","version":1,"pages":[{"index":0,"width_mm":100,"height_mm":50,)" + page_extra +
         R"("paths":[)" + path_json + "]}]}";
}

void expect_rejected(const std::string& text, const std::string& fragment) {
  try {
    parse_layout(text, "t.layout.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("t.layout.json"));
    EXPECT_THAT(e.what(), HasSubstr(fragment)) << text;
  }
}

TEST(LayoutDocument, AcceptsAMinimalPage) {
  const auto doc = parse_layout(page_with(R"({"op":"cut","closed":false,"points":[[0,0],[100,50]]})"));
  ASSERT_EQ(doc.pages.size(), 1u);
  EXPECT_EQ(doc.pages[0].paths[0].points.size(), 2u);
}

TEST(LayoutDocument, RejectsMalformedInput) {
  expect_rejected("{not json", "not valid JSON");
  expect_rejected("[1,2]", "JSON object");
  expect_rejected(R"({"format":"foldkit-net","version":1,"pages":[]})", "not a foldkit layout");
  expect_rejected(R"({"format":"foldkit-layout","version":2,"pages":[]})", "version 2");
  expect_rejected(R"({"format":"foldkit-layout","version":1})", "\"pages\"");
  expect_rejected(R"({"format":"foldkit-layout","version":1,"pages":[]})", "empty");
  expect_rejected(R"({"format":"foldkit-layout","version":1,"pages":[{"width_mm":-1,"height_mm":5,"paths":[]}]})",
                  "positive");
  expect_rejected(page_with(R"({"op":"engrave","points":[[0,0],[1,1]]})"), "unknown op \"engrave\"");
  expect_rejected(page_with(R"({"op":"score","points":[[0,0],[1,1]]})"), "needs \"kind\"");
  expect_rejected(page_with(R"({"op":"score","kind":"sideways","points":[[0,0],[1,1]]})"), "unknown kind");
  expect_rejected(page_with(R"({"op":"cut","points":[[0,0]]})"), "at least 2 points");
  expect_rejected(page_with(R"({"op":"cut","closed":true,"points":[[0,0],[1,1]]})"), "at least 3 points");
  expect_rejected(page_with(R"({"op":"cut","points":[[0,0],[101,1]]})"), "page 0 path 0 point 1");
  expect_rejected(page_with(R"({"op":"cut","points":[[0,0],[1,-0.5]]})"), "off the page");
  expect_rejected(page_with(R"({"op":"cut","points":[[0,0],["a",1]]})"), "[x, y] numbers");
  expect_rejected(page_with(R"({"op":"cut","points":[[0,0],[1,2,3]]})"), "[x, y] numbers");
  expect_rejected(page_with(R"({"op":"cut","closed":"yes","points":[[0,0],[1,1]]})"), "\"closed\"");
  expect_rejected(page_with(R"({"op":"cut","points":[[0,0],[1,1]]})", R"("registration_marks":1,)"),
                  "registration_marks");
}

}  // namespace
}  // namespace foldkit::plotter
