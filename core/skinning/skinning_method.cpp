#include "core/skinning/skinning_method.h"

namespace marionette::skinning {

std::optional<SkinningMethod> ParseSkinningMethod(std::string_view name) {
  if (name == "lbs") return SkinningMethod::kLinearBlend;
  if (name == "dqs") return SkinningMethod::kDualQuaternion;
  return std::nullopt;
}

std::string_view SkinningMethodName(SkinningMethod method) {
  return method == SkinningMethod::kDualQuaternion ? "dqs" : "lbs";
}

}  // namespace marionette::skinning
