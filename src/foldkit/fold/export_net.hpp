// Exports that other tools open: the FOLD format (.fold, the origami community's interchange
// format; Origami Simulator reads it) and a glTF 2.0 animation of the folding path (one node per
// face, rotation + translation keyframes) that any glTF viewer plays.
#pragma once

#include <string>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/net/net.hpp"

namespace foldkit {

// FOLD 1.1 crease pattern of the flat layout: vertices_coords (mm, 2D), faces_vertices,
// edges_vertices, edges_assignment (M / V / F for creases, B for cut edges) and edges_foldAngle
// (degrees, FOLD sign: positive valley), plus the folded 3D state as a second frame.
std::string net_to_fold(const Net& net);

struct AnimationOptions {
  FoldPath path = FoldPath::Linear;
  int frames = 60;       // keyframes from flat (t = 0) to folded (t = 1)
  double seconds = 4.0;  // animation length
};

// A self-contained glTF (JSON with an embedded base64 buffer).
std::string net_to_gltf_animation(const Net& net, const AnimationOptions& options = {});

}  // namespace foldkit
