// Rigid-body simulation of folding a net with Bullet: every face a thin prism, every crease a
// motor-driven revolute joint limited at its target angle, starting from the flat layout. Each
// piece is one btMultiBody (Featherstone, reduced coordinates: the tree cannot come apart).
// Bullet's own collision detection reports contacts between faces (see docs/simulate.md).
// Unlike certify_path this is a physical experiment, not a proof: it samples the motion at the
// simulation steps and models paper thickness.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "foldkit/fold/articulated_net.hpp"
#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

// How Bullet solves each step's motor and limit rows (see docs/simulate.md).
enum class SimSolver {
  Exact,      // btMultiBodyMLCPConstraintSolver with Dantzig's LCP method: the motors track exactly
  Iterative,  // btMultiBodyConstraintSolver (sequential impulse): lags on large trees
};
const char* to_string(SimSolver s);
SimSolver sim_solver_from_string(const std::string& s);  // "exact" | "iterative"

struct SimulateOptions {
  // Uniform: every hinge turns at the same speed and stops at its limit. Linear: speeds
  // proportional to the target angles, so that every hinge finishes at the same step.
  FoldPath control = FoldPath::Uniform;
  double thickness_mm = 0.1;       // paper thickness: each face is a prism this thick
  double density_g_per_cm3 = 0.8;  // 80 g/m^2 office paper is ~0.1 mm and ~0.8 g/cm^3
  int steps = 600;                 // simulation steps (fixed time step below)
  double time_step_s = 1.0 / 240.0;
  int substeps = 2;  // Bullet steps per simulation step (closer tracking)
  // Largest motor impulse per Bullet step, in units of (inertia of the hinge's subtree about
  // its axis) x (the fastest reference speed). The inertia is measured in the flat pose and the
  // other hinges' motion loads each motor too: at 10, hinges of some certified 128-face nets
  // fell 15-170 degrees behind their reference (bunny-128, uniform, 150 and 600 steps); 20
  // already held them, 40 leaves room.
  double motor_strength = 40;
  // The motors reach the targets after this fraction of the steps; the rest lets them settle.
  double fold_fraction = 0.75;
  // All hinges share one clock tau(t); with smooth_start_stop tau eases in and out (zero speed
  // at both ends), so the motion follows the same path with no jolt. Hinges that stop early
  // (uniform control) still stop at their limits at full speed.
  bool smooth_start_stop = true;
  SimSolver solver = SimSolver::Exact;
  int solver_iterations = 150;   // sequential-impulse iterations per Bullet step (Iterative solver)
  int fallback_iterations = 20;  // the same in steps where the Exact solver's LCP fails
  // The joint limits are [min(0, theta), max(0, theta)] widened by this much on both sides
  // (a limit row that becomes active next to the joint's motor row makes the LCP singular).
  double limit_slack_deg = 1.0;
  bool gravity = false;  // -z gravity (9.81 m/s^2) when true
  // A hinge "reached" its target when within this many degrees.
  double angle_tolerance_deg = 1.0;
  // Two faces are in contact when their prisms overlap deeper than this (mm); touching (gap 0)
  // is not contact. <= 0 picks half the thickness.
  double contact_depth_mm = -1;
  // Contacts between faces that share a mesh vertex are ignored within this distance (mm) of
  // the shared vertices / edge on both faces; <= 0 picks max(5 * thickness, 1% of the mesh's
  // bounding-box diagonal). See docs/simulate.md.
  double ignore_radius_mm = -1;
  int keyframe_every = 5;  // one animation keyframe every this many steps
  ProgressCallback progress;
  Stop stop;  // checked before each step: cancel (Cancelled), seconds / deadline (OutOfBudget); budget unused
};

struct SimContact {
  int face_a = -1, face_b = -1;  // face_a < face_b
  int step = -1;                 // first step at which they were in contact
  double depth_mm = 0;           // how deep the prisms overlapped then
  Vec3 point;                    // contact point (mm, world)
};

struct SimulationResult {
  // Found: every step simulated (whether or not it reached the folded state); Cancelled /
  // OutOfBudget: options.stop ended it (the steps so far). The summary file says "completed" for Found.
  Outcome status = Outcome::Found;
  int steps = 0;  // steps simulated
  double time_step_s = 0;
  // Hinges: one per non-root face, in face order; angles in the net's fold convention.
  std::vector<int> hinge_face;
  std::vector<double> target_deg;              // per hinge
  std::vector<std::vector<double>> angle_deg;  // [step 0..steps][hinge]
  // Animation: face poses (mesh coordinates -> world, mm) every keyframe_every steps and at the end.
  std::vector<int> keyframe_step;
  std::vector<std::vector<Rigid>> keyframe_pose;
  bool reached_folded = false;     // every hinge within angle_tolerance_deg at the end
  double max_angle_error_deg = 0;  // at the last step
  // Largest distance (mm) of a face corner at the end from its place in the folded model.
  double max_vertex_error_mm = 0;
  // Largest distance (mm) of a face corner, over the keyframes, from where the ideal kinematic
  // path (ArticulatedNet::pose of the same control at the same clock) puts it: how closely the
  // motors track the path the certifier checks.
  double max_path_deviation_mm = 0;
  std::optional<SimContact> first_contact;
  std::vector<SimContact> contacts;  // first contact of every distinct pair, in order found
  double ignore_radius_mm = 0;       // the radius actually used
  double contact_depth_mm = 0;       // the depth threshold actually used
  double total_mass_g = 0;
  // Bullet steps in which the exact solver's LCP failed and Bullet fell back to sequential
  // impulse for that step.
  int solver_fallbacks = 0;
  double seconds = 0;  // wall time
};

// Throws InputError when the net has no faces or its hinges cannot be built.
SimulationResult simulate_net(const Net& net, const SimulateOptions& options = {});

}  // namespace foldkit
