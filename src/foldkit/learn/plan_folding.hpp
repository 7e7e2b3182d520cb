// Continuous foldability with a motion planner (OMPL 1.5): the net as a tree-shaped robot with
// one revolute joint per crease, configuration space = hinge angles, start = flat (all 0),
// goal = folded (every hinge at its target). Returns the keyframes and the paper's foldability
// metric f*(N) = T_check / T_plan (Hao, Kim & Lien 2018, section 3).
//
// The straight line (the linear path) is tried first with the motion validator; when it is
// valid the plan is that line and T_plan = T_check, so f* = 1. Otherwise RRTConnect plans.
// Motion validation is certified by default: every straight segment between two configurations
// is proven collision-free by SegmentCertifier (fold/certify_segment.hpp), so a returned plan is
// free everywhere, not only at samples. MotionCheck::Sampled keeps OMPL's discrete validator
// (configurations every `resolution_rad`, L2 in angle space) for comparison — not a proof.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "foldkit/net/net.hpp"
#include "foldkit/progress.hpp"
#include "foldkit/stop.hpp"

namespace foldkit {

struct PlanOptions {
  enum class MotionCheck { Certified, Sampled };
  MotionCheck motion_check = MotionCheck::Certified;
  double resolution_rad = 0.01;                // Sampled: motion-validation step (L2 norm over hinge angles)
  std::int64_t max_segment_tests = 2'000'000;  // Certified: a segment needing more is rejected
  double shrink_relative = 1e-4;               // face shrink (configuration_checker.hpp)
  double bound_margin_rad = 0.01;              // hinges move within [-π + m, π - m]
  bool try_straight_line = true;
  bool simplify = true;  // shortcut the found path (after timing; not in T_plan)
  double simplify_time_s = 1.0;
  std::uint64_t seed = 1;  // OMPL's global RNG seed, set before every plan
  // Planner time per plan (seconds / deadline; 0: until cancelled) and cancel; budget unused.
  Stop stop = Stop::limits(10);
};

struct PlanResult {
  enum class Status { StraightLine, Planned, Timeout, InvalidNet };
  Status status = Status::Timeout;
  std::vector<int> hinge_faces;                             // face turned by each hinge (keyframe order)
  std::vector<std::vector<double>> keyframes;               // hinge-angle vectors from flat to folded (rad)
  double plan_seconds = 0;                                  // T_plan: straight-line attempt + planner
  double check_seconds = 0;                                 // T_check: validating the returned path once
  double foldability = 0;                                   // f* = T_check / T_plan (0 when no path)
  std::int64_t validity_checks = 0;                         // state checks (Sampled) or segment pair tests (Certified)
  std::int64_t segments_checked = 0, segments_unknown = 0;  // Certified: motions, and those over budget
  std::string note;
  // In the shared words: Found when solved, NotFound for an invalid net, Cancelled or
  // OutOfBudget (the time limit) for a timeout.
  Outcome outcome = Outcome::NotFound;
  bool solved() const { return status == Status::StraightLine || status == Status::Planned; }
};
const char* to_string(PlanResult::Status s);
const char* to_string(PlanOptions::MotionCheck m);
PlanOptions::MotionCheck motion_check_from_string(const std::string& s);  // "certified" | "sampled"

PlanResult plan_folding(const Net& net, const PlanOptions& options = {});

}  // namespace foldkit
