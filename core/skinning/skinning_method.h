// How a mesh follows its skeleton: linear blend skinning (the lecture's formula and the default)
// or dual-quaternion skinning (Kavan et al. 2007), and their command-line names "lbs" / "dqs".
#pragma once

#include <optional>
#include <string_view>

namespace marionette::skinning {

enum class SkinningMethod { kLinearBlend, kDualQuaternion };

// "lbs" or "dqs"; nothing for any other text.
std::optional<SkinningMethod> ParseSkinningMethod(std::string_view name);

// "lbs" or "dqs".
std::string_view SkinningMethodName(SkinningMethod method);

}  // namespace marionette::skinning
