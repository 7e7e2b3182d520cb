#include "foldkit/mesh/winding_number.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "foldkit/mesh/shape_generators.hpp"

namespace foldkit {
namespace {

TEST(WindingNumber, IsOneInsideZeroOutsideAndFlipsWithTheOrientation) {
  const TriangleMesh sphere = make_icosphere(3, 30.0);
  for (const Vec3 p : {Vec3{0, 0, 0}, Vec3{25, 0, 0}, Vec3{-10, 12, 14}})
    EXPECT_NEAR(winding_number(sphere, p), 1.0, 1e-6) << p.x << " " << p.y << " " << p.z;
  // Outside the sphere, inside its bounding box (the corner) and far away.
  for (const Vec3 p : {Vec3{22, 22, 22}, Vec3{0, 0, 31}, Vec3{500, -300, 20}})
    EXPECT_NEAR(winding_number(sphere, p), 0.0, 1e-6) << p.x << " " << p.y << " " << p.z;
  TriangleMesh inward = sphere;
  for (Face& f : inward.faces) std::swap(f[1], f[2]);
  EXPECT_NEAR(winding_number(inward, Vec3{0, 0, 0}), -1.0, 1e-6);
}

TEST(WindingNumber, DegradesGracefullyOnAHole) {
  // An icosphere missing a few faces still reads as mostly inside near its centre.
  TriangleMesh open = make_icosphere(3, 30.0);
  open.faces.resize(open.faces.size() - 6);
  const double w = winding_number(open, Vec3{0, 0, 0});
  EXPECT_GT(w, 0.9);
  EXPECT_LT(w, 1.0);
}

}  // namespace
}  // namespace foldkit
