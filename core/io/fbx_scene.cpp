#include "core/io/fbx_scene.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/SVD>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include "core/base/error_location.h"
#include "core/io/read_file_bytes.h"

namespace marionette::io {
namespace {

using Mat4 = Eigen::Matrix4d;

// The change of basis C = s · R from the file's axes and units to Marionette's (fbx_scene.h).
struct Basis {
  Mat3 r = Mat3::Identity();
  double s = 1.0;
};

int MetaInt(const aiScene& scene, const char* key, int fallback) {
  int value = fallback;
  return scene.mMetaData != nullptr && scene.mMetaData->Get(key, value) ? value : fallback;
}

double UnitScale(const aiScene& scene) {
  double d = 0;
  float f = 0;
  if (scene.mMetaData == nullptr) return 1.0;
  if (scene.mMetaData->Get("UnitScaleFactor", d) && d > 0) return d;
  if (scene.mMetaData->Get("UnitScaleFactor", f) && f > 0) return f;
  return 1.0;
}

// Rows of R: the file's coordinate axis → +X, up axis → +Y, front axis → +Z, each with its sign;
// s: UnitScaleFactor centimetres per file unit, in metres.
Basis FileBasis(const aiScene& scene) {
  const int axes[3] = {MetaInt(scene, "CoordAxis", 0), MetaInt(scene, "UpAxis", 1),
                       MetaInt(scene, "FrontAxis", 2)};
  const int signs[3] = {MetaInt(scene, "CoordAxisSign", 1), MetaInt(scene, "UpAxisSign", 1),
                        MetaInt(scene, "FrontAxisSign", 1)};
  Basis basis;
  const bool distinct = axes[0] != axes[1] && axes[1] != axes[2] && axes[0] != axes[2];
  for (int row = 0; row < 3 && distinct; ++row) {
    if (axes[row] < 0 || axes[row] > 2) return Basis{Mat3::Identity(), UnitScale(scene) / 100};
    basis.r.row(row) = (signs[row] < 0 ? -1.0 : 1.0) * Vec3::Unit(axes[row]).transpose();
  }
  if (!distinct) basis.r = Mat3::Identity();
  basis.s = UnitScale(scene) / 100;
  return basis;
}

Mat4 ToMatrix(const aiMatrix4x4& m) {
  Mat4 out;
  out << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3, m.c4, m.d1, m.d2, m.d3,
      m.d4;
  return out;
}

// C · a · C⁻¹ for an affine 4x4 a.
Mat4 Conjugate(const Basis& c, const Mat4& a) {
  Mat4 out = Mat4::Identity();
  out.topLeftCorner<3, 3>() = c.r * a.topLeftCorner<3, 3>() * c.r.transpose();
  out.topRightCorner<3, 1>() = c.s * (c.r * a.topRightCorner<3, 1>());
  return out;
}

Quat ConjugateRotation(const Basis& c, const aiQuaternion& q) {
  const Quat file(q.w, q.x, q.y, q.z);
  return Quat(Mat3(c.r * file.normalized().toRotationMatrix() * c.r.transpose()));
}

// A scale along the file's axes, along Marionette's (R permutes the axes; signs cancel).
Vec3 ConjugateScale(const Basis& c, const Vec3& s) { return (c.r.cwiseAbs() * s).eval(); }

// `matrix` as translation · rotation · scale on *node, or kept as a matrix when it shears.
void SetLocal(const Mat4& matrix, GltfNode* node) {
  const Mat3 linear = matrix.topLeftCorner<3, 3>();
  Vec3 scale(linear.col(0).norm(), linear.col(1).norm(), linear.col(2).norm());
  if (linear.determinant() < 0) scale.x() = -scale.x();
  Mat3 rotation = linear;
  for (int c = 0; c < 3; ++c) {
    if (scale[c] != 0) rotation.col(c) /= scale[c];
  }
  const Eigen::JacobiSVD<Mat3> svd(rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 nearest = svd.matrixU() * svd.matrixV().transpose();
  node->translation = matrix.topRightCorner<3, 1>();
  node->rotation = Quat(nearest).normalized();
  node->scale = scale;
  const Mat3 back = nearest * scale.asDiagonal();
  // Float32 files: a rotation times a scale to about 1e-7; a shear is far above this.
  if ((back - linear).norm() > 1e-5 * std::max(1.0, linear.norm())) {
    node->has_matrix = true;
    node->matrix = matrix;
  }
}

// Every node of the tree under `ai` (parent before child) into scene->nodes; *names maps names
// to node indices (the first of a name).
void AddNodes(const aiNode* ai, int parent, const Basis& c, GltfScene* scene,
              std::map<std::string, int>* names, std::map<const aiNode*, int>* index) {
  const int i = static_cast<int>(scene->nodes.size());
  GltfNode node;
  node.name = ai->mName.C_Str();
  node.parent = parent;
  SetLocal(Conjugate(c, ToMatrix(ai->mTransformation)), &node);
  scene->nodes.push_back(node);
  names->emplace(node.name, i);
  (*index)[ai] = i;
  if (parent >= 0) {
    scene->nodes[static_cast<size_t>(parent)].children.push_back(i);
  } else {
    scene->scene_roots.push_back(i);
  }
  for (unsigned k = 0; k < ai->mNumChildren; ++k) {
    AddNodes(ai->mChildren[k], i, c, scene, names, index);
  }
}

std::vector<Mat4, Eigen::aligned_allocator<Mat4>> RestGlobals(const GltfScene& scene) {
  std::vector<Mat4, Eigen::aligned_allocator<Mat4>> globals(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const GltfNode& n = scene.nodes[i];
    Mat4 local = Mat4::Identity();
    if (n.has_matrix) {
      local = n.matrix;
    } else {
      local.topLeftCorner<3, 3>() = n.rotation.toRotationMatrix() * n.scale.asDiagonal();
      local.topRightCorner<3, 1>() = n.translation;
    }
    globals[i] = n.parent < 0 ? local : Mat4(globals[static_cast<size_t>(n.parent)] * local);
  }
  return globals;
}

// The primitive of one assimp mesh in Marionette's axes, placed by `place` (its node's global
// rest transform: see AddMeshes), without its influences.
GltfPrimitive MeshPrimitive(const aiMesh& mesh, const Basis& c, const Mat4& place) {
  const Mat3 normal_map = place.topLeftCorner<3, 3>().inverse().transpose();
  GltfPrimitive p;
  const Eigen::Index n = mesh.mNumVertices;
  p.positions.resize(n, 3);
  if (mesh.HasNormals()) p.normals.resize(n, 3);
  if (mesh.HasTextureCoords(0)) p.uvs.resize(n, 2);
  for (Eigen::Index v = 0; v < n; ++v) {
    const aiVector3D& a = mesh.mVertices[v];
    const Vec3 at = c.s * (c.r * Vec3(a.x, a.y, a.z));
    p.positions.row(v) = (place * at.homogeneous()).head<3>().transpose();
    if (mesh.HasNormals()) {
      const aiVector3D& m = mesh.mNormals[v];
      p.normals.row(v) = (normal_map * (c.r * Vec3(m.x, m.y, m.z))).normalized().transpose();
    }
    if (mesh.HasTextureCoords(0)) {
      p.uvs.row(v) << mesh.mTextureCoords[0][v].x, mesh.mTextureCoords[0][v].y;
    }
  }
  const bool flip = (c.r.determinant() < 0) != (place.topLeftCorner<3, 3>().determinant() < 0);
  std::vector<Eigen::Vector3i> triangles;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines
    const int a = static_cast<int>(face.mIndices[0]), b = static_cast<int>(face.mIndices[1]),
              d = static_cast<int>(face.mIndices[2]);
    triangles.emplace_back(a, flip ? d : b, flip ? b : d);
  }
  p.triangles.resize(static_cast<Eigen::Index>(triangles.size()), 3);
  for (size_t t = 0; t < triangles.size(); ++t) {
    p.triangles.row(static_cast<Eigen::Index>(t)) = triangles[t].transpose();
  }
  return p;
}

using Binds =
    std::map<int, Mat4, std::less<int>, Eigen::aligned_allocator<std::pair<const int, Mat4>>>;

// Whether the bones of `mesh` (node → bind matrix) agree with `skin`'s binds.
bool Agrees(const Binds& skin, const Binds& mesh) {
  for (const auto& [node, bind] : mesh) {
    const auto it = skin.find(node);
    if (it != skin.end() && (it->second - bind).norm() > 1e-6 * std::max(1.0, bind.norm())) {
      return false;
    }
  }
  return true;
}

// The weighted influences of `mesh` as joint slots of skin `binds` order, one row per vertex.
void SetInfluences(const aiMesh& mesh, const std::vector<int>& bone_nodes,
                   const std::vector<int>& joints, GltfPrimitive* p) {
  std::vector<std::vector<std::pair<int, double>>> per_vertex(mesh.mNumVertices);
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const int joint =
        static_cast<int>(std::find(joints.begin(), joints.end(), bone_nodes[b]) - joints.begin());
    for (unsigned w = 0; w < mesh.mBones[b]->mNumWeights; ++w) {
      const aiVertexWeight& vw = mesh.mBones[b]->mWeights[w];
      if (vw.mVertexId < mesh.mNumVertices && vw.mWeight > 0) {
        per_vertex[vw.mVertexId].emplace_back(joint, vw.mWeight);
      }
    }
  }
  size_t slots = 1;
  for (const auto& v : per_vertex) slots = std::max(slots, v.size());
  p->joints.setZero(mesh.mNumVertices, static_cast<Eigen::Index>(slots));
  p->weights.setZero(mesh.mNumVertices, static_cast<Eigen::Index>(slots));
  for (size_t v = 0; v < per_vertex.size(); ++v) {
    for (size_t k = 0; k < per_vertex[v].size(); ++k) {
      const auto row = static_cast<Eigen::Index>(v), col = static_cast<Eigen::Index>(k);
      p->joints(row, col) = per_vertex[v][k].first;
      p->weights(row, col) = per_vertex[v][k].second;
    }
  }
}

struct SkinBuild {
  Binds binds;              // node → inverse bind matrix (Marionette's axes)
  std::vector<int> joints;  // node indices, in the order first met
};

// The skin (an index into *skins, added when none agrees) of a mesh whose bones are `nodes`
// with bind matrices `binds`.
int SkinFor(const std::vector<int>& nodes, const Binds& binds, std::vector<SkinBuild>* skins) {
  size_t s = 0;
  while (s < skins->size() && !Agrees((*skins)[s].binds, binds)) ++s;
  if (s == skins->size()) skins->emplace_back();
  SkinBuild& skin = (*skins)[s];
  for (int node : nodes) {
    if (skin.binds.emplace(node, binds.at(node)).second) skin.joints.push_back(node);
  }
  return static_cast<int>(s);
}

// The animated nodes (any animation's channels) by index.
std::set<int> AnimatedNodes(const aiScene& ai, const std::map<std::string, int>& names) {
  std::set<int> animated;
  for (unsigned a = 0; a < ai.mNumAnimations; ++a) {
    for (unsigned c = 0; c < ai.mAnimations[a]->mNumChannels; ++c) {
      const auto it = names.find(ai.mAnimations[a]->mChannels[c]->mNodeName.C_Str());
      if (it != names.end()) animated.insert(it->second);
    }
  }
  return animated;
}

// Animated nodes above a skin's joints become joints too, bound as they rest, so that the rig
// follows them (a joint's parent bone is its nearest joint ancestor).
void AddAnimatedAncestors(const GltfScene& scene, const std::set<int>& animated, SkinBuild* skin) {
  const auto globals = RestGlobals(scene);
  const std::vector<int> joints = skin->joints;
  for (int joint : joints) {
    for (int n = scene.nodes[static_cast<size_t>(joint)].parent; n >= 0;
         n = scene.nodes[static_cast<size_t>(n)].parent) {
      if (animated.count(n) &&
          skin->binds.emplace(n, globals[static_cast<size_t>(n)].inverse()).second) {
        skin->joints.push_back(n);
      }
    }
  }
}

// One mesh per assimp mesh, on the node that holds it (a node's second and later meshes on
// child nodes of their own), each skinned one with its skin. A skinned mesh's vertices are put
// where its node places them at rest (M, its global rest transform) and its bones' bind matrices
// become B · M⁻¹: the joint matrices' products with the vertices are the same, and the binds are
// the bones' own (rigid when the bones are), whatever the mesh node's scale.
void AddMeshes(const aiScene& ai, const Basis& c, const std::map<const aiNode*, int>& index,
               const std::map<std::string, int>& names, GltfScene* scene) {
  const auto globals = RestGlobals(*scene);
  std::vector<SkinBuild> skins;
  std::vector<std::pair<int, int>> skinned;  // (node, mesh) pairs with bones
  std::vector<std::vector<int>> bone_nodes(ai.mNumMeshes);
  for (const auto& [ai_node, node] : index) {
    for (unsigned k = 0; k < ai_node->mNumMeshes; ++k) {
      const unsigned m = ai_node->mMeshes[k];
      int holder = node;
      if (k > 0 || scene->nodes[static_cast<size_t>(node)].mesh >= 0) {
        holder = static_cast<int>(scene->nodes.size());
        GltfNode extra;
        extra.name = scene->nodes[static_cast<size_t>(node)].name + "_mesh" + std::to_string(k);
        extra.parent = node;
        scene->nodes[static_cast<size_t>(node)].children.push_back(holder);
        scene->nodes.push_back(extra);
      }
      const aiMesh& mesh = *ai.mMeshes[m];
      const Mat4 place = mesh.mNumBones > 0 ? globals[static_cast<size_t>(node)] : Mat4::Identity();
      GltfMesh out;
      out.name = mesh.mName.C_Str();
      out.primitives.push_back(MeshPrimitive(mesh, c, place));
      out.primitives.back().material = static_cast<int>(mesh.mMaterialIndex);
      scene->nodes[static_cast<size_t>(holder)].mesh = static_cast<int>(scene->meshes.size());
      Binds binds;
      for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        const auto it = names.find(mesh.mBones[b]->mName.C_Str());
        const int bone = it == names.end() ? 0 : it->second;
        bone_nodes[m].push_back(bone);
        binds.emplace(bone,
                      Conjugate(c, ToMatrix(mesh.mBones[b]->mOffsetMatrix)) * place.inverse());
      }
      if (mesh.mNumBones > 0) {
        const int skin = SkinFor(bone_nodes[m], binds, &skins);
        scene->nodes[static_cast<size_t>(holder)].skin = skin;
        skinned.emplace_back(holder, static_cast<int>(m));
      }
      scene->meshes.push_back(std::move(out));
    }
  }
  const std::set<int> animated = AnimatedNodes(ai, names);
  for (SkinBuild& skin : skins) AddAnimatedAncestors(*scene, animated, &skin);
  for (const auto& [holder, m] : skinned) {
    const GltfNode& node = scene->nodes[static_cast<size_t>(holder)];
    const SkinBuild& skin = skins[static_cast<size_t>(node.skin)];
    SetInfluences(*ai.mMeshes[m], bone_nodes[static_cast<size_t>(m)], skin.joints,
                  &scene->meshes[static_cast<size_t>(node.mesh)].primitives[0]);
  }
  for (const SkinBuild& skin : skins) {
    GltfSkin out;
    out.joints = skin.joints;
    for (int joint : skin.joints) out.inverse_bind_matrices.push_back(skin.binds.at(joint));
    scene->skins.push_back(std::move(out));
  }
}

// A channel of keys (times in seconds, strictly increasing: a key at the time of the one before
// is dropped) with `columns` values each from `value(k)`.
template <typename Key, typename Value>
GltfChannel KeyChannel(int node, GltfPath path, const Key* keys, unsigned count, double tps,
                       int columns, Value value) {
  GltfChannel channel;
  channel.node = node;
  channel.path = path;
  channel.interpolation = GltfInterpolation::kLinear;
  std::vector<Eigen::VectorXd> rows;
  for (unsigned k = 0; k < count; ++k) {
    const double t = keys[k].mTime / tps;
    if (!channel.times.empty() && !(t > channel.times.back())) continue;
    channel.times.push_back(t);
    rows.push_back(value(keys[k]));
  }
  channel.values.resize(static_cast<Eigen::Index>(rows.size()), columns);
  for (size_t r = 0; r < rows.size(); ++r) {
    channel.values.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
  }
  return channel;
}

void AddAnimations(const aiScene& ai, const Basis& c, const std::map<std::string, int>& names,
                   GltfScene* scene) {
  for (unsigned a = 0; a < ai.mNumAnimations; ++a) {
    const aiAnimation& anim = *ai.mAnimations[a];
    GltfAnimation out;
    out.name = anim.mName.C_Str();
    if (out.name.starts_with("AnimStack::")) out.name = out.name.substr(11);
    const double tps = anim.mTicksPerSecond > 0 ? anim.mTicksPerSecond : 24.0;
    for (unsigned ch = 0; ch < anim.mNumChannels; ++ch) {
      const aiNodeAnim& na = *anim.mChannels[ch];
      const auto it = names.find(na.mNodeName.C_Str());
      if (it == names.end()) continue;
      const int node = it->second;
      if (na.mNumPositionKeys > 0) {
        out.channels.push_back(KeyChannel(
            node, GltfPath::kTranslation, na.mPositionKeys, na.mNumPositionKeys, tps, 3,
            [&](const aiVectorKey& k) {
              return Eigen::VectorXd(c.s * (c.r * Vec3(k.mValue.x, k.mValue.y, k.mValue.z)));
            }));
      }
      if (na.mNumRotationKeys > 0) {
        out.channels.push_back(KeyChannel(node, GltfPath::kRotation, na.mRotationKeys,
                                          na.mNumRotationKeys, tps, 4, [&](const aiQuatKey& k) {
                                            return Eigen::VectorXd(
                                                ConjugateRotation(c, k.mValue).coeffs());
                                          }));
      }
      if (na.mNumScalingKeys > 0) {
        out.channels.push_back(KeyChannel(node, GltfPath::kScale, na.mScalingKeys,
                                          na.mNumScalingKeys, tps, 3, [&](const aiVectorKey& k) {
                                            return Eigen::VectorXd(ConjugateScale(
                                                c, Vec3(k.mValue.x, k.mValue.y, k.mValue.z)));
                                          }));
      }
    }
    scene->animations.push_back(std::move(out));
  }
}

}  // namespace

bool IsFbxPath(const std::string& path) {
  if (path.size() < 4) return false;
  std::string tail = path.substr(path.size() - 4);
  std::transform(tail.begin(), tail.end(), tail.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return tail == ".fbx";
}

namespace {

// The bytes of texture `reference` (a material's texture path): an embedded texture ("*0" or
// a name assimp knows), else a file in the FBX's folder: the path as written when it is relative
// and stays inside, then the file's name alone (FBX files often hold the absolute path of the
// machine they were made on). Nothing outside the folder is read.
GltfImage FbxImage(const aiScene& ai, const std::string& reference, const std::string& folder) {
  GltfImage image;
  std::string path = reference;
  std::replace(path.begin(), path.end(), '\\', '/');
  image.name = std::filesystem::path(path).filename().string();
  if (const aiTexture* embedded = ai.GetEmbeddedTexture(reference.c_str())) {
    if (embedded->mHeight != 0) {
      image.problem = "an uncompressed embedded texture is not read";
      return image;
    }
    const auto* bytes = reinterpret_cast<const uint8_t*>(embedded->pcData);
    image.bytes.assign(bytes, bytes + embedded->mWidth);
    return image;
  }
  image.uri = path;
  // Only the FBX's own folder: a relative path without "..", then the file's name alone.
  const std::filesystem::path relative(path);
  const bool inside = relative.is_relative() && path.find("..") == std::string::npos &&
                      !(path.size() > 1 && path[1] == ':');
  std::vector<std::filesystem::path> candidates;
  if (inside) candidates.push_back(std::filesystem::path(folder) / relative);
  candidates.push_back(std::filesystem::path(folder) / image.name);
  for (const std::filesystem::path& candidate : candidates) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(candidate, ec)) continue;
    const Result<std::string> bytes = ReadFileBytes(candidate.string());
    if (!bytes.ok()) continue;
    image.bytes.assign(bytes->begin(), bytes->end());
    return image;
  }
  image.problem = "cannot read " + path + " (looked in " + folder + ")";
  return image;
}

// Every assimp material's base colour (BASE_COLOR, else the diffuse colour; white where a
// texture that can be read is connected, which FBX's diffuse colour does not multiply) and the
// image of its base colour or diffuse texture.
void AddMaterials(const aiScene& ai, const std::string& folder, GltfScene* scene) {
  std::map<std::string, int> images;
  for (unsigned m = 0; m < ai.mNumMaterials; ++m) {
    const aiMaterial& source = *ai.mMaterials[m];
    GltfMaterial material;
    material.name = source.GetName().C_Str();
    aiColor4D color(1, 1, 1, 1);
    if (source.Get(AI_MATKEY_BASE_COLOR, color) == AI_SUCCESS ||
        source.Get(AI_MATKEY_COLOR_DIFFUSE, color) == AI_SUCCESS) {
      material.base_color << color.r, color.g, color.b, color.a;
    }
    aiString texture;
    if (source.GetTexture(aiTextureType_BASE_COLOR, 0, &texture) == AI_SUCCESS ||
        source.GetTexture(aiTextureType_DIFFUSE, 0, &texture) == AI_SUCCESS) {
      const auto [it, added] =
          images.emplace(texture.C_Str(), static_cast<int>(scene->images.size()));
      if (added) scene->images.push_back(FbxImage(ai, texture.C_Str(), folder));
      material.base_color_image = it->second;
      // The texture replaces the diffuse colour where it can be read; else the colour stays.
      if (!scene->images[static_cast<size_t>(it->second)].bytes.empty()) {
        material.base_color.head<3>().setOnes();
      }
    }
    scene->materials.push_back(std::move(material));
  }
}

}  // namespace

Result<GltfScene> ReadFbxScene(const std::string& path, std::vector<std::string>* warnings,
                               FbxConversion* conversion) {
  const std::string file(BaseName(path));
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  const aiScene* ai =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                  aiProcess_FlipUVs | aiProcess_ValidateDataStructure);
  if (ai == nullptr || ai->mRootNode == nullptr) {
    std::string reason = importer.GetErrorString();
    if (reason.empty()) reason = "not a readable FBX file";
    return MakeError(file, "", reason);
  }
  const Basis c = FileBasis(*ai);
  if (conversion != nullptr) *conversion = {c.r, c.s};
  GltfScene scene;
  std::map<std::string, int> names;
  std::map<const aiNode*, int> index;
  AddNodes(ai->mRootNode, -1, c, &scene, &names, &index);
  AddMeshes(*ai, c, index, names, &scene);
  AddAnimations(*ai, c, names, &scene);
  std::error_code ec;
  AddMaterials(*ai, std::filesystem::absolute(path, ec).parent_path().string(), &scene);
  for (const GltfNode& node : scene.nodes) {
    if (node.has_matrix) {
      warnings->push_back(file + ": node \"" + node.name +
                          "\" shears; its transform is kept as a matrix");
    }
  }
  return scene;
}

}  // namespace marionette::io
