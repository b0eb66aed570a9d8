// FBX files made for tests from a shared one: assimp reads `source`, changes it, and its ASCII
// FBX exporter writes the result to `out`.
#pragma once

#include <string>

namespace marionette::testing {

// Every material gets `texture` (a path as an FBX file would hold it) as its diffuse texture.
// False (with the reason in *error) when assimp cannot read or write.
bool WriteFbxWithTexture(const std::string& source, const std::string& texture,
                         const std::string& out, std::string* error);

// A second animation stack, "reversed": the first stack's rotation keys in reverse order at the
// same times (its positions and scales as they are).
bool WriteFbxWithAReversedClip(const std::string& source, const std::string& out,
                               std::string* error);

}  // namespace marionette::testing
