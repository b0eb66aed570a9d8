#include "tests/support/textured_fbx.h"

#include <assimp/material.h>
#include <assimp/scene.h>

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

}  // namespace marionette::testing
