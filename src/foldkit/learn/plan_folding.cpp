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

#include "foldkit/error.hpp"
#include "foldkit/learn/configuration_checker.hpp"

namespace foldkit {

namespace ob = ompl::base;
namespace og = ompl::geometric;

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
  if (o.try_straight_line) straight = si->checkMotion(start.get(), goal.get());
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
    const double remaining = o.time_limit_s - std::chrono::duration<double>(Clock::now() - t0).count();
    ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(std::max(0.0, remaining));
    if (o.cancel) {
      const CancelToken* c = o.cancel;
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
      res.note = o.cancel && o.cancel->cancelled() ? "cancelled" : "no path within the time limit";
    }
  }
  res.keyframes = std::move(frames);
  res.validity_checks = checks->load();
  res.foldability = res.solved() && res.plan_seconds > 0 ? std::min(1.0, res.check_seconds / res.plan_seconds) : 0.0;
  if (res.status == PlanResult::Status::StraightLine) res.foldability = 1.0;
  return res;
}

}  // namespace foldkit
