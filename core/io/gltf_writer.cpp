#include "core/io/gltf_writer.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <sstream>
#include <vector>

#include "core/io/write_file_atomic.h"

namespace marionette::io {
namespace {

// Appends accessors and their bufferViews to one buffer.
class ModelBuilder {
 public:
  explicit ModelBuilder(tinygltf::Model* model) : model_(model) { model_->buffers.emplace_back(); }

  // `values`: count × components numbers, row-major. Returns the accessor's index.
  int AddFloats(const std::vector<float>& values, int type, int components, int target,
                bool with_bounds) {
    const int view = AddView(values.data(), values.size() * sizeof(float), target);
    tinygltf::Accessor accessor;
    accessor.bufferView = view;
    accessor.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    accessor.type = type;
    accessor.count = values.size() / static_cast<size_t>(components);
    if (with_bounds) SetBounds(values, components, &accessor);
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size()) - 1;
  }

  // Bytes in a view of their own (an image's), without a target. Returns the view's index.
  int AddBytes(const std::vector<uint8_t>& bytes) { return AddView(bytes.data(), bytes.size(), 0); }

  template <typename T>
  int AddIntegers(const std::vector<T>& values, int component_type, int type, size_t count,
                  int target) {
    tinygltf::Accessor accessor;
    accessor.bufferView = AddView(values.data(), values.size() * sizeof(T), target);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = count;
    model_->accessors.push_back(accessor);
    return static_cast<int>(model_->accessors.size()) - 1;
  }

 private:
  int AddView(const void* data, size_t bytes, int target) {
    std::vector<unsigned char>& buffer = model_->buffers[0].data;
    buffer.resize((buffer.size() + 3) / 4 * 4, 0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.size();
    view.byteLength = bytes;
    view.target = target;
    buffer.resize(buffer.size() + bytes);
    std::memcpy(buffer.data() + view.byteOffset, data, bytes);
    model_->bufferViews.push_back(view);
    return static_cast<int>(model_->bufferViews.size()) - 1;
  }

  static void SetBounds(const std::vector<float>& values, int components,
                        tinygltf::Accessor* accessor) {
    accessor->minValues.assign(static_cast<size_t>(components), 1e300);
    accessor->maxValues.assign(static_cast<size_t>(components), -1e300);
    for (size_t i = 0; i < values.size(); ++i) {
      const size_t c = i % static_cast<size_t>(components);
      accessor->minValues[c] = std::min<double>(accessor->minValues[c], values[i]);
      accessor->maxValues[c] = std::max<double>(accessor->maxValues[c], values[i]);
    }
  }

  tinygltf::Model* model_;
};

template <typename Matrix>
std::vector<float> RowMajorFloats(const Matrix& m) {
  std::vector<float> values;
  values.reserve(static_cast<size_t>(m.size()));
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) values.push_back(static_cast<float>(m(r, c)));
  }
  return values;
}

// Unit normals in float (the validator checks their length in float).
std::vector<float> UnitFloats(const MatX3d& normals) {
  MatX3d unit = normals;
  for (Eigen::Index r = 0; r < unit.rows(); ++r) unit.row(r).normalize();
  return RowMajorFloats(unit);
}

// Weights of slots [first, first + 4) of every vertex, renormalised in float over all 8 slots.
std::vector<float> WeightFloats(const GltfPrimitive& p, int first) {
  std::vector<float> values;
  for (Eigen::Index v = 0; v < p.weights.rows(); ++v) {
    float w[8], sum = 0;
    for (int k = 0; k < 8; ++k) sum += (w[k] = static_cast<float>(p.weights(v, k)));
    for (int k = first; k < first + 4; ++k) values.push_back(sum > 0 ? w[k] / sum : 0.0F);
  }
  return values;
}

std::vector<uint16_t> JointShorts(const GltfPrimitive& p, int first) {
  std::vector<uint16_t> values;
  for (Eigen::Index v = 0; v < p.joints.rows(); ++v) {
    for (int k = first; k < first + 4; ++k) {
      values.push_back(p.weights(v, k) > 0 ? static_cast<uint16_t>(p.joints(v, k)) : 0);
    }
  }
  return values;
}

void AddSkinAttributes(const GltfPrimitive& p, ModelBuilder* b, tinygltf::Primitive* out) {
  if (p.joints.rows() == 0) return;
  const bool eight = (p.weights.rightCols(4).array() > 0).any();
  for (int set = 0; set < (eight ? 2 : 1); ++set) {
    const std::string n = std::to_string(set);
    out->attributes["JOINTS_" + n] = b->AddIntegers(
        JointShorts(p, 4 * set), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_VEC4,
        static_cast<size_t>(p.joints.rows()), TINYGLTF_TARGET_ARRAY_BUFFER);
    out->attributes["WEIGHTS_" + n] = b->AddFloats(WeightFloats(p, 4 * set), TINYGLTF_TYPE_VEC4, 4,
                                                   TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
}

tinygltf::Primitive WritePrimitive(const GltfPrimitive& p, ModelBuilder* b) {
  tinygltf::Primitive out;
  out.mode = TINYGLTF_MODE_TRIANGLES;
  out.attributes["POSITION"] = b->AddFloats(RowMajorFloats(p.positions), TINYGLTF_TYPE_VEC3, 3,
                                            TINYGLTF_TARGET_ARRAY_BUFFER, true);
  if (p.normals.rows() > 0) {
    out.attributes["NORMAL"] = b->AddFloats(UnitFloats(p.normals), TINYGLTF_TYPE_VEC3, 3,
                                            TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  if (p.uvs.rows() > 0) {
    out.attributes["TEXCOORD_0"] = b->AddFloats(RowMajorFloats(p.uvs), TINYGLTF_TYPE_VEC2, 2,
                                                TINYGLTF_TARGET_ARRAY_BUFFER, false);
  }
  AddSkinAttributes(p, b, &out);
  out.material = p.material;
  if (p.triangles.rows() == 0) return out;  // no faces: no indices (an accessor needs count ≥ 1)
  std::vector<uint32_t> indices;
  for (Eigen::Index f = 0; f < p.triangles.rows(); ++f) {
    for (int k = 0; k < 3; ++k) indices.push_back(static_cast<uint32_t>(p.triangles(f, k)));
  }
  out.indices = b->AddIntegers(indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                               indices.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  return out;
}

tinygltf::Node WriteNode(const GltfNode& node) {
  tinygltf::Node out;
  out.name = node.name;
  out.children = node.children;
  out.mesh = node.mesh;
  out.skin = node.skin;
  if (node.has_matrix) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) out.matrix.push_back(node.matrix(r, c));
    }
    return out;
  }
  if (node.translation != Vec3::Zero()) {
    out.translation.assign(node.translation.data(), node.translation.data() + 3);
  }
  const Quat q = node.rotation.normalized();
  if (!q.isApprox(Quat::Identity(), 0)) out.rotation = {q.x(), q.y(), q.z(), q.w()};
  if (node.scale != Vec3::Ones()) out.scale.assign(node.scale.data(), node.scale.data() + 3);
  return out;
}

tinygltf::Skin WriteSkin(const GltfSkin& skin, ModelBuilder* b) {
  tinygltf::Skin out;
  out.name = skin.name;
  out.joints = skin.joints;
  out.skeleton = skin.skeleton;
  std::vector<float> matrices;
  for (const Eigen::Matrix4d& m : skin.inverse_bind_matrices) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) matrices.push_back(static_cast<float>(m(r, c)));
    }
  }
  out.inverseBindMatrices = b->AddFloats(matrices, TINYGLTF_TYPE_MAT4, 16, 0, false);
  return out;
}

tinygltf::Animation WriteAnimation(const GltfAnimation& animation, ModelBuilder* b) {
  tinygltf::Animation out;
  out.name = animation.name;
  for (const GltfChannel& channel : animation.channels) {
    std::vector<float> times(channel.times.begin(), channel.times.end());
    tinygltf::AnimationSampler sampler;
    sampler.input = b->AddFloats(times, TINYGLTF_TYPE_SCALAR, 1, 0, true);
    const int width = static_cast<int>(channel.values.cols());
    sampler.output =
        b->AddFloats(RowMajorFloats(channel.values),
                     width == 4 ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, width, 0, false);
    sampler.interpolation = GltfInterpolationName(channel.interpolation);
    out.samplers.push_back(sampler);
    tinygltf::AnimationChannel target;
    target.sampler = static_cast<int>(out.samplers.size()) - 1;
    target.target_node = channel.node;
    target.target_path = GltfPathName(channel.path);
    out.channels.push_back(target);
  }
  return out;
}

// Each image in a buffer view of its own (GLB's BIN chunk, or the .gltf's data URI buffer), with a
// texture that samples it (the default sampler: linear, repeat).
void AddImages(const GltfScene& scene, ModelBuilder* b, tinygltf::Model* model) {
  for (const GltfImage& image : scene.images) {
    tinygltf::Image out;
    out.name = image.name;
    out.mimeType = image.mime_type;
    out.bufferView = b->AddBytes(image.bytes);
    model->images.push_back(out);
    tinygltf::Texture texture;
    texture.source = static_cast<int>(model->images.size()) - 1;
    model->textures.push_back(texture);
  }
}

// A material of the base colour only: a dielectric (metallic 0), fully rough.
tinygltf::Material WriteMaterial(const GltfMaterial& material) {
  tinygltf::Material out;
  out.name = material.name;
  out.pbrMetallicRoughness.baseColorFactor.assign(material.base_color.data(),
                                                  material.base_color.data() + 4);
  out.pbrMetallicRoughness.baseColorTexture.index = material.base_color_image;
  out.pbrMetallicRoughness.baseColorTexture.texCoord = 0;
  out.pbrMetallicRoughness.metallicFactor = 0;
  out.pbrMetallicRoughness.roughnessFactor = 1;
  return out;
}

tinygltf::Model Model(const GltfScene& scene) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Marionette";
  ModelBuilder builder(&model);
  for (const GltfNode& node : scene.nodes) model.nodes.push_back(WriteNode(node));
  for (const GltfMesh& mesh : scene.meshes) {
    tinygltf::Mesh out;
    out.name = mesh.name;
    for (const GltfPrimitive& p : mesh.primitives)
      out.primitives.push_back(WritePrimitive(p, &builder));
    model.meshes.push_back(out);
  }
  for (const GltfSkin& skin : scene.skins) model.skins.push_back(WriteSkin(skin, &builder));
  AddImages(scene, &builder, &model);
  for (const GltfMaterial& m : scene.materials) model.materials.push_back(WriteMaterial(m));
  for (const GltfAnimation& a : scene.animations) {
    model.animations.push_back(WriteAnimation(a, &builder));
  }
  tinygltf::Scene root;
  root.nodes = scene.scene_roots;
  for (size_t n = 0; root.nodes.empty() && n < scene.nodes.size(); ++n) {
    if (scene.nodes[n].parent < 0) root.nodes.push_back(static_cast<int>(n));
  }  // no scene given: every root of the node forest, as the reader reads such a file
  model.scenes.push_back(root);
  model.defaultScene = 0;
  if (model.buffers[0].data.empty()) model.buffers.clear();
  return model;
}

}  // namespace

std::string GltfBytes(const GltfScene& scene, bool binary) {
  const tinygltf::Model model = Model(scene);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary);
  return out.str();
}

Status WriteGltf(const GltfScene& scene, const std::string& path) {
  return WriteFileAtomic(path, GltfBytes(scene, path.ends_with(".glb")));
}

}  // namespace marionette::io
