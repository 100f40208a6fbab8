// Perf tier: OMPL's asymptotically optimal sampling planners, RRT* and PRM*, each given the
// whole 66.7 ms replanning budget, on the same maps and problems as bench_planning, with the
// same cost (eq. 6 travel time per motion) and an exact motion validator (planning::enters).
// Reports their solve time, success rate and travelling-time ratio against Taut's plan.
#include <benchmark/benchmark.h>

#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <random>

#include "common/planning/planner.hpp"
#include "common/vehicle/velocity_triangle.hpp"
#include "tests/support/planning_maps.hpp"

namespace {
using namespace taut;
namespace ob = ompl::base;
namespace og = ompl::geometric;

double travel(const planning::Problem& pr, double ax, double ay, double bx, double by) {
  const double len = std::hypot(bx - ax, by - ay);
  return vehicle::travel_time(len, pr.c_u_mps, pr.c_v_mps,
                              pr.psi_c_rad - std::atan2(by - ay, bx - ax));
}

// Eq. (6) travel time as the motion cost.
class TravelTime : public ob::OptimizationObjective {
 public:
  TravelTime(const ob::SpaceInformationPtr& si, const planning::Problem& pr)
      : ob::OptimizationObjective(si), pr_(pr) {}
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    const auto* p = a->as<ob::RealVectorStateSpace::StateType>();
    const auto* q = b->as<ob::RealVectorStateSpace::StateType>();
    return ob::Cost(travel(pr_, p->values[0], p->values[1], q->values[0], q->values[1]));
  }

 private:
  const planning::Problem& pr_;
};

class ExactMotions : public ob::MotionValidator {
 public:
  ExactMotions(const ob::SpaceInformationPtr& si, const planning::Problem& pr)
      : ob::MotionValidator(si), pr_(pr) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const auto* p = a->as<ob::RealVectorStateSpace::StateType>();
    const auto* q = b->as<ob::RealVectorStateSpace::StateType>();
    return !planning::enters(pr_.cb, {p->values[0], p->values[1]}, {q->values[0], q->values[1]});
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>&) const override {
    return checkMotion(a, b);
  }

 private:
  const planning::Problem& pr_;
};

template <class P>
void BM_Ompl(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  const test::Map& m = test::map_for(static_cast<int>(state.range(0)));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> y(-250, 250);
  double ratio_sum = 0, worst = 0, time_sum = 0;
  int solved = 0, runs = 0;
  for (auto _ : state) {
    planning::Problem pr;
    pr.cb = m.cb;
    pr.start = {0, y(rng)};
    pr.goal = {1200, y(rng)};
    pr.c_v_mps = 0.5144;
    pr.psi_c_rad = 3.14159265358979;
    planning::Planner taut;
    const double taut_cost = taut.plan(pr).cost_s;

    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    ob::RealVectorBounds b(2);
    b.setLow(0, -50);
    b.setHigh(0, 1250);
    b.setLow(1, -350);
    b.setHigh(1, 350);
    space->setBounds(b);
    og::SimpleSetup ss(space);
    auto si = ss.getSpaceInformation();
    ss.setStateValidityChecker([&](const ob::State* s) {
      const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
      const geometry::Point p(v->values[0], v->values[1]);
      for (const auto& poly : pr.cb) {
        if (boost::geometry::within(p, poly)) return false;
      }
      return true;
    });
    si->setMotionValidator(std::make_shared<ExactMotions>(si, pr));
    ob::ScopedState<> start(space), goal(space);
    start[0] = pr.start.x();
    start[1] = pr.start.y();
    goal[0] = pr.goal.x();
    goal[1] = pr.goal.y();
    ss.setStartAndGoalStates(start, goal, 1.0);
    auto objective = std::make_shared<TravelTime>(si, pr);
    ss.setOptimizationObjective(objective);
    ss.setPlanner(std::make_shared<P>(si));
    const auto t0 = std::chrono::steady_clock::now();
    const auto status = ss.solve(0.0667);
    time_sum += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++runs;
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      const auto& path = ss.getSolutionPath();
      double cost = 0;
      for (unsigned i = 0; i + 1 < static_cast<unsigned>(path.getStateCount()); ++i) {
        const auto* p = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
        const auto* q = path.getState(i + 1)->as<ob::RealVectorStateSpace::StateType>();
        cost += travel(pr, p->values[0], p->values[1], q->values[0], q->values[1]);
      }
      const double r = cost / taut_cost;
      ratio_sum += r;
      worst = std::max(worst, r);
      ++solved;
    }
  }
  state.counters["solved_fraction"] = static_cast<double>(solved) / runs;
  state.counters["mean_cost_ratio_vs_taut"] = solved ? ratio_sum / solved : 0.0;
  state.counters["max_cost_ratio_vs_taut"] = worst;
  state.counters["mean_solve_ms"] = 1e3 * time_sum / runs;
  state.counters["cb_vertices"] = static_cast<double>(m.vertices);
}
BENCHMARK_TEMPLATE(BM_Ompl, og::RRTstar)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK_TEMPLATE(BM_Ompl, og::PRMstar)
    ->Arg(100)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

}  // namespace

BENCHMARK_MAIN();
