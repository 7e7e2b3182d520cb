// Collision test of a net at an arbitrary vector of hinge angles (a configuration of the
// articulated net), for the motion planner: the linear/uniform poses of ArticulatedNet
// generalised to independent hinges. Faces are tested as triangles shrunk inwards (as the path
// certifier does for faces that meet at t = 1), so faces that only touch along a shared net
// vertex or a closing cut edge do not count; hinge neighbours are never tested (they can only
// meet at ±π, outside the planner's bounds).
#pragma once

#include <vector>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

class ConfigurationChecker {
 public:
  // `shrink_relative`: inward offset as a fraction of the mesh's bounding-box diagonal.
  explicit ConfigurationChecker(const Net& net, double shrink_relative = 1e-4);

  int num_hinges() const { return static_cast<int>(hinge_face_.size()); }
  // Face turned by hinge i (every non-root face, in face order).
  const std::vector<int>& hinge_faces() const { return hinge_face_; }
  // Folded configuration: the target angle of every hinge.
  std::vector<double> folded() const;
  // Pose at configuration q (one angle per hinge, 0 = flat): one rigid motion per face.
  void pose(const double* q, std::vector<Rigid>& out) const;
  // True when two non-adjacent faces intersect at q. The all-zero (flat) configuration is
  // decided by the exact 2D overlap test instead, where 3D tests are ill-conditioned.
  bool collides(const double* q) const;
  bool flat_overlaps() const { return flat_overlaps_; }

 private:
  ArticulatedNet an_;
  std::vector<int> hinge_face_, hinge_of_face_;
  bool flat_overlaps_ = false;
};

}  // namespace foldkit
