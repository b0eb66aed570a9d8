#include "core/skinning/shader_abi.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace marionette::skinning::shader_abi {
namespace {

// The "#define NAME value" lines of shaders/skin_abi.glsl.
std::map<std::string, int> GlslDefines() {
  std::ifstream file(std::string(MARIONETTE_SOURCE_DIR) + "/shaders/skin_abi.glsl");
  EXPECT_TRUE(file.good()) << "shaders/skin_abi.glsl not found";
  std::map<std::string, int> defines;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream words(line);
    std::string directive, name;
    int value = 0;
    if (words >> directive >> name >> value && directive == "#define") defines[name] = value;
  }
  return defines;
}

TEST(ShaderAbi, GlslIncludeMirrorsTheHeader) {
  const std::map<std::string, int> expected = {
      {"MARIONETTE_POSITION_LOCATION", kPositionLocation},
      {"MARIONETTE_NORMAL_LOCATION", kNormalLocation},
      {"MARIONETTE_INFLUENCES_LOCATION", kInfluencesLocation},
      {"MARIONETTE_BONES0_LOCATION", kBones0Location},
      {"MARIONETTE_BONES1_LOCATION", kBones1Location},
      {"MARIONETTE_WEIGHTS0_LOCATION", kWeights0Location},
      {"MARIONETTE_WEIGHTS1_LOCATION", kWeights1Location},
      {"MARIONETTE_UV_LOCATION", kUvLocation},
      {"MARIONETTE_MAX_ATTRIBUTE_INFLUENCES", kMaxAttributeInfluences},
      {"MARIONETTE_TEXELS_PER_BONE", kTexelsPerBone},
      {"MARIONETTE_TEXELS_PER_DUAL_QUATERNION", kTexelsPerDualQuaternion},
      {"MARIONETTE_BONE_TEXTURE_UNIT", kBoneTextureUnit},
      {"MARIONETTE_INFLUENCE_TEXTURE_UNIT", kInfluenceTextureUnit},
      {"MARIONETTE_DUAL_QUATERNION_TEXTURE_UNIT", kDualQuaternionTextureUnit},
      {"MARIONETTE_BASE_COLOR_TEXTURE_UNIT", kBaseColorTextureUnit},
      {"MARIONETTE_LINEAR_BLEND_SKINNING", kLinearBlendSkinning},
      {"MARIONETTE_DUAL_QUATERNION_SKINNING", kDualQuaternionSkinning},
  };
  EXPECT_EQ(GlslDefines(), expected);
}

TEST(ShaderAbi, TextureUnitsAndMethodsAreDistinct) {
  EXPECT_NE(kBoneTextureUnit, kInfluenceTextureUnit);
  EXPECT_NE(kBoneTextureUnit, kDualQuaternionTextureUnit);
  EXPECT_NE(kInfluenceTextureUnit, kDualQuaternionTextureUnit);
  for (int unit : {kBoneTextureUnit, kInfluenceTextureUnit, kDualQuaternionTextureUnit}) {
    EXPECT_NE(unit, kBaseColorTextureUnit);
  }
  EXPECT_NE(kLinearBlendSkinning, kDualQuaternionSkinning);
  EXPECT_EQ(kTexelsPerBone, 3);            // the rows of a 3x4 matrix
  EXPECT_EQ(kTexelsPerDualQuaternion, 2);  // real and dual parts
  EXPECT_EQ(kMaxAttributeInfluences, 8);   // two ivec4 + two vec4 attributes
}

}  // namespace
}  // namespace marionette::skinning::shader_abi
