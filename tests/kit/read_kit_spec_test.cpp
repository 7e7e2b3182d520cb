// The kit file format: the bundled templates parse, and every kind of mistake gives an
// InputError that names the file and line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "foldkit/error.hpp"
#include "foldkit/kit/read_kit_spec.hpp"

using namespace foldkit;
using ::testing::HasSubstr;

namespace {

const std::string kKits = std::string(FOLDKIT_SOURCE_DIR) + "/templates/kits";

std::string error_of(const std::string& text, const std::string& path = "/k/kit.toml") {
  try {
    parse_kit_spec(text, path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* const kMinimal = R"(
title = "T"
[[models]]
name = "a"
mesh = "a.obj"
)";

}  // namespace

TEST(ReadKitSpec, HumanOrgansTemplate) {
  const KitSpec kit = read_kit_spec(kKits + "/human-organs.toml");
  EXPECT_EQ(kit.title, "Human organs");
  EXPECT_EQ(kit.paper, "A4");
  EXPECT_EQ(kit.material, "card-160gsm");
  ASSERT_EQ(kit.models.size(), 6u);
  const char* names[] = {"heart", "kidney", "stomach", "lung", "liver", "brain"};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(kit.models[i].name, names[i]);
    EXPECT_TRUE(std::filesystem::exists(kit.models[i].mesh_path)) << kit.models[i].mesh_path;
    EXPECT_GT(kit.models[i].height_mm, 0);
    EXPECT_EQ(kit.models[i].unit, "mm");
  }
  EXPECT_EQ(kit.models[0].height_mm, 110);
  EXPECT_EQ(kit.models[0].faces, 280);
}

TEST(ReadKitSpec, GeometryTemplateUsesDefaults) {
  const KitSpec kit = read_kit_spec(kKits + "/geometry.toml");
  ASSERT_EQ(kit.models.size(), 7u);
  EXPECT_EQ(kit.models[1].name, "cube");
  EXPECT_EQ(kit.models[1].height_mm, 60);  // from [defaults]
  EXPECT_EQ(kit.models[1].faces, 200);
  EXPECT_EQ(kit.models[5].name, "l-shape");
  EXPECT_EQ(kit.models[5].height_mm, 80);
  for (const KitModel& m : kit.models) EXPECT_TRUE(std::filesystem::exists(m.mesh_path)) << m.mesh_path;
}

TEST(ReadKitSpec, MinimalKitGetsDocumentedDefaults) {
  const KitSpec kit = parse_kit_spec(kMinimal, "/k/kit.toml");
  EXPECT_EQ(kit.paper, "A4");
  EXPECT_EQ(kit.material, "card-160gsm");
  EXPECT_EQ(kit.copies, 1);
  ASSERT_EQ(kit.models.size(), 1u);
  EXPECT_EQ(kit.models[0].mesh_path, "/k/a.obj");
  EXPECT_EQ(kit.models[0].height_mm, 100);
  EXPECT_EQ(kit.models[0].faces, 200);
  EXPECT_FALSE(kit.models[0].seed.has_value());
}

TEST(ReadKitSpec, MeshPathsResolveAgainstTheKitFolder) {
  const KitSpec kit = parse_kit_spec(R"(
title = "T"
[[models]]
name = "a"
mesh = "../meshes/a.obj"
seed = 7
[[models]]
name = "b"
mesh = "/abs/b.off"
)",
                                     "/k/kits/kit.toml");
  EXPECT_EQ(kit.models[0].mesh_path, "/k/meshes/a.obj");
  EXPECT_EQ(kit.models[0].seed, 7u);
  EXPECT_EQ(kit.models[1].mesh_path, "/abs/b.off");
}

TEST(ReadKitSpec, SyntaxErrorNamesLineAndColumn) {
  const std::string e = error_of("title = \"T\"\n\n[[models]\nname = \"a\"\n");
  EXPECT_THAT(e, HasSubstr("/k/kit.toml:3:"));
  EXPECT_THAT(e, HasSubstr("not valid TOML"));
}

TEST(ReadKitSpec, MissingPieces) {
  EXPECT_THAT(error_of("title = \"T\"\n"), HasSubstr("no models"));
  EXPECT_THAT(error_of("title = \"T\"\nmodels = []\n"), HasSubstr("no models"));
  EXPECT_THAT(error_of("[[models]]\nname = \"a\"\nmesh = \"a.obj\"\n"), HasSubstr("title is missing"));
  const std::string e = error_of("title = \"T\"\n[[models]]\nname = \"a\"\n");
  EXPECT_THAT(e, HasSubstr("kit.toml:2"));
  EXPECT_THAT(e, HasSubstr("models[1].mesh is missing"));
  EXPECT_THAT(error_of("title = \"T\"\n[[models]]\nmesh = \"a.obj\"\n"), HasSubstr("models[1].name is missing"));
}

TEST(ReadKitSpec, BadValuesNameTheKeyAndLine) {
  const std::string base = "title = \"T\"\n[[models]]\nname = \"a\"\nmesh = \"a.obj\"\n";
  std::string e = error_of(base + "height_mm = -5\n");
  EXPECT_THAT(e, HasSubstr("kit.toml:5"));
  EXPECT_THAT(e, HasSubstr("models[1].height_mm must be greater than 0"));
  EXPECT_THAT(error_of(base + "height_mm = \"tall\"\n"), HasSubstr("height_mm must be a number, not string"));
  EXPECT_THAT(error_of(base + "faces = 2\n"), HasSubstr("models[1].faces must be between 4 and"));
  EXPECT_THAT(error_of(base + "faces = 200.5\n"), HasSubstr("faces must be a whole number"));
  EXPECT_THAT(error_of(base + "seed = -1\n"), HasSubstr("seed must be between 0"));
  EXPECT_THAT(error_of(base + "unit = \"furlong\"\n"), HasSubstr("unit must be one of auto, mm, cm, m, in"));
  EXPECT_THAT(error_of("copies = 0\n" + base), HasSubstr("copies must be between 1 and 1000"));
  EXPECT_THAT(error_of("paper = \"A4 landscape!\"\n" + base), HasSubstr("paper must be a preset name"));
  EXPECT_THAT(error_of("version = 2\n" + base), HasSubstr("version must be between 1 and 1"));
  EXPECT_THAT(error_of("format = \"other\"\n" + base), HasSubstr("format must be \"foldkit-kit\""));
  EXPECT_THAT(error_of("title = \"T\"\nmodels = [1, 2]\n"), HasSubstr("array of tables"));
}

TEST(ReadKitSpec, UnknownKeysAreTypos) {
  const std::string e = error_of("title = \"T\"\n[[models]]\nname = \"a\"\nmesh = \"a.obj\"\nhieght_mm = 90\n");
  EXPECT_THAT(e, HasSubstr("kit.toml:5"));
  EXPECT_THAT(e, HasSubstr("unknown key 'models[1].hieght_mm'"));
  EXPECT_THAT(error_of(std::string("titel = \"x\"\n") + kMinimal), HasSubstr("unknown key 'titel'"));
}

TEST(ReadKitSpec, ModelNamesAreUniqueFileSafe) {
  const std::string two =
      "title = \"T\"\n[[models]]\nname = \"a\"\nmesh = \"a.obj\"\n"
      "[[models]]\nname = \"a\"\nmesh = \"b.obj\"\n";
  EXPECT_THAT(error_of(two), HasSubstr("used by an earlier model"));
  EXPECT_THAT(error_of("title = \"T\"\n[[models]]\nname = \"../x\"\nmesh = \"a.obj\"\n"),
              HasSubstr("may only use letters"));
}

TEST(ReadKitSpec, UnreadableFile) {
  EXPECT_THROW(read_kit_spec("/nonexistent/kit.toml"), InputError);
  EXPECT_THROW(read_kit_spec(kKits), InputError);
}

TEST(ReadKitSpec, PartAndRepairPerModel) {
  const KitSpec kit = parse_kit_spec(R"(
title = "T"
[[models]]
name = "kidney"
mesh = "kidney.glb"
part = "VH_M_kidney_capsule_R"
repair = "wrap"
[[models]]
name = "b"
mesh = "b.obj"
)",
                                     "/k/kit.toml");
  ASSERT_EQ(kit.models.size(), 2u);
  EXPECT_EQ(kit.models[0].part, "VH_M_kidney_capsule_R");
  EXPECT_EQ(kit.models[0].repair, "wrap");
  EXPECT_EQ(kit.models[1].part, "");  // default: all for one part, else the largest
  EXPECT_EQ(kit.models[1].repair, "auto");
  EXPECT_THAT(error_of(std::string(kMinimal) + "repair = \"mend\"\n"),
              HasSubstr("repair must be one of auto, wrap, none"));
}
