#include "foldkit/learn/plan_folding.hpp"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include <ompl/base/MotionValidator.h>

#include "foldkit/error.hpp"
#include "foldkit/fold/certify_path.hpp"
#include "foldkit/fold/certify_segment.hpp"
#include "foldkit/learn/configuration_checker.hpp"

namespace foldkit {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL motion validator that proves each straight segment in angle space free (a planner that
// only samples segments can return a path that passes through a thin collision).
class CertifiedMotionValidator : public ob::MotionValidator {
 public:
  CertifiedMotionValidator(const ob::SpaceInformationPtr& si, const SegmentCertifier& certifier,
                           const ConfigurationChecker& states, std::atomic<std::int64_t>& tests,
                           std::atomic<std::int64_t>& segments, std::atomic<std::int64_t>& unknown)
      : ob::MotionValidator(si), certifier_(certifier), states_(states), tests_(tests), segments_(segments),
        unknown_(unknown) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    // Most motions RRTConnect tries collide: a few state checks in bisection order (the end
    // first) reject those cheaply — a sampled collision is a real one — and only motions that
    // pass them are certified.
    const double* a = s1->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ob::RealVectorStateSpace::StateType>()->values;
    thread_local std::vector<double> q;
    q.resize(certifier_.num_hinges());
    for (const double s : {1.0, 0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875}) {
      for (size_t i = 0; i < q.size(); ++i) q[i] = a[i] + s * (b[i] - a[i]);
      if (states_.collides(q.data())) {
        ++invalid_;
        return false;
      }
    }
    return check(s1, s2).status == SegmentVerdict::Status::Free;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    const SegmentVerdict v = check(s1, s2);
    if (v.status == SegmentVerdict::Status::Free) return true;
    // Everything before v.s is proven free; step back a little from where the check stopped.
    last_valid.second = std::max(0.0, v.s * 0.99);
    if (last_valid.first) si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    return false;
  }

 private:
  SegmentVerdict check(const ob::State* s1, const ob::State* s2) const {
    const SegmentVerdict v = certifier_.certify(s1->as<ob::RealVectorStateSpace::StateType>()->values,
                                                s2->as<ob::RealVectorStateSpace::StateType>()->values);
    tests_.fetch_add(v.pair_tests, std::memory_order_relaxed);
    segments_.fetch_add(1, std::memory_order_relaxed);
    if (v.status == SegmentVerdict::Status::Unknown) unknown_.fetch_add(1, std::memory_order_relaxed);
    if (v.status == SegmentVerdict::Status::Free) ++valid_;
    else ++invalid_;
    return v;
  }
  const SegmentCertifier& certifier_;
  const ConfigurationChecker& states_;
  std::atomic<std::int64_t>& tests_;
  std::atomic<std::int64_t>& segments_;
  std::atomic<std::int64_t>& unknown_;
};

using Clock = std::chrono::steady_clock;

// Counters of the certified motion checks (CertifiedMotionValidator).
struct MotionCounts {
  std::atomic<std::int64_t> tests{0}, segments{0}, unknown{0};
};

PlanResult invalid_net(PlanResult res, const char* note) {
  res.status = PlanResult::Status::InvalidNet;
  res.note = note;
  return res;
}

// One angle per hinge, each within (-pi, pi) less the margin.
std::shared_ptr<ob::RealVectorStateSpace> angle_space(int n, double margin_rad) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  bounds.setLow(-std::numbers::pi + margin_rad);
  bounds.setHigh(std::numbers::pi - margin_rad);
  space->setBounds(bounds);
  return space;
}

// States are valid when they do not collide (counted in `checks`); motions are sampled at the
// resolution unless a motion validator is set.
void check_states(og::SimpleSetup& ss, const ob::StateSpace& space, const ConfigurationChecker& checker,
                  const std::shared_ptr<std::atomic<std::int64_t>>& checks, double resolution_rad) {
  ss.setStateValidityChecker([&checker, checks](const ob::State* s) {
    checks->fetch_add(1, std::memory_order_relaxed);
    return !checker.collides(s->as<ob::RealVectorStateSpace::StateType>()->values);
  });
  const double extent = space.getMaximumExtent();
  ss.getSpaceInformation()->setStateValidityCheckingResolution(std::min(0.5, resolution_rad / extent));
}

// Motions proven free by the segment certifier (built into `certifier`) instead of sampled.
void certify_motions(og::SimpleSetup& ss, const Net& net, const ConfigurationChecker& checker, const PlanOptions& o,
                     std::optional<SegmentCertifier>& certifier, MotionCounts& counts) {
  SegmentCertifyOptions so;
  so.shrink_relative = o.shrink_relative;
  so.max_pair_tests = o.max_segment_tests;
  certifier.emplace(net, so);
  const auto si = ss.getSpaceInformation();
  si->setMotionValidator(std::make_shared<CertifiedMotionValidator>(si, *certifier, checker, counts.tests,
                                                                    counts.segments, counts.unknown));
}

// Whether the straight line from flat to folded is free. With the certified motion check it is
// the linear path, decided by the path certifier (milliseconds, certify_path.hpp), unless a
// target angle had to be clamped into the bounds (then the line is not the linear path).
bool straight_line_free(const Net& net, bool certified, const ob::SpaceInformation& si, const ob::ScopedState<>& start,
                        const ob::ScopedState<>& goal, const std::vector<double>& goal_q, int n) {
  bool clamped = false;
  for (int i = 0; i < n; ++i) clamped = clamped || goal[i] != goal_q[i];
  if (certified && !clamped) return certify_path(net, FoldPath::Linear).verdict.status == PathVerdict::Status::Free;
  return si.checkMotion(start.get(), goal.get());
}

std::vector<double> state_values(const ob::State* s, int n) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return std::vector<double>(v, v + n);
}

// Ends the planner at the time limit (counted from t0) or on cancelling, else never.
ob::PlannerTerminationCondition termination(const PlanOptions& o, Clock::time_point t0) {
  const double remaining = std::chrono::duration<double>(o.stop.deadline_from(t0) - Clock::now()).count();
  ob::PlannerTerminationCondition ptc = o.stop.has_time_limit()
                                            ? ob::timedPlannerTerminationCondition(std::max(0.0, remaining))
                                            : ob::plannerNonTerminatingCondition();
  if (o.stop.cancel) {
    const CancelToken* c = o.stop.cancel;
    ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([c] { return c->cancelled(); }));
  }
  return ptc;
}

// Runs the planner (started at t0): res gets the status, times and the path's states as frames.
void run_planner(og::SimpleSetup& ss, const PlanOptions& o, Clock::time_point t0, int n, PlanResult& res,
                 std::vector<std::vector<double>>& frames) {
  const ob::PlannerStatus st = ss.solve(termination(o, t0));
  res.plan_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    res.status = PlanResult::Status::Timeout;
    const bool cancelled = o.stop.cancelled();
    res.outcome = cancelled ? Outcome::Cancelled : Outcome::OutOfBudget;
    res.note = cancelled ? "cancelled" : "no path within the time limit";
    return;
  }
  res.status = PlanResult::Status::Planned;
  const auto si = ss.getSpaceInformation();
  og::PathGeometric& path = ss.getSolutionPath();
  if (o.simplify) {
    og::PathSimplifier simp(si);
    simp.simplify(path, o.simplify_time_s);
  }
  // T_check: validate the returned path once, segment by segment.
  const auto c0 = Clock::now();
  bool ok = true;
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    ok = ok && si->checkMotion(path.getState(i), path.getState(i + 1));
  res.check_seconds = std::chrono::duration<double>(Clock::now() - c0).count();
  if (!ok) res.note = "simplified path failed re-validation";
  for (std::size_t i = 0; i < path.getStateCount(); ++i) frames.push_back(state_values(path.getState(i), n));
}

}  // namespace

const char* to_string(PlanOptions::MotionCheck m) {
  return m == PlanOptions::MotionCheck::Certified ? "certified" : "sampled";
}

PlanOptions::MotionCheck motion_check_from_string(const std::string& s) {
  if (s == "certified") return PlanOptions::MotionCheck::Certified;
  if (s == "sampled") return PlanOptions::MotionCheck::Sampled;
  throw UsageError("motion check must be 'certified' or 'sampled', not '" + s + "'");
}

const char* to_string(PlanResult::Status s) {
  switch (s) {
    case PlanResult::Status::StraightLine: return "straight-line";
    case PlanResult::Status::Planned: return "planned";
    case PlanResult::Status::Timeout: return "timeout";
    case PlanResult::Status::InvalidNet: return "invalid-net";
  }
  return "?";
}

PlanResult plan_folding(const Net& net, const PlanOptions& o) {
  // The library never prints: silence OMPL's console output (a process-wide setting).
  ompl::msg::noOutputHandler();
  PlanResult res;
  const ConfigurationChecker checker(net, o.shrink_relative);
  res.hinge_faces = checker.hinge_faces();
  const int n = checker.num_hinges();
  if (n == 0) throw InputError("", "the net has no creases to plan for");
  if (checker.flat_overlaps()) return invalid_net(std::move(res), "the flat layout overlaps");
  const std::vector<double> goal_q = checker.folded();
  if (checker.collides(goal_q.data()))
    return invalid_net(std::move(res), "the folded state collides (shrink too small for this mesh?)");
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed == 0 ? 1 : (o.seed & 0xffffffffu) | 1u));

  const auto space = angle_space(n, o.bound_margin_rad);
  og::SimpleSetup ss(space);
  auto checks = std::make_shared<std::atomic<std::int64_t>>(0);
  check_states(ss, *space, checker, checks, o.resolution_rad);
  std::optional<SegmentCertifier> certifier;
  MotionCounts counts;
  if (o.motion_check == PlanOptions::MotionCheck::Certified) certify_motions(ss, net, checker, o, certifier, counts);
  const ob::RealVectorBounds& bounds = space->getBounds();
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < n; ++i) {
    start[i] = 0.0;
    goal[i] = std::clamp(goal_q[i], bounds.low[i], bounds.high[i]);
  }
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ss.setup();

  const auto t0 = Clock::now();
  std::vector<std::vector<double>> frames;
  if (o.try_straight_line &&
      straight_line_free(net, certifier.has_value(), *ss.getSpaceInformation(), start, goal, goal_q, n)) {
    res.plan_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    res.status = PlanResult::Status::StraightLine;
    res.check_seconds = res.plan_seconds;
    frames = {state_values(start.get(), n), state_values(goal.get(), n)};
  } else {
    run_planner(ss, o, t0, n, res, frames);
  }
  res.keyframes = std::move(frames);
  res.validity_checks = certifier ? counts.tests.load() : checks->load();
  res.segments_checked = counts.segments.load();
  res.segments_unknown = counts.unknown.load();
  res.foldability = res.solved() && res.plan_seconds > 0 ? std::min(1.0, res.check_seconds / res.plan_seconds) : 0.0;
  if (res.status == PlanResult::Status::StraightLine) res.foldability = 1.0;
  if (res.solved()) res.outcome = Outcome::Found;
  return res;
}

}  // namespace foldkit
