#include "tests/support/ik_soak_check.h"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <vector>

#include "core/ik/fast_solver.h"
#include "core/ik/held_rotations.h"
#include "core/ik/ik_objective.h"

namespace marionette::testing {
namespace {

constexpr double kChangeCapRoundingDegrees = 1e-9;
constexpr double kReportedEnergyRelative = 1e-12;
constexpr double kWithinToleranceRounding = 1e-12;
constexpr int kTimingAttempts = 3;

double ThreadCpuMicroseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e6 + static_cast<double>(t.tv_nsec) * 1e-3;
}

// E at θ (#bones xzx degrees) for `setup`, evaluated as the solvers evaluate a pose: the residual
// tips' weighted squared distances (rig units²), plus the held rotations' squared residuals when
// `held_rotations` (the fast solver holds them; the seed solver does not).
double Energy(const rig::Skeleton& s, const ik::IkSetup& setup, const std::vector<Vec3>& xzx,
              bool held_rotations) {
  const ik::IkObjective objective(s, setup);
  const std::vector<Vec3> tips = objective.ResidualTips(ik::FlattenAngles(xzx));
  const double energy = objective.EnergyOfTips(tips);
  if (!held_rotations) return energy;
  return energy + ik::HeldRotationResiduals(s, setup, objective.last_transforms()).squaredNorm();
}

std::string Number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

std::string Where(int bone, int channel) {
  return "bone " + std::to_string(bone) + " channel " + std::to_string(channel);
}

void Fail(IkSoakOutcome* o, const std::string& what) {
  if (o->failure.empty()) o->failure = what;
}

// Finite, within the limits, locked bones unmoved, within the change cap (0: none).
void CheckAngles(const RandomIkProblem& p, const std::vector<Vec3>& xzx, double cap,
                 IkSoakOutcome* o) {
  const rig::Skeleton& s = p.skeleton;
  std::vector<bool> locked(static_cast<size_t>(s.size()), false);
  for (int b : p.problem.locked_bones) locked[static_cast<size_t>(b)] = true;
  for (int i = 0; i < s.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      const double v = xzx[static_cast<size_t>(i)][c];
      const double start = p.start[static_cast<size_t>(i)][c];
      if (!std::isfinite(v)) {
        ++o->non_finite;
        Fail(o, Where(i, c) + " is not finite");
      } else if (v < s.bone(i).xzx_min[c] || v > s.bone(i).xzx_max[c]) {
        ++o->limit_violations;
        Fail(o, Where(i, c) + " outside its limits");
      } else if (locked[static_cast<size_t>(i)] && v != start) {
        ++o->limit_violations;
        Fail(o, Where(i, c) + " of a locked bone moved");
      } else if (cap > 0 && std::abs(v - start) > cap + kChangeCapRoundingDegrees) {
        ++o->limit_violations;
        Fail(o, Where(i, c) + " changed by more than the cap");
      }
    }
  }
}

// The largest E with every residual within `tolerance` (rig units): (Σ w + #held) · τ².
double EnergyWithinTolerance(const ik::IkSetup& setup, bool held_rotations, double tolerance) {
  double weights = held_rotations ? static_cast<double>(setup.oriented.size()) : 0.0;
  for (double w : setup.weights) weights += w;
  return weights * tolerance * tolerance * (1 + kWithinToleranceRounding);
}

void CheckEnergy(const RandomIkProblem& p, const ik::IkResult& result, bool held_rotations,
                 double tolerance, IkSoakOutcome* o) {
  const ik::IkSetup setup = ik::ResolveIkProblem(p.skeleton, p.problem, p.start);
  o->start_energy = Energy(p.skeleton, setup, p.start, held_rotations);
  o->result_energy = Energy(p.skeleton, setup, result.xzx, held_rotations);
  if (o->result_energy > o->start_energy &&
      o->result_energy <= EnergyWithinTolerance(setup, held_rotations, tolerance)) {
    o->rose_within_tolerance = true;
  } else if (!(o->result_energy <= o->start_energy)) {  // NaN counts as an increase
    o->energy_increased = true;
    Fail(o, "energy rose from " + Number(o->start_energy) + " to " + Number(o->result_energy));
  }
  const double scale = std::max(std::abs(o->result_energy), std::abs(result.energy));
  if (!(std::abs(result.energy - o->result_energy) <= kReportedEnergyRelative * scale)) {
    o->energy_misreported = true;
    Fail(o, "reported energy " + Number(result.energy) + " but E(result) is " +
                Number(o->result_energy));
  }
}

// Runs `solve` timed, then the checks; `tolerance` is the solver's (rig units).
IkSoakOutcome Soak(const RandomIkProblem& p, double budget, double cap, bool held_rotations,
                   double tolerance, const std::function<ik::IkResult()>& solve) {
  IkSoakOutcome o;
  o.index = p.index;
  o.bones = p.skeleton.size();
  o.budget_microseconds = budget;
  const double cpu_before = ThreadCpuMicroseconds();
  const auto wall_before = std::chrono::steady_clock::now();
  const ik::IkResult result = solve();
  const auto wall_after = std::chrono::steady_clock::now();
  o.cpu_microseconds = ThreadCpuMicroseconds() - cpu_before;
  o.wall_microseconds = std::chrono::duration<double, std::micro>(wall_after - wall_before).count();
  o.stop_reason = result.stop_reason;
  if (result.xzx.size() != p.start.size()) {
    o.non_finite = 1;
    Fail(&o, "result has " + std::to_string(result.xzx.size()) + " bones");
    return o;
  }
  CheckAngles(p, result.xzx, cap, &o);
  CheckEnergy(p, result, held_rotations, tolerance, &o);
  return o;
}

// A re-solve's failed checks count too.
void MergeChecks(const IkSoakOutcome& again, IkSoakOutcome* o) {
  o->non_finite = std::max(o->non_finite, again.non_finite);
  o->limit_violations = std::max(o->limit_violations, again.limit_violations);
  o->energy_increased = o->energy_increased || again.energy_increased;
  o->energy_misreported = o->energy_misreported || again.energy_misreported;
  Fail(o, again.failure);
}

}  // namespace

IkSoakOutcome SoakFastSolver(const RandomIkProblem& p, double retime_above_microseconds) {
  const double tolerance =
      p.options.tolerance >= 0 ? p.options.tolerance : 1e-6 * p.skeleton.RestSize();
  const double budget = p.options.max_microseconds;
  const auto soak = [&p, budget, tolerance] {
    return Soak(p, budget, p.options.max_change_degrees, true, tolerance,
                [&p] { return ik::SolveFast(p.skeleton, p.problem, p.start, p.options); });
  };
  IkSoakOutcome o = soak();
  o.least_cpu_microseconds = o.cpu_microseconds;
  while (budget > 0 && o.least_cpu_microseconds - budget > retime_above_microseconds &&
         o.timing_attempts < kTimingAttempts) {
    const IkSoakOutcome again = soak();
    ++o.timing_attempts;
    o.least_cpu_microseconds = std::min(o.least_cpu_microseconds, again.cpu_microseconds);
    MergeChecks(again, &o);
  }
  return o;
}

IkSoakOutcome SoakSeedSolver(const RandomIkProblem& p, const ik::SeedSolverOptions& options) {
  return Soak(p, 0.0, 0.0, false, options.tolerance,
              [&p, &options] { return ik::SolveSeed(p.skeleton, p.problem, p.start, options); });
}

}  // namespace marionette::testing
