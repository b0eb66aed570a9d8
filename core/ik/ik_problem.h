// What an IK solve is asked to do: handles, pins and locked bones on a skeleton.
//
// All positions are in posed (world) space, in the rig's length units. Joint limits come from
// the skeleton (xzx_min / xzx_max, degrees); a channel with min == max never moves.
#pragma once

#include <vector>

#include "core/base/math_types.h"
#include "core/base/result.h"
#include "core/rig/skeleton.h"

namespace marionette::ik {

// A bone's tip pulled toward `target` with `weight` (≥ 0).
struct IkHandle {
  int bone = -1;
  Vec3 target = Vec3::Zero();
  double weight = 1.0;
};

struct IkProblem {
  std::vector<IkHandle> handles;
  std::vector<int> pins;          // tips held where they are in the start pose (weight 1)
  std::vector<int> locked_bones;  // bones that keep their start angles
};

// Checks bones in range, finite weights ≥ 0 and no NaN in targets. Infinite target coordinates
// are allowed (see ResolveIkProblem). Messages name the entry: "handle 2 (bone_4): target is NaN".
Status ValidateIkProblem(const rig::Skeleton& skeleton, const IkProblem& problem);

// The solver's flat view of a problem at a start pose.
struct IkSetup {
  std::vector<int> bones;       // #residual tips: the handles, then the pins
  std::vector<Vec3> targets;    // #residual tips, posed space, each coordinate within ±kFar
  std::vector<double> weights;  // #residual tips
  Eigen::VectorXd lower;        // 3·#bones channel bounds, degrees (locked: the start value)
  Eigen::VectorXd upper;        // 3·#bones
};

// Targets farther than this many rig sizes from the rig are pulled in to that distance along
// each axis: the solve reaches the same way, and squared distances stay finite.
inline constexpr double kFarInRigSizes = 1e6;

// Pins become handles at their start tips; locked bones and locked channels get lower = upper =
// start value; start values outside the limits are clamped first. `start` has #bones entries.
IkSetup ResolveIkProblem(const rig::Skeleton& skeleton, const IkProblem& problem,
                         const std::vector<Vec3>& start);

// θ as a flat 3·#bones vector (θ1, θ2, θ3 per bone) and back.
Eigen::VectorXd FlattenAngles(const std::vector<Vec3>& xzx);
std::vector<Vec3> UnflattenAngles(const Eigen::VectorXd& theta);

}  // namespace marionette::ik
