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
  using Clock = std::chrono::steady_clock;
  // The library never prints: silence OMPL's console output (a process-wide setting).
  ompl::msg::noOutputHandler();
  PlanResult res;
  const ConfigurationChecker checker(net, o.shrink_relative);
  res.hinge_faces = checker.hinge_faces();
  const int n = checker.num_hinges();
  if (n == 0) throw InputError("", "the net has no creases to plan for");
  if (checker.flat_overlaps()) {
    res.status = PlanResult::Status::InvalidNet;
    res.note = "the flat layout overlaps";
    return res;
  }
  const std::vector<double> goal_q = checker.folded();
  if (checker.collides(goal_q.data())) {
    res.status = PlanResult::Status::InvalidNet;
    res.note = "the folded state collides (shrink too small for this mesh?)";
    return res;
  }
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed == 0 ? 1 : (o.seed & 0xffffffffu) | 1u));

  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  bounds.setLow(-std::numbers::pi + o.bound_margin_rad);
  bounds.setHigh(std::numbers::pi - o.bound_margin_rad);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  auto checks = std::make_shared<std::atomic<std::int64_t>>(0);
  ss.setStateValidityChecker([&checker, checks, n](const ob::State* s) {
    checks->fetch_add(1, std::memory_order_relaxed);
    return !checker.collides(s->as<ob::RealVectorStateSpace::StateType>()->values);
    (void)n;
  });
  const double extent = space->getMaximumExtent();
  ss.getSpaceInformation()->setStateValidityCheckingResolution(std::min(0.5, o.resolution_rad / extent));
  std::optional<SegmentCertifier> certifier;
  std::atomic<std::int64_t> segment_tests{0}, segments{0}, unknown{0};
  if (o.motion_check == PlanOptions::MotionCheck::Certified) {
    SegmentCertifyOptions so;
    so.shrink_relative = o.shrink_relative;
    so.max_pair_tests = o.max_segment_tests;
    certifier.emplace(net, so);
    const auto si0 = ss.getSpaceInformation();
    si0->setMotionValidator(
        std::make_shared<CertifiedMotionValidator>(si0, *certifier, checker, segment_tests, segments, unknown));
  }
  ob::ScopedState<> start(space), goal(space);
  for (int i = 0; i < n; ++i) {
    start[i] = 0.0;
    goal[i] = std::clamp(goal_q[i], bounds.low[i], bounds.high[i]);
  }
  ss.setStartAndGoalStates(start, goal);
  ss.setPlanner(std::make_shared<og::RRTConnect>(ss.getSpaceInformation()));
  ss.setup();
  const auto si = ss.getSpaceInformation();

  const auto t0 = Clock::now();
  bool straight = false;
  if (o.try_straight_line) {
    // The straight line from flat to folded is the linear path: with the certified motion check
    // it is decided by the path certifier (milliseconds, certify_path.hpp), unless a target angle
    // had to be clamped into the bounds (then the line is not the linear path).
    bool clamped = false;
    for (int i = 0; i < n; ++i) clamped = clamped || goal[i] != goal_q[i];
    if (certifier && !clamped)
      straight = certify_path(net, FoldPath::Linear).verdict.status == PathVerdict::Status::Free;
    else straight = si->checkMotion(start.get(), goal.get());
  }
  std::vector<std::vector<double>> frames;
  auto state_values = [n](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return std::vector<double>(v, v + n);
  };
  if (straight) {
    res.plan_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    res.status = PlanResult::Status::StraightLine;
    res.check_seconds = res.plan_seconds;
    frames = {state_values(start.get()), state_values(goal.get())};
  } else {
    const double remaining = std::chrono::duration<double>(o.stop.deadline_from(t0) - Clock::now()).count();
    ob::PlannerTerminationCondition ptc = o.stop.has_time_limit()
                                              ? ob::timedPlannerTerminationCondition(std::max(0.0, remaining))
                                              : ob::plannerNonTerminatingCondition();
    if (o.stop.cancel) {
      const CancelToken* c = o.stop.cancel;
      ptc = ob::plannerOrTerminationCondition(ptc, ob::PlannerTerminationCondition([c] { return c->cancelled(); }));
    }
    const ob::PlannerStatus st = ss.solve(ptc);
    res.plan_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    if (st == ob::PlannerStatus::EXACT_SOLUTION) {
      res.status = PlanResult::Status::Planned;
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
      for (std::size_t i = 0; i < path.getStateCount(); ++i) frames.push_back(state_values(path.getState(i)));
    } else {
      res.status = PlanResult::Status::Timeout;
      const bool cancelled = o.stop.cancelled();
      res.outcome = cancelled ? Outcome::Cancelled : Outcome::OutOfBudget;
      res.note = cancelled ? "cancelled" : "no path within the time limit";
    }
  }
  res.keyframes = std::move(frames);
  res.validity_checks = certifier ? segment_tests.load() : checks->load();
  res.segments_checked = segments.load();
  res.segments_unknown = unknown.load();
  res.foldability = res.solved() && res.plan_seconds > 0 ? std::min(1.0, res.check_seconds / res.plan_seconds) : 0.0;
  if (res.status == PlanResult::Status::StraightLine) res.foldability = 1.0;
  if (res.solved()) res.outcome = Outcome::Found;
  return res;
}

}  // namespace foldkit
