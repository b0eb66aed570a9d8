#include "core/skinning/skinning_method.h"

#include <gtest/gtest.h>

namespace marionette::skinning {
namespace {

TEST(SkinningMethod, NamesRoundTripAndOthersAreRejected) {
  for (const SkinningMethod m : {SkinningMethod::kLinearBlend, SkinningMethod::kDualQuaternion}) {
    EXPECT_EQ(ParseSkinningMethod(SkinningMethodName(m)), m);
  }
  EXPECT_EQ(SkinningMethodName(SkinningMethod::kLinearBlend), "lbs");
  EXPECT_EQ(SkinningMethodName(SkinningMethod::kDualQuaternion), "dqs");
  EXPECT_FALSE(ParseSkinningMethod("LBS").has_value());
  EXPECT_FALSE(ParseSkinningMethod("").has_value());
}

}  // namespace
}  // namespace marionette::skinning
