// An FBX file (through assimp, Debian's libassimp-dev 5.2) as a glTF-shaped scene (gltf_scene.h),
// so that FBX characters take the glTF import's mapping to a rig (gltf::GltfRig) and the
// specification's evaluation (gltf_evaluation.h) is the FBX's own evaluation.
//
// What becomes what:
// - nodes: assimp's node tree (its root included), each local transform as TRS (a transform
//   with shear stays a matrix); pivots and geometric transforms are baked by assimp into the
//   nodes and keys (AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS off), so no helper nodes appear;
// - meshes: one per assimp mesh (triangulated; positions, normals, first UV set), on the node
//   that holds it; the skinned ones take skin 0 (or a later skin when their bind matrices
//   disagree with it), with every influence of every vertex (no limit of 4 or 8);
// - skins: the weighted bones' nodes as joints, inverseBindMatrix = the bone's offset matrix
//   (mesh space -> bone space at bind), plus every animated node between them and the scene's
//   root, bound as it rests, so that the rig follows what moves the bones;
// - materials: each assimp material's base colour (or diffuse colour) and the image of its base
//   colour or diffuse texture: embedded, or a file found beside the FBX (as written, then by
//   its name alone); an image that is not found keeps a problem, and the import warns;
// - animations: every animation stack, each node channel's position, rotation and scale keys as
//   LINEAR glTF channels (assimp samples FBX curves at their keys), times in seconds
//   (ticks / ticks per second; 24 per second when the file says none).
// Units and axes: the file's global settings (UnitScaleFactor, the up, front and coordinate
// axes) are converted to Marionette's: metres, +Y up, +Z front, +X across (right-handed), by
// conjugating every transform and key with that change of basis C (node L -> C L C⁻¹, vertices
// -> C v, bind matrices -> C B C⁻¹), which keeps every key's interpolation. A file whose axes are
// left-handed gets its triangles' winding flipped with them.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/io/gltf_scene.h"

namespace marionette::io {

// ".fbx", any case.
bool IsFbxPath(const std::string& path);

// The change of basis from the file's coordinates to Marionette's: p = scale · axes · f.
struct FbxConversion {
  Mat3 axes = Mat3::Identity();  // a signed permutation
  double scale = 1.0;            // metres per file unit
};

// The FBX at `path` as a scene. Errors name the file: one that assimp cannot read (truncated,
// not FBX: assimp's reason). *warnings gets what is approximated (a node with shear);
// *conversion (when not null) the change of basis applied.
Result<GltfScene> ReadFbxScene(const std::string& path, std::vector<std::string>* warnings,
                               FbxConversion* conversion = nullptr);

}  // namespace marionette::io
