#include "core/skinning/ensure_skin_weights.h"

#include "core/skinning/bone_heat_weights.h"

namespace marionette::skinning {

bool EnsureSkinWeights(rig::Rig* rig, std::vector<std::string>* notes) {
  if (!rig->has_mesh() || rig->has_weights()) return false;
  Result<rig::SkinWeights> weights = BoneHeatWeights(rig->mesh, rig->skeleton);
  if (!weights.ok()) {
    notes->push_back(rig->name + ": no automatic weights: " + weights.error().message);
    return false;
  }
  rig->weights = std::move(weights).value();
  notes->push_back(rig->name + ": computed automatic skin weights (bone heat diffusion)");
  return true;
}

}  // namespace marionette::skinning
