// Which channels a fast IK solve may move, and how far (core/ik/fast_solver.cpp): the free
// channels with their bounds (the setup's limits within the per-call change cap) and mobility
// (1 − stiffness), the stiffness stages, and the poses restarts start from. θ is the flat
// 3·#bones vector of xzx degrees throughout.
#pragma once

#include <vector>

#include "core/ik/ik_problem.h"
#include "core/rig/skeleton.h"

namespace marionette::ik {

struct SolverChannels {
  std::vector<bool> free;        // 3·#bones: can move and affects some residual
  Eigen::VectorXd lower, upper;  // 3·#bones degrees: the setup's bounds within the change cap
  Eigen::VectorXd mobility;      // 3·#bones: 1 − stiffness
};

// Whether `ancestor` is `bone` or one of its ancestors.
bool IsAncestorOrSelf(const rig::Skeleton& s, int ancestor, int bone);

// The channels that can move (bounds apart, mobility > 0) and affect a residual tip or held
// rotation, with bounds within `max_change` degrees of `start` (0: no cap).
SolverChannels FreeChannels(const rig::Skeleton& s, const IkSetup& setup,
                            const Eigen::VectorXd& start, double max_change);

// Indices of channels that may move this iteration: free, and not pushed against a bound by the
// gradient (∂E/∂θ per channel). *blocked: some channel with a gradient is held so.
std::vector<Eigen::Index> MovableChannels(const SolverChannels& ch, const Eigen::VectorXd& theta,
                                          const Eigen::VectorXd& gradient, bool* blocked);

// The k-th restart pose. k = 0: `start` with every free channel on a bound moved 15 % into its
// range (at most 30°); k ≥ 1: free channels spread over their bounds (capped to ±180°) by a
// golden-ratio sequence, so restarts are deterministic and cover the range.
Eigen::VectorXd RestartPose(const SolverChannels& ch, const Eigen::VectorXd& start, int k);

// The distinct stiffnesses of the free channels, softest first (at least one: 0).
std::vector<double> StiffnessLevels(const SolverChannels& all);

// `channels` with those stiffer than `level` no longer free.
SolverChannels UpToStiffness(SolverChannels channels, double level);

// Whether some free channel of `stage` sits on its change-cap bound (in `capped`) rather than on
// its limit (in `setup`): what one call may change stopped the solve.
bool AtChangeBound(const SolverChannels& stage, const SolverChannels& capped, const IkSetup& setup,
                   const Eigen::VectorXd& theta);

}  // namespace marionette::ik
