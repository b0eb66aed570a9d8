// An FBX file with a diffuse texture, made for tests: assimp reads `source` (an FBX file), every
// material gets `texture` (a path as an FBX file would hold it) as its diffuse texture, and
// assimp's ASCII FBX exporter writes the result to `out`.
#pragma once

#include <string>

namespace marionette::testing {

// False (with the reason in *error) when assimp cannot read or write.
bool WriteFbxWithTexture(const std::string& source, const std::string& texture,
                         const std::string& out, std::string* error);

}  // namespace marionette::testing
