// The bundled example meshes: they must be exactly what tools/make_examples generates (so the
// committed files are reproducible from the project's own code) and papercraft-ready.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "foldkit/io/atomic_file.hpp"
#include "foldkit/mesh/mesh_topology.hpp"

namespace fs = std::filesystem;
using namespace foldkit;

namespace {

const std::string kExamples = std::string(FOLDKIT_SOURCE_DIR) + "/examples";
const char* const kOrgans[] = {"heart", "kidney", "stomach", "lung", "liver", "brain"};
const char* const kSolids[] = {"tetrahedron", "cube", "octahedron", "icosahedron", "dodecahedron", "l-shape", "star"};

// Reads the generator's own OBJ/OFF output (triangles only, '#' comments). The project's
// load_mesh is not used so this test checks the files independently of the loader.
TriangleMesh read_example(const std::string& path) {
  std::istringstream in(read_file(path));
  TriangleMesh mesh;
  std::string line;
  const bool off = path.size() > 4 && path.substr(path.size() - 4) == ".off";
  int nv = -1, nf = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line == "OFF") continue;
    std::istringstream ls(line);
    if (off) {
      if (nv < 0) {
        ls >> nv >> nf;
      } else if (mesh.num_vertices() < nv) {
        Vec3 p;
        ls >> p.x >> p.y >> p.z;
        mesh.vertices.push_back(p);
      } else {
        int n = 0;
        Face f{};
        ls >> n >> f[0] >> f[1] >> f[2];
        EXPECT_EQ(n, 3) << path;
        mesh.faces.push_back(f);
      }
    } else {
      std::string tag;
      ls >> tag;
      if (tag == "v") {
        Vec3 p;
        ls >> p.x >> p.y >> p.z;
        mesh.vertices.push_back(p);
      } else if (tag == "f") {
        Face f{};
        ls >> f[0] >> f[1] >> f[2];
        for (int& v : f) --v;
        mesh.faces.push_back(f);
      }
    }
  }
  if (off) {
    EXPECT_EQ(mesh.num_faces(), nf) << path;
  }
  return mesh;
}

double signed_volume(const TriangleMesh& m) {
  double v = 0;
  for (const Face& f : m.faces) v += dot(m.vertices[f[0]], cross(m.vertices[f[1]], m.vertices[f[2]])) / 6.0;
  return v;
}

double min_angle_deg(const TriangleMesh& m) {
  double worst = 180;
  for (const Face& f : m.faces)
    for (int k = 0; k < 3; ++k) {
      const Vec3 a = m.vertices[f[k]], b = m.vertices[f[(k + 1) % 3]], c = m.vertices[f[(k + 2) % 3]];
      const double cosang = dot(normalized(b - a), normalized(c - a));
      worst = std::min(worst, std::acos(std::clamp(cosang, -1.0, 1.0)) * 180 / M_PI);
    }
  return worst;
}

double max_extent(const TriangleMesh& m) {
  Vec3 lo = m.vertices[0], hi = lo;
  for (const Vec3& p : m.vertices) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  return std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
}

// Closed, oriented, genus 0 and facing outwards.
void expect_closed_sphere(const TriangleMesh& mesh, const std::string& where) {
  MeshTopology topo;
  ASSERT_NO_THROW(topo = build_topology(mesh, where)) << where;
  EXPECT_EQ(mesh.num_vertices() - topo.num_edges() + mesh.num_faces(), 2) << where << " genus";
  EXPECT_GT(signed_volume(mesh), 0) << where << " faces point inwards";
}

}  // namespace

TEST(ExampleMeshes, OrgansArePapercraftReady) {
  for (const char* name : kOrgans) {
    const std::string path = kExamples + "/organs/" + name + ".obj";
    const TriangleMesh mesh = read_example(path);
    expect_closed_sphere(mesh, path);
    EXPECT_GE(mesh.num_faces(), 150) << path;
    EXPECT_LE(mesh.num_faces(), 280) << path;
    EXPECT_GT(min_angle_deg(mesh), 15.0) << path;
    EXPECT_GE(max_extent(mesh), 60.0) << path;
    EXPECT_LE(max_extent(mesh), 130.0) << path;
  }
}

TEST(ExampleMeshes, GeometrySolidsHaveTheirFaceCounts) {
  const int faces[] = {4, 12, 8, 20, 36, 28, 24};
  for (int i = 0; i < 7; ++i) {
    const std::string path = kExamples + "/geometry/" + kSolids[i] + ".off";
    const TriangleMesh mesh = read_example(path);
    expect_closed_sphere(mesh, path);
    EXPECT_EQ(mesh.num_faces(), faces[i]) << path;
  }
}

#ifdef FOLDKIT_MAKE_EXAMPLES
TEST(ExampleMeshes, RegenerateIdentically) {
  const fs::path out = fs::temp_directory_path() / ("foldkit-examples-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string command =
      std::string("\"") + FOLDKIT_MAKE_EXAMPLES + "\" --out \"" + out.string() + "\" > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  int compared = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), out);
    const fs::path committed = fs::path(kExamples) / relative;
    ASSERT_TRUE(fs::exists(committed)) << committed << " is generated but not committed";
    EXPECT_EQ(read_file(entry.path().string()), read_file(committed.string()))
        << relative << " differs from what tools/make_examples generates";
    ++compared;
  }
  EXPECT_EQ(compared, 15);  // 6 organs, 9 solids (incl. the moneybox-48 and fish-96 benchmark models)
  fs::remove_all(out);
}
#endif
