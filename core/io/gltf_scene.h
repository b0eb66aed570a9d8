// A glTF 2.0 asset as Marionette reads it (core/io/gltf_reader.h): the node hierarchy, mesh
// primitives with their skinning attributes, skins, materials' base colours with their images and
// animations, with every accessor already
// decoded and validated. Spaces: node transforms are local (parent node space); mesh attributes
// are in the mesh's own space; glTF units are metres, +y up. Indices are into this struct's arrays.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::io {

struct GltfNode {
  std::string name;  // "" when the file has none
  int parent = -1;   // −1 for a root of the node forest
  std::vector<int> children;
  // Local transform: translation · rotation · scale (the "matrix" property is decomposed into
  // these when it is a TRS matrix; otherwise `matrix` holds it and has_matrix is true).
  Vec3 translation = Vec3::Zero();
  Quat rotation = Quat::Identity();  // unit
  Vec3 scale = Vec3::Ones();
  bool has_matrix = false;
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  int mesh = -1;  // index into GltfScene::meshes, −1 for none
  int skin = -1;  // index into GltfScene::skins, −1 for none
};

// Per-vertex influences: 8 slots (JOINTS_0/WEIGHTS_0 then JOINTS_1/WEIGHTS_1; unused slots joint
// 0 weight 0). Joint values index the skin's `joints` list, not nodes. Weights as stored
// (normalised integers converted to [0, 1]); the reader does not renormalise them.
struct GltfPrimitive {
  MatX3d positions;                                               // #V by 3, mesh space
  MatX3d normals;                                                 // #V by 3 or 0 rows
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> uvs;  // TEXCOORD_0, #V by 2 or 0 rows
  MatX3i triangles;  // #F by 3 (mode TRIANGLES; non-indexed primitives get 0, 1, 2, ...)
  // #V by K or 0 rows: K = 8 slots from a glTF file (JOINTS_0/1, WEIGHTS_0/1); an FBX scene's
  // vertices may have more influences (fbx_scene.h).
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> joints;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weights;
  int material = -1;  // index into GltfScene::materials, −1 for none
};

struct GltfMesh {
  std::string name;
  std::vector<GltfPrimitive> primitives;
};

// An image as the file holds it: its encoded bytes (from a buffer view, a data URI or a file
// beside the asset), not decoded. `bytes` is empty when they could not be read; `problem` says
// why ("cannot read Texture.png").
struct GltfImage {
  std::string name;       // the image's name, else its URI's file name, else ""
  std::string uri;        // "" for buffer views and data URIs
  std::string mime_type;  // "" when the file gives none
  std::vector<uint8_t> bytes;
  std::string problem;
};

// The base colour of a metallic-roughness material (the rest is not drawn): the factor (linear
// RGBA) times the image sampled at TEXCOORD_<texcoord>, when there is one.
struct GltfMaterial {
  std::string name;
  Eigen::Vector4d base_color = Eigen::Vector4d::Ones();
  int base_color_image = -1;  // index into GltfScene::images (through the texture), −1 for none
  int texcoord = 0;           // the set of texture coordinates it samples
};

struct GltfSkin {
  std::string name;
  std::vector<int> joints;  // node indices
  // One per joint (identity when the file has none): mesh space -> the joint's space at bind.
  std::vector<Eigen::Matrix4d, Eigen::aligned_allocator<Eigen::Matrix4d>> inverse_bind_matrices;
  int skeleton = -1;  // the "skeleton" root node, −1 when not given
};

enum class GltfPath { kTranslation, kRotation, kScale };
enum class GltfInterpolation { kStep, kLinear, kCubicSpline };

// The specification's names, for the reader, the writer and messages.
inline const char* GltfPathName(GltfPath path) {
  constexpr const char* kNames[] = {"translation", "rotation", "scale"};
  return kNames[static_cast<int>(path)];
}
inline const char* GltfInterpolationName(GltfInterpolation interpolation) {
  constexpr const char* kNames[] = {"STEP", "LINEAR", "CUBICSPLINE"};
  return kNames[static_cast<int>(interpolation)];
}

struct GltfChannel {
  int node = -1;
  GltfPath path = GltfPath::kTranslation;
  GltfInterpolation interpolation = GltfInterpolation::kLinear;
  std::vector<double> times;  // seconds, strictly increasing, finite
  // #keys (× 3 for CUBICSPLINE: in-tangent, value, out-tangent per key) rows of 3 (translation,
  // scale) or 4 (rotation: x, y, z, w as stored, not normalised) numbers.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values;
};

struct GltfAnimation {
  std::string name;
  std::vector<GltfChannel> channels;  // "weights" (morph target) channels are left out
};

struct GltfScene {
  std::vector<GltfNode> nodes;
  std::vector<GltfMesh> meshes;
  std::vector<GltfSkin> skins;
  std::vector<GltfMaterial> materials;
  std::vector<GltfImage> images;
  std::vector<GltfAnimation> animations;
  std::vector<int> scene_roots;  // the default scene's root nodes (all roots without a scene)
};

}  // namespace marionette::io
