// The six organs of the founding paper's biology lessons (heart, kidney, stomach, lung, liver,
// brain) as smooth implicit shapes in mm, seen from the front: x to the viewer's right, y up,
// z towards the viewer. Each is a closed genus-0 surface, recognisable rather than anatomical.
#pragma once

#include <string>
#include <vector>

#include "signed_distance.hpp"

namespace foldkit::examples {

struct OrganShape {
  std::string name;           // file stem, e.g. "heart"
  SignedDistance distance;    // negative inside
  Vec3 inside_point;          // a point well inside (the sampling centre)
  double bounding_radius_mm;  // the shape lies within this distance of inside_point
  int target_faces;           // papercraft size (the paper's organs had 144-274 faces)
};

std::vector<OrganShape> organ_shapes();

}  // namespace foldkit::examples
