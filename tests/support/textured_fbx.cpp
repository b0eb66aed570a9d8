#include "tests/support/textured_fbx.h"

#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>

namespace marionette::testing {

bool WriteFbxWithTexture(const std::string& source, const std::string& texture,
                         const std::string& out, std::string* error) {
  Assimp::Importer importer;
  const aiScene* read = importer.ReadFile(source, 0);
  if (read == nullptr) {
    *error = importer.GetErrorString();
    return false;
  }
  aiScene* scene = importer.GetOrphanedScene();
  const aiString path(texture);
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    scene->mMaterials[m]->AddProperty(&path, AI_MATKEY_TEXTURE_DIFFUSE(0));
  }
  Assimp::Exporter exporter;
  const bool written = exporter.Export(scene, "fbxa", out) == AI_SUCCESS;
  if (!written) *error = exporter.GetErrorString();
  delete scene;
  return written;
}

namespace {

template <typename Key>
Key* CopyKeys(const Key* keys, unsigned count) {
  Key* copy = new Key[count];
  std::copy(keys, keys + count, copy);
  return copy;
}

// `from` with its rotation values in reverse order at the same times.
aiNodeAnim* Reversed(const aiNodeAnim& from) {
  auto* to = new aiNodeAnim();
  to->mNodeName = from.mNodeName;
  to->mNumPositionKeys = from.mNumPositionKeys;
  to->mPositionKeys = CopyKeys(from.mPositionKeys, from.mNumPositionKeys);
  to->mNumScalingKeys = from.mNumScalingKeys;
  to->mScalingKeys = CopyKeys(from.mScalingKeys, from.mNumScalingKeys);
  to->mNumRotationKeys = from.mNumRotationKeys;
  to->mRotationKeys = CopyKeys(from.mRotationKeys, from.mNumRotationKeys);
  for (unsigned k = 0; k < from.mNumRotationKeys; ++k) {
    to->mRotationKeys[k].mValue = from.mRotationKeys[from.mNumRotationKeys - 1 - k].mValue;
  }
  return to;
}

}  // namespace

bool WriteFbxWithAReversedClip(const std::string& source, const std::string& out,
                               std::string* error) {
  Assimp::Importer importer;
  if (importer.ReadFile(source, 0) == nullptr || importer.GetScene()->mNumAnimations == 0) {
    *error = "cannot read an animation of " + source + ": " + importer.GetErrorString();
    return false;
  }
  aiScene* scene = importer.GetOrphanedScene();
  const aiAnimation& first = *scene->mAnimations[0];
  auto* reversed = new aiAnimation();
  reversed->mName = aiString("reversed");
  reversed->mDuration = first.mDuration;
  reversed->mTicksPerSecond = first.mTicksPerSecond;
  reversed->mNumChannels = first.mNumChannels;
  reversed->mChannels = new aiNodeAnim*[first.mNumChannels];
  for (unsigned c = 0; c < first.mNumChannels; ++c) {
    reversed->mChannels[c] = Reversed(*first.mChannels[c]);
  }
  auto** animations = new aiAnimation*[scene->mNumAnimations + 1];
  std::copy(scene->mAnimations, scene->mAnimations + scene->mNumAnimations, animations);
  animations[scene->mNumAnimations] = reversed;
  delete[] scene->mAnimations;
  scene->mAnimations = animations;
  ++scene->mNumAnimations;
  Assimp::Exporter exporter;
  const bool written = exporter.Export(scene, "fbxa", out) == AI_SUCCESS;
  if (!written) *error = exporter.GetErrorString();
  delete scene;
  return written;
}

}  // namespace marionette::testing
