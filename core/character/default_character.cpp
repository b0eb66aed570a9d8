#include "core/character/default_character.h"

#include <utility>

#include "core/character/body_mesh.h"
#include "core/character/body_shape.h"
#include "core/character/humanoid_skeleton.h"
#include "core/character/wave_clip.h"
#include "core/skinning/bone_heat_weights.h"

namespace marionette::character {

Result<DefaultCharacter> MakeDefaultCharacter(double cell_size) {
  DefaultCharacter character;
  character.rig.name = "default_character";
  character.rig.skeleton = HumanoidSkeleton();
  character.rig.mesh = BodyMesh(BodyShape(character.rig.skeleton), cell_size);
  auto weights = skinning::BoneHeatWeights(character.rig.mesh, character.rig.skeleton);
  if (!weights.ok()) return weights.error();
  character.rig.weights = std::move(weights).value();
  character.clip = WaveClip(character.rig.skeleton);
  const rig::Skeleton& skeleton = character.rig.skeleton;
  // Hands reach up to the clavicle, feet up to the thigh; the feet are planted.
  character.handles = {{skeleton.FindBone("hand.L"), false, kHandChain},
                       {skeleton.FindBone("hand.R"), false, kHandChain},
                       {skeleton.FindBone("foot.L"), true, kFootChain},
                       {skeleton.FindBone("foot.R"), true, kFootChain}};
  return character;
}

}  // namespace marionette::character
