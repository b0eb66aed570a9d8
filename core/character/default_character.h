// The character `marionette` opens without a file: generated entirely by the project's code.
#pragma once

#include <vector>

#include "core/animation/track.h"
#include "core/base/result.h"
#include "core/rig/ik_handle_setup.h"
#include "core/rig/rig.h"

namespace marionette::character {

// Grid cell of the skin's marching tetrahedra, metres: about 22k vertices.
inline constexpr double kDefaultCellSize = 0.02;

// IK chain lengths of the handles (rig::IkHandleSetup::chain): hand, forearm, upper arm and
// clavicle; foot, shin and thigh.
inline constexpr int kHandChain = 3;
inline constexpr int kFootChain = 2;

struct DefaultCharacter {
  rig::Rig rig;          // HumanoidSkeleton, BodyMesh skin (closed, manifold), bone heat weights
  animation::Clip clip;  // WaveClip
  std::vector<rig::IkHandleSetup> handles;  // hand.L, hand.R (free), foot.L, foot.R (planted)
};

// Builds the character; fails only if the weights cannot be computed.
Result<DefaultCharacter> MakeDefaultCharacter(double cell_size = kDefaultCellSize);

}  // namespace marionette::character
