#include "core/io/gltf_node_reader.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "core/base/error_location.h"
#include "core/io/gltf_place.h"

namespace marionette::io {
namespace {

// A matrix counts as translation · rotation · scale when rebuilding it from them matches every
// entry to this fraction of its largest entry (double rounding, not float noise).
constexpr double kTrsTolerance = 1e-12;

std::string NodePlace(const tinygltf::Model& model, size_t index) {
  return GltfPlace("nodes", index, model.nodes[index].name);
}

// "" when `values` holds 0 or `size` finite numbers, else the problem with property `name`.
std::string CheckNumbers(const std::vector<double>& values, size_t size, std::string_view name) {
  if (!values.empty() && values.size() != size) {
    return std::string(name) + " has " + std::to_string(values.size()) + " numbers, expected " +
           std::to_string(size);
  }
  for (double value : values) {
    if (!std::isfinite(value)) return std::string(name) + " is not finite";
  }
  return {};
}

std::string CheckTransform(const tinygltf::Node& node) {
  for (const std::string& problem :
       {CheckNumbers(node.translation, 3, "translation"),
        CheckNumbers(node.rotation, 4, "rotation"), CheckNumbers(node.scale, 3, "scale"),
        CheckNumbers(node.matrix, 16, "matrix")}) {
    if (!problem.empty()) return problem;
  }
  if (node.rotation.size() == 4 &&
      std::all_of(node.rotation.begin(), node.rotation.end(), [](double c) { return c == 0; })) {
    return "rotation has zero length";
  }
  const bool has_trs = !node.translation.empty() || !node.rotation.empty() || !node.scale.empty();
  if (!node.matrix.empty() && has_trs) return "has both a matrix and translation/rotation/scale";
  if (!node.matrix.empty() && (node.matrix[3] != 0 || node.matrix[7] != 0 || node.matrix[11] != 0 ||
                               node.matrix[15] != 1)) {
    return "matrix is not affine (its last row is not 0 0 0 1)";
  }
  return {};
}

// Sets node->translation, rotation and scale from `m` when it is exactly a TRS matrix.
bool DecomposeTrs(const Eigen::Matrix4d& m, GltfNode* node) {
  const Mat3 linear = m.topLeftCorner<3, 3>();
  const Vec3 scale = linear.colwise().norm().transpose();
  if (!(scale.array() > 0).all()) return false;
  const Mat3 rotation = linear * scale.cwiseInverse().asDiagonal();
  if (rotation.determinant() <= 0) return false;
  const Quat quaternion = Quat(rotation).normalized();
  Eigen::Matrix4d rebuilt = Eigen::Matrix4d::Identity();
  rebuilt.topLeftCorner<3, 3>() = quaternion.toRotationMatrix() * scale.asDiagonal();
  rebuilt.topRightCorner<3, 1>() = m.topRightCorner<3, 1>();
  const double tolerance = kTrsTolerance * std::max(1.0, m.cwiseAbs().maxCoeff());
  if ((rebuilt - m).cwiseAbs().maxCoeff() > tolerance) return false;
  node->translation = m.topRightCorner<3, 1>();
  node->rotation = quaternion;
  node->scale = scale;
  return true;
}

void SetTransform(const tinygltf::Node& source, GltfNode* node) {
  if (source.translation.size() == 3) {
    node->translation = Vec3(source.translation[0], source.translation[1], source.translation[2]);
  }
  if (source.rotation.size() == 4) {
    // glTF stores x, y, z, w; Eigen's constructor takes w first.
    node->rotation =
        Quat(source.rotation[3], source.rotation[0], source.rotation[1], source.rotation[2])
            .normalized();
  }
  if (source.scale.size() == 3)
    node->scale = Vec3(source.scale[0], source.scale[1], source.scale[2]);
  if (source.matrix.size() == 16) {
    const Eigen::Matrix4d matrix = Eigen::Map<const Eigen::Matrix4d>(source.matrix.data());
    if (!DecomposeTrs(matrix, node)) {  // column-major, as glTF stores it
      node->has_matrix = true;
      node->matrix = matrix;
    }
  }
}

Result<GltfNode> ReadNode(const tinygltf::Model& model, size_t index, std::string_view file) {
  const tinygltf::Node& source = model.nodes[index];
  const std::string place = NodePlace(model, index);
  GltfNode node;
  node.name = source.name;
  if (source.mesh != -1 && !GltfIndexValid(source.mesh, model.meshes.size())) {
    return MakeError(file, place, GltfIndexProblem("mesh", source.mesh, model.meshes.size()));
  }
  if (source.skin != -1 && !GltfIndexValid(source.skin, model.skins.size())) {
    return MakeError(file, place, GltfIndexProblem("skin", source.skin, model.skins.size()));
  }
  if (source.skin != -1 && source.mesh == -1)
    return MakeError(file, place, "has a skin but no mesh");
  node.mesh = source.mesh;
  node.skin = source.skin;
  const std::string problem = CheckTransform(source);
  if (!problem.empty()) return MakeError(file, place, problem);
  SetTransform(source, &node);
  return node;
}

// Sets children and parents; errors for bad child indices and nodes with two parents.
Status LinkChildren(const tinygltf::Model& model, std::vector<GltfNode>* nodes,
                    std::string_view file) {
  for (size_t i = 0; i < nodes->size(); ++i) {
    const std::vector<int>& children = model.nodes[i].children;
    const std::string place = NodePlace(model, i);
    std::set<int> seen;
    for (size_t k = 0; k < children.size(); ++k) {
      const int child = children[k];
      if (!GltfIndexValid(child, nodes->size())) {
        return MakeError(file, place + ".children[" + std::to_string(k) + "]",
                         GltfIndexProblem("node", child, nodes->size()));
      }
      if (!seen.insert(child).second) {
        return MakeError(file, place + ".children",
                         "lists " + GltfPlace("nodes", static_cast<size_t>(child)) + " twice");
      }
      GltfNode& node = (*nodes)[static_cast<size_t>(child)];
      if (node.parent != -1) {
        return MakeError(file, NodePlace(model, static_cast<size_t>(child)),
                         "child of both " + GltfPlace("nodes", static_cast<size_t>(node.parent)) +
                             " and " + GltfPlace("nodes", i));
      }
      node.parent = static_cast<int>(i);
      (*nodes)[i].children.push_back(child);
    }
  }
  return Status::Ok();
}

// "nodes[a] -> nodes[b] -> nodes[a]": the cycle through `start`, each node a child of the one
// before. `up` lists nodes from `start` upwards: start, its parent, its grandparent, ...
std::string CycleText(const std::vector<int>& up) {
  std::string text = GltfPlace("nodes", static_cast<size_t>(up.front()));
  for (auto it = up.rbegin(); it != up.rend(); ++it) {
    text += " -> " + GltfPlace("nodes", static_cast<size_t>(*it));
  }
  return text;
}

// With at most one parent per node, a cycle is a loop of parent links; walks up from each node.
Status CheckNoCycles(const tinygltf::Model& model, const std::vector<GltfNode>& nodes,
                     std::string_view file) {
  enum State { kUnvisited, kOnPath, kDone };
  std::vector<State> state(nodes.size(), kUnvisited);
  for (size_t i = 0; i < nodes.size(); ++i) {
    std::vector<int> path;
    int j = static_cast<int>(i);
    while (j != -1 && state[static_cast<size_t>(j)] == kUnvisited) {
      state[static_cast<size_t>(j)] = kOnPath;
      path.push_back(j);
      j = nodes[static_cast<size_t>(j)].parent;
    }
    if (j != -1 && state[static_cast<size_t>(j)] == kOnPath) {
      const std::vector<int> up(std::find(path.begin(), path.end(), j), path.end());
      return MakeError(file, NodePlace(model, static_cast<size_t>(j)),
                       "is its own descendant (" + CycleText(up) + ")");
    }
    for (int k : path) state[static_cast<size_t>(k)] = kDone;
  }
  return Status::Ok();
}

}  // namespace

Result<std::vector<GltfNode>> ReadGltfNodes(const tinygltf::Model& model, std::string_view file) {
  std::vector<GltfNode> nodes;
  nodes.reserve(model.nodes.size());
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    Result<GltfNode> node = ReadNode(model, i, file);
    if (!node.ok()) return node.error();
    nodes.push_back(std::move(node).value());
  }
  Status status = LinkChildren(model, &nodes, file);
  if (!status.ok()) return status.error();
  status = CheckNoCycles(model, nodes, file);
  if (!status.ok()) return status.error();
  return nodes;
}

Result<std::vector<int>> ReadGltfSceneRoots(const tinygltf::Model& model,
                                            const std::vector<GltfNode>& nodes,
                                            std::string_view file) {
  if (model.defaultScene != -1 && !GltfIndexValid(model.defaultScene, model.scenes.size())) {
    return MakeError(file, "scene",
                     GltfIndexProblem("scene", model.defaultScene, model.scenes.size()));
  }
  std::vector<int> roots;
  if (model.scenes.empty()) {
    for (size_t i = 0; i < nodes.size(); ++i) {
      if (nodes[i].parent == -1) roots.push_back(static_cast<int>(i));
    }
    return roots;
  }
  const size_t scene = model.defaultScene == -1 ? 0 : static_cast<size_t>(model.defaultScene);
  const std::string place = GltfPlace("scenes", scene, model.scenes[scene].name) + ".nodes";
  std::set<int> seen;
  for (const int node : model.scenes[scene].nodes) {
    const std::string at = place + "[" + std::to_string(roots.size()) + "]";
    if (!GltfIndexValid(node, nodes.size())) {
      return MakeError(file, at, GltfIndexProblem("node", node, nodes.size()));
    }
    const int parent = nodes[static_cast<size_t>(node)].parent;
    const std::string named = GltfPlace("nodes", static_cast<size_t>(node));
    if (parent != -1) {
      return MakeError(file, at,
                       named + " is not a root (a child of " +
                           GltfPlace("nodes", static_cast<size_t>(parent)) + ")");
    }
    if (!seen.insert(node).second) return MakeError(file, place, "lists " + named + " twice");
    roots.push_back(node);
  }
  return roots;
}

}  // namespace marionette::io
