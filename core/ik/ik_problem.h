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

// A bone's tip pulled toward `target` with `weight` (≥ 0). The solve may move the bone and at
// most `chain` of its ancestors (0 = every ancestor up to the root).
struct IkHandle {
  int bone = -1;
  Vec3 target = Vec3::Zero();
  double weight = 1.0;
  int chain = 0;
};

// A bone held as it is in the problem's pin pose: its tip (weight 1) and, when
// `orientation`, its rotation too (a planted foot). When something above it moves, the solve may
// move its bone and at most `chain` ancestors (0 = up to the root) to hold it.
struct IkPin {
  int bone = -1;
  bool orientation = false;
  int chain = 0;
};

struct IkProblem {
  std::vector<IkHandle> handles;
  std::vector<IkPin> pins;
  std::vector<int> locked_bones;  // bones that keep their start angles
  // #bones xzx degrees, or empty for the start pose: the pose the pins hold their bones as. An
  // editor drag passes the pose the drag began with while each frame starts from the previous
  // frame's answer.
  std::vector<Vec3> pin_pose;
  // #bones xzx degrees, or empty for the start pose: the pose the fast solver changes least
  // (stiffness-weighted) among those that reach the targets.
  std::vector<Vec3> reference;
};

// Checks bones in range, finite weights ≥ 0 and no NaN in targets. Infinite target coordinates
// are allowed (see ResolveIkProblem). Messages name the entry: "handle 2 (bone_4): target is NaN".
Status ValidateIkProblem(const rig::Skeleton& skeleton, const IkProblem& problem);

// The solver's flat view of a problem at a start pose.
struct IkSetup {
  std::vector<int> bones;       // #residual tips: the handles, then the pins that can move
  std::vector<Vec3> targets;    // #residual tips, posed space, each coordinate within ±kFar
  std::vector<double> weights;  // #residual tips
  std::vector<int> oriented;    // #held rotations: bones of the orientation pins that can move
  std::vector<Mat3> rotations;  // #held rotations: T_i's linear part to hold, posed space
  Eigen::VectorXd lower;        // 3·#bones channel bounds, degrees (held: the start value)
  Eigen::VectorXd upper;        // 3·#bones
  Eigen::VectorXd reference;    // 3·#bones, degrees: the pose to change least, within bounds
  Eigen::VectorXd mobility;     // 3·#bones, 1 − stiffness in [0, 1]; 0 for held channels
};

// Targets farther than this many rig sizes from the rig are pulled in to that distance along
// each axis: the solve reaches the same way, and squared distances stay finite.
inline constexpr double kFarInRigSizes = 1e6;

// Handles' chains decide what may move: every channel outside the handles' chains, and outside
// the chains of the pins below a moving bone, is held at its start value (lower = upper), as are
// locked bones and channels. Pins that nothing above them moves are exactly held already and are
// left out; the others become residual tips at their reference tips (and held rotations).
// Start and reference values outside the limits are clamped first. `start` has #bones entries.
IkSetup ResolveIkProblem(const rig::Skeleton& skeleton, const IkProblem& problem,
                         const std::vector<Vec3>& start);

// θ as a flat 3·#bones vector (θ1, θ2, θ3 per bone) and back.
Eigen::VectorXd FlattenAngles(const std::vector<Vec3>& xzx);
std::vector<Vec3> UnflattenAngles(const Eigen::VectorXd& theta);

}  // namespace marionette::ik
