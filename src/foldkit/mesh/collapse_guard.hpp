// Internal to simplify_mesh: keeps an edge-collapse decimation free of self-intersections. It
// holds a spatial hash of the mesh's current faces; before a collapse, every triangle the
// collapse would create is tested (exactly, faces_intersect) against the other new triangles and
// against every face near it; after a collapse the faces around the surviving vertex are hashed
// again. Entries of removed or moved faces stay in their old cells and are skipped or re-tested
// with current positions, so the hash is always a superset of what a query needs. The cell size
// follows the mean edge length: the hash is rebuilt whenever the face count has halved.
//
// Input: a CGAL Surface_mesh free of self-intersections. Then, by induction over the collapses,
// so is every intermediate mesh and the result — checked on the exact same doubles.
#pragma once

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "foldkit/mesh/faces_intersect.hpp"

namespace foldkit::detail {

template <typename SurfaceMesh>
class CollapseGuard {
 public:
  using VertexIndex = typename SurfaceMesh::Vertex_index;
  using FaceIndex = typename SurfaceMesh::Face_index;

  explicit CollapseGuard(SurfaceMesh& mesh) : mesh_(mesh) { rebuild(); }

  // `new_triangles`: the link triangles of the collapse with their moving corner (index 1) at
  // `placement`, as (a, moving, b) vertex triples; `v0`, `v1`: the edge's end points.
  template <typename Triangles, typename Point>
  bool collapse_is_embedded(const Triangles& link_triangles, std::size_t skip_first, VertexIndex v0, VertexIndex v1,
                            const Point& placement) {
    fan_.clear();
    const Vec3 q{placement.x(), placement.y(), placement.z()};
    std::size_t k = 0;
    for (auto it = link_triangles.begin(); it != link_triangles.end(); ++it, ++k) {
      if (k < skip_first) continue;
      fan_.push_back(IndexedTriangle{{int(it->v0), kMovedVertex, int(it->v2)}, {point(it->v0), q, point(it->v2)}});
    }
    for (std::size_t i = 0; i < fan_.size(); ++i)
      for (std::size_t j = i + 1; j < fan_.size(); ++j)
        if (faces_intersect(fan_[i], fan_[j])) return false;
    for (const IndexedTriangle& t : fan_) {
      const Box b = box_of(t.p);
      ++stamp_now_;
      const auto lo = cell_of(b.lo), hi = cell_of(b.hi);
      for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
        for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
          for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
            auto cell = cells_.find(key(x, y, z));
            if (cell == cells_.end()) continue;
            for (std::uint32_t f : cell->second) {
              if (stamp_[f] == stamp_now_) continue;
              stamp_[f] = stamp_now_;
              const FaceIndex fi(f);
              if (mesh_.is_removed(fi)) continue;
              IndexedTriangle other;
              int c = 0;
              bool in_fan = false;
              for (VertexIndex v : CGAL::vertices_around_face(mesh_.halfedge(fi), mesh_)) {
                if (v == v0 || v == v1) in_fan = true;
                other.v[c] = int(v);
                other.p[c++] = point(v);
              }
              if (in_fan || !overlaps(b, box_of(other.p))) continue;  // a fan face is tested as its new shape
              if (faces_intersect(t, other)) return false;
            }
          }
    }
    return true;
  }

  // After the collapse: hash the faces around the surviving vertex at their new places.
  void collapsed(VertexIndex survivor, int removed_faces) {
    live_faces_ -= removed_faces;
    if (live_faces_ * 2 < faces_at_build_) {
      rebuild();
      return;
    }
    for (FaceIndex f : CGAL::faces_around_target(mesh_.halfedge(survivor), mesh_))
      if (f != SurfaceMesh::null_face()) insert(f);
  }

 private:
  static constexpr int kMovedVertex = -1;
  struct Box {
    Vec3 lo, hi;
  };

  Vec3 point(VertexIndex v) const {
    const auto& p = mesh_.point(v);
    return {p.x(), p.y(), p.z()};
  }
  static Box box_of(const std::array<Vec3, 3>& p) {
    Box b{p[0], p[0]};
    for (int k = 1; k < 3; ++k) {
      b.lo = {std::min(b.lo.x, p[k].x), std::min(b.lo.y, p[k].y), std::min(b.lo.z, p[k].z)};
      b.hi = {std::max(b.hi.x, p[k].x), std::max(b.hi.y, p[k].y), std::max(b.hi.z, p[k].z)};
    }
    return b;
  }
  static bool overlaps(const Box& a, const Box& b) {
    return a.lo.x <= b.hi.x && b.lo.x <= a.hi.x && a.lo.y <= b.hi.y && b.lo.y <= a.hi.y && a.lo.z <= b.hi.z &&
           b.lo.z <= a.hi.z;
  }
  std::array<std::int64_t, 3> cell_of(const Vec3& p) const {
    return {static_cast<std::int64_t>(std::floor(p.x / cell_)), static_cast<std::int64_t>(std::floor(p.y / cell_)),
            static_cast<std::int64_t>(std::floor(p.z / cell_))};
  }
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
    auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v) & 0x1FFFFF; };
    return m(x) | (m(y) << 21) | (m(z) << 42);
  }
  std::array<Vec3, 3> face_points(FaceIndex f) const {
    std::array<Vec3, 3> p;
    int c = 0;
    for (VertexIndex v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) p[c++] = point(v);
    return p;
  }
  void insert(FaceIndex f) {
    const Box b = box_of(face_points(f));
    const auto lo = cell_of(b.lo), hi = cell_of(b.hi);
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) cells_[key(x, y, z)].push_back(static_cast<std::uint32_t>(f));
  }
  void rebuild() {
    cells_.clear();
    double area = 0;
    live_faces_ = 0;
    for (FaceIndex f : mesh_.faces()) {
      const auto p = face_points(f);
      area += 0.5 * norm(cross(p[1] - p[0], p[2] - p[0]));
      ++live_faces_;
    }
    faces_at_build_ = live_faces_;
    // Twice the edge of an equilateral triangle of the mean area.
    const double mean_edge = std::sqrt(4.0 * area / std::max<long long>(1, live_faces_) / std::sqrt(3.0));
    cell_ = std::max(2.0 * mean_edge, 1e-12);
    stamp_.assign(mesh_.number_of_faces() + mesh_.number_of_removed_faces(), 0);
    stamp_now_ = 0;
    for (FaceIndex f : mesh_.faces()) insert(f);
  }

  SurfaceMesh& mesh_;
  double cell_ = 1;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t stamp_now_ = 0;
  long long live_faces_ = 0, faces_at_build_ = 0;
  std::vector<IndexedTriangle> fan_;
};

}  // namespace foldkit::detail
