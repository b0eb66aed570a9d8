// Mirror of core/skinning/shader_abi.h (checked by tests/core/skinning/shader_abi_test.cpp).
// Prepended to shaders that skin, after the #version line.
#define MARIONETTE_POSITION_LOCATION 0
#define MARIONETTE_NORMAL_LOCATION 1
#define MARIONETTE_BONES0_LOCATION 2
#define MARIONETTE_BONES1_LOCATION 3
#define MARIONETTE_WEIGHTS0_LOCATION 4
#define MARIONETTE_WEIGHTS1_LOCATION 5
#define MARIONETTE_MAX_INFLUENCES 8
#define MARIONETTE_TEXELS_PER_BONE 3
#define MARIONETTE_BONE_TEXTURE_UNIT 0
