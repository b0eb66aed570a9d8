#include "core/ik/solver_channels.h"

#include <algorithm>
#include <cmath>

namespace marionette::ik {
namespace {

bool AffectsResidual(const rig::Skeleton& s, const IkSetup& setup, int i) {
  for (int b : setup.bones) {
    if (IsAncestorOrSelf(s, i, b)) return true;
  }
  for (int b : setup.oriented) {
    if (IsAncestorOrSelf(s, i, b)) return true;
  }
  return false;
}

}  // namespace

bool IsAncestorOrSelf(const rig::Skeleton& s, int ancestor, int bone) {
  for (int b = bone; b >= 0; b = s.bone(b).parent) {
    if (b == ancestor) return true;
  }
  return false;
}

SolverChannels FreeChannels(const rig::Skeleton& s, const IkSetup& setup,
                            const Eigen::VectorXd& start, double max_change) {
  SolverChannels ch{std::vector<bool>(static_cast<size_t>(3 * s.size()), false), setup.lower,
                    setup.upper, setup.mobility};
  if (max_change > 0) {
    ch.lower = ch.lower.cwiseMax((start.array() - max_change).matrix()).cwiseMin(start);
    ch.upper = ch.upper.cwiseMin((start.array() + max_change).matrix()).cwiseMax(start);
  }
  for (int i = 0; i < s.size(); ++i) {
    const bool affects = AffectsResidual(s, setup, i);
    for (int c = 0; c < 3; ++c) {
      const Eigen::Index j = 3 * i + c;
      ch.free[static_cast<size_t>(j)] = affects && ch.lower[j] < ch.upper[j] && ch.mobility[j] > 0;
    }
  }
  return ch;
}

// Indices of channels that may move this iteration: free, and not pushed against a limit.
std::vector<Eigen::Index> MovableChannels(const SolverChannels& ch, const Eigen::VectorXd& theta,
                                          const Eigen::VectorXd& gradient, bool* blocked) {
  std::vector<Eigen::Index> movable;
  *blocked = false;
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    if (!ch.free[static_cast<size_t>(j)]) continue;
    const bool pushed_out = (theta[j] <= ch.lower[j] && gradient[j] > 0) ||
                            (theta[j] >= ch.upper[j] && gradient[j] < 0);
    if (pushed_out) {
      *blocked = *blocked || gradient[j] != 0;
      continue;
    }
    movable.push_back(j);
  }
  return movable;
}

// The k-th restart pose. k = 0: the given (stuck) pose with every free channel that sits on a limit
// moved 15% into its range (straight knees and elbows at their stop get a slight bend, the usual
// way out of such a minimum). k ≥ 1: free channels spread over their limits (capped to ±180°) by a
// golden-ratio sequence, so restarts are deterministic and cover the range.
Eigen::VectorXd RestartPose(const SolverChannels& ch, const Eigen::VectorXd& start, int k) {
  Eigen::VectorXd pose = start;
  for (Eigen::Index j = 0; j < pose.size(); ++j) {
    if (!ch.free[static_cast<size_t>(j)]) continue;
    const double lo = std::max(ch.lower[j], -180.0), hi = std::min(ch.upper[j], 180.0);
    if (k == 0) {
      const double inset = std::min(0.15 * (hi - lo), 30.0);
      if (pose[j] <= ch.lower[j]) pose[j] = ch.lower[j] + inset;
      if (pose[j] >= ch.upper[j]) pose[j] = ch.upper[j] - inset;
      continue;
    }
    const double u = std::fmod(0.5 + (k * pose.size() + j + 1) * 0.6180339887498949, 1.0);
    pose[j] = lo + u * (hi - lo);
  }
  return pose;
}

// The stiffness levels of the free channels, softest first: stage k frees the channels whose
// stiffness is at most levels[k], so a stiffer channel moves only when the softer ones cannot
// reach the targets.
std::vector<double> StiffnessLevels(const SolverChannels& all) {
  std::vector<double> levels;
  for (Eigen::Index j = 0; j < all.mobility.size(); ++j) {
    if (all.free[static_cast<size_t>(j)]) levels.push_back(1.0 - all.mobility[j]);
  }
  std::sort(levels.begin(), levels.end());
  levels.erase(std::unique(levels.begin(), levels.end()), levels.end());
  if (levels.empty()) levels.push_back(0.0);
  return levels;
}

// Whether some free channel of `stage` sits on its max_change_degrees bound (in `capped`) rather
// than on its limit: the solve was stopped by what one call may change, and goes on from here in
// the next call.
bool AtChangeBound(const SolverChannels& stage, const SolverChannels& capped, const IkSetup& setup,
                   const Eigen::VectorXd& theta) {
  for (Eigen::Index j = 0; j < theta.size(); ++j) {
    if (!stage.free[static_cast<size_t>(j)]) continue;
    if ((theta[j] <= capped.lower[j] && capped.lower[j] > setup.lower[j]) ||
        (theta[j] >= capped.upper[j] && capped.upper[j] < setup.upper[j])) {
      return true;
    }
  }
  return false;
}

SolverChannels UpToStiffness(SolverChannels channels, double level) {
  for (Eigen::Index j = 0; j < channels.mobility.size(); ++j) {
    if (1.0 - channels.mobility[j] > level) channels.free[static_cast<size_t>(j)] = false;
  }
  return channels;
}

}  // namespace marionette::ik
