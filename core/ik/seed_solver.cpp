#include "core/ik/seed_solver.h"

#include <chrono>

#include "core/ik/ik_objective.h"

namespace marionette::ik {
namespace {

Eigen::VectorXd Project(const Eigen::VectorXd& theta, const IkSetup& setup) {
  return theta.cwiseMax(setup.lower).cwiseMin(setup.upper);
}

// Largest distance of a residual tip from its target.
double WorstDistance(const IkObjective& objective, const Eigen::VectorXd& theta) {
  const std::vector<Vec3> tips = objective.ResidualTips(theta);
  double worst = 0;
  for (size_t k = 0; k < tips.size(); ++k) {
    worst = std::max(worst, (tips[k] - objective.setup().targets[k]).norm());
  }
  return worst;
}

// One line search from θ along −g. Returns false when no σ ≥ σ_min decreases E.
bool LineSearchStep(const IkObjective& objective, const Eigen::VectorXd& gradient, double energy,
                    const SeedSolverOptions& options, Eigen::VectorXd* theta, double* new_energy) {
  for (double sigma = options.sigma_max; sigma >= options.sigma_min; sigma *= 0.5) {
    const Eigen::VectorXd candidate = Project(*theta - sigma * gradient, objective.setup());
    if (candidate == *theta) return false;  // the projection blocks every direction
    const double e = objective.Energy(candidate);
    if (e < energy) {
      *theta = candidate;
      *new_energy = e;
      return true;
    }
  }
  return false;
}

}  // namespace

IkResult SolveSeed(const rig::Skeleton& skeleton, const IkProblem& problem,
                   const std::vector<Vec3>& start, const SeedSolverOptions& options) {
  const auto clock_start = std::chrono::steady_clock::now();
  const IkSetup setup = ResolveIkProblem(skeleton, problem, start);
  const IkObjective objective(skeleton, setup);
  Eigen::VectorXd theta = Project(FlattenAngles(start), setup);
  double energy = objective.Energy(theta);
  IkResult result;
  result.stop_reason = StopReason::kBudget;
  while (result.iterations < options.max_iterations) {
    if (WorstDistance(objective, theta) <= options.tolerance) {
      result.stop_reason = StopReason::kConverged;
      break;
    }
    const Eigen::VectorXd gradient =
        objective.Gradient(theta, objective.FiniteDifferenceJacobian(theta, options.fd_step));
    if (!LineSearchStep(objective, gradient, energy, options, &theta, &energy)) {
      result.stop_reason = StopReason::kStalled;
      break;
    }
    ++result.iterations;
  }
  result.xzx = UnflattenAngles(theta);
  result.energy = energy;
  result.residual = WorstDistance(objective, theta);
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return result;
}

}  // namespace marionette::ik
