#include "core/skinning/shader_abi.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "core/rig/skin_weights.h"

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
      {"MARIONETTE_BONES0_LOCATION", kBones0Location},
      {"MARIONETTE_BONES1_LOCATION", kBones1Location},
      {"MARIONETTE_WEIGHTS0_LOCATION", kWeights0Location},
      {"MARIONETTE_WEIGHTS1_LOCATION", kWeights1Location},
      {"MARIONETTE_MAX_INFLUENCES", kMaxInfluences},
      {"MARIONETTE_TEXELS_PER_BONE", kTexelsPerBone},
      {"MARIONETTE_BONE_TEXTURE_UNIT", kBoneTextureUnit},
  };
  EXPECT_EQ(GlslDefines(), expected);
}

TEST(ShaderAbi, ShaderTakesEveryInfluenceTheWeightsCanHold) {
  EXPECT_EQ(kMaxInfluences, rig::kMaxInfluences);
  EXPECT_EQ(kMaxInfluences, 8);  // two ivec4 + two vec4 attributes
}

}  // namespace
}  // namespace marionette::skinning::shader_abi
