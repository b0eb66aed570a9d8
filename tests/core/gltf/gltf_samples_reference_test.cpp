// An independent check of Marionette's glTF evaluation (io::ReadGltf, then LocalTransforms,
// GlobalTransforms, JointMatrices and PrimitivePositions) on every sample in ../shared/data/gltf.
// The reference reads each file a second time by itself (JSON by nlohmann::json; buffers from
// the .bin file, the GLB BIN chunk or base64 data: URIs; accessors decoded here) and evaluates it
// straight from the glTF 2.0 specification: samplers per Appendix C (STEP, LINEAR with
// shortest-path slerp for rotations, CUBICSPLINE with tangents scaled by the key interval, times
// outside the keys clamped), node translation · rotation · scale or matrix, global transforms
// down the node forest, joint matrices = global(joint) · inverseBindMatrix, and skinning with the
// weights renormalised and the skinned mesh node's own transform ignored. No code of core/gltf or
// core/io/gltf_* takes part in the reference.
//
// Every node's global transform, every skin's joint matrices and every primitive's world positions
// must agree to 1e-5 × the diagonal of the bounding box of the file's meshes at rest (world
// space; the nodes' origins when a file has no mesh). A transform's error is the furthest it moves
// a point within half that diagonal of the origin: |Δtranslation| + diagonal / 2 · |Δlinear|_F.
// The suite prints the largest errors per file when it ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/gltf/gltf_evaluation.h"
#include "core/io/gltf_reader.h"
#include "tests/support/test_data.h"

namespace marionette::gltf {
namespace {

using Json = nlohmann::json;
using Bytes = std::vector<unsigned char>;
using Mat4 = Eigen::Matrix4d;
using Mat4List = std::vector<Mat4, Eigen::aligned_allocator<Mat4>>;
using Rows = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vec = Eigen::VectorXd;

// Every glTF file under ../shared/data/gltf (EverySharedSampleIsListed keeps the list complete).
const std::vector<std::string> kSampleFiles = {"gltf/Fox/Fox.glb",
                                               "gltf/InterpolationTest/InterpolationTest.glb",
                                               "gltf/RecursiveSkeletons/RecursiveSkeletons.glb",
                                               "gltf/RiggedFigure/RiggedFigure.glb",
                                               "gltf/RiggedSimple/RiggedSimple.gltf",
                                               "gltf/RiggedSimple/RiggedSimple-current.glb",
                                               "gltf/SimpleSkin/SimpleSkin.gltf",
                                               "gltf/SkinSamplerTest/SkinSamplerTest.gltf"};

constexpr double kRelativeTolerance = 1e-5;

// ---------------------------------------------------------------------------------------------
// The reference: reading.

Bytes ReadBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

Bytes DecodeBase64(const std::string& text) {
  Bytes out;
  uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    if (c >= '0' && c <= '9') v = c - '0' + 52;
    if (c == '+') v = 62;
    if (c == '/') v = 63;
    if (v < 0) continue;  // '=' padding
    bits = (bits << 6) | static_cast<uint32_t>(v);
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<unsigned char>((bits >> count) & 0xffu));
    }
  }
  return out;
}

uint32_t U32(const Bytes& b, size_t at) {  // little-endian
  return uint32_t{b.at(at)} | uint32_t{b.at(at + 1)} << 8 | uint32_t{b.at(at + 2)} << 16 |
         uint32_t{b.at(at + 3)} << 24;
}

struct Reference {
  Json doc;
  std::vector<Bytes> buffers;
  std::string error;  // "" when the file was read
};

Reference LoadReference(const std::string& path) {
  Reference ref;
  try {
    const Bytes file = ReadBytes(path);
    Bytes bin;
    if (file.size() >= 12 && std::memcmp(file.data(), "glTF", 4) == 0) {
      // GLB: a 12-byte header, then chunks of (length, type, data): JSON first, then BIN.
      for (size_t at = 12; at + 8 <= file.size(); at += 8 + U32(file, at)) {
        const auto begin = file.begin() + static_cast<std::ptrdiff_t>(at + 8);
        const auto end = begin + static_cast<std::ptrdiff_t>(U32(file, at));
        if (U32(file, at + 4) == 0x4E4F534Au) ref.doc = Json::parse(begin, end);
        if (U32(file, at + 4) == 0x004E4942u && bin.empty()) bin.assign(begin, end);
      }
    } else {
      ref.doc = Json::parse(file.begin(), file.end());
    }
    for (const Json& buffer : ref.doc.value("buffers", Json::array())) {
      const std::string uri = buffer.value("uri", "");
      if (uri.empty()) {
        ref.buffers.push_back(bin);
      } else if (uri.rfind("data:", 0) == 0) {
        ref.buffers.push_back(DecodeBase64(uri.substr(uri.find(',') + 1)));
      } else {
        ref.buffers.push_back(ReadBytes(std::filesystem::path(path).parent_path() / uri));
      }
    }
  } catch (const std::exception& e) {
    ref.error = path + ": " + e.what();
  }
  return ref;
}

double Component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case 5120: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case 5121:
      return normalized ? *p / 255.0 : *p;
    case 5122: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case 5123: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case 5125: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    case 5126: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
  throw std::runtime_error("componentType " + std::to_string(type));
}

// Accessor `index`: #count rows of its components (matrices column-major), normalised integers
// mapped to [0, 1] or [−1, 1].
Rows Accessor(const Reference& ref, int index) {
  const Json& a = ref.doc["accessors"][static_cast<size_t>(index)];
  const std::map<std::string, int> components_of = {
      {"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}};
  const int components = components_of.at(a["type"].get<std::string>());
  const int type = a["componentType"].get<int>();
  const size_t size = type == 5120 || type == 5121 ? 1 : type == 5122 || type == 5123 ? 2 : 4;
  if (a.contains("sparse")) throw std::runtime_error("sparse accessors are not decoded here");
  Rows out = Rows::Zero(a["count"].get<Eigen::Index>(), components);
  if (!a.contains("bufferView")) return out;
  const Json& view = ref.doc["bufferViews"][a["bufferView"].get<size_t>()];
  const Bytes& buffer = ref.buffers.at(view["buffer"].get<size_t>());
  const size_t stride = view.value("byteStride", size * static_cast<size_t>(components));
  const size_t base = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  const bool normalized = a.value("normalized", false);
  for (Eigen::Index i = 0; i < out.rows(); ++i) {
    for (int c = 0; c < components; ++c) {
      const size_t at = base + static_cast<size_t>(i) * stride + static_cast<size_t>(c) * size;
      if (at + size > buffer.size()) throw std::runtime_error("accessor past its buffer");
      out(i, c) = Component(&buffer[at], type, normalized);
    }
  }
  return out;
}

// Vertex v of #V by 3 positions as a homogeneous point.
Eigen::Vector4d Point(const Rows& positions, Eigen::Index v) {
  return Eigen::Vector4d(positions(v, 0), positions(v, 1), positions(v, 2), 1);
}

Vec Numbers(const Json& array) {
  Vec v(static_cast<Eigen::Index>(array.size()));
  for (size_t i = 0; i < array.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = array[i].get<double>();
  return v;
}

// ---------------------------------------------------------------------------------------------
// The reference: evaluation.

// Spherical linear interpolation of unit quaternions (4-vectors) along the shorter arc.
Vec Slerp(const Vec& a, Vec b, double u) {
  if (a.dot(b) < 0) b = -b;
  const double angle = 2 * std::atan2((a - b).norm(), (a + b).norm());  // between a and b
  if (angle < 1e-12) return ((1 - u) * a + u * b).normalized();
  return (std::sin((1 - u) * angle) * a + std::sin(u * angle) * b) / std::sin(angle);
}

// The output of a sampler (key times `in`, values `out`) at t; rotations come out unit.
Vec Sample(const Rows& in, const Rows& out, const std::string& interpolation, bool rotation,
           double t) {
  const bool cubic = interpolation == "CUBICSPLINE";
  // Key k's value; for CUBICSPLINE part 0 is its in-tangent, 2 its out-tangent.
  auto key = [&](Eigen::Index k, int part) -> Vec {
    return out.row(cubic ? 3 * k + part : k).transpose();
  };
  auto unit = [&](const Vec& v) -> Vec { return rotation ? Vec(v.normalized()) : v; };
  const Eigen::Index n = in.rows();
  if (t <= in(0, 0)) return unit(key(0, 1));
  if (t >= in(n - 1, 0)) return unit(key(n - 1, 1));
  Eigen::Index k = 0;
  while (in(k + 1, 0) <= t) ++k;
  const double td = in(k + 1, 0) - in(k, 0), u = (t - in(k, 0)) / td, u2 = u * u, u3 = u2 * u;
  if (interpolation == "STEP") return unit(key(k, 1));
  if (cubic) {
    return unit((2 * u3 - 3 * u2 + 1) * key(k, 1) + td * (u3 - 2 * u2 + u) * key(k, 2) +
                (-2 * u3 + 3 * u2) * key(k + 1, 1) + td * (u3 - u2) * key(k + 1, 0));
  }
  if (rotation) return Slerp(key(k, 1).normalized(), key(k + 1, 1).normalized(), u);
  return (1 - u) * key(k, 1) + u * key(k + 1, 1);
}

// Every node's global transform at time t of animation `animation` (−1: none).
Mat4List RefGlobals(const Reference& ref, int animation, double t) {
  const Json& nodes = ref.doc["nodes"];
  const size_t n = nodes.size();
  std::vector<Vec> translation(n), rotation(n), scale(n);  // rotation: x, y, z, w
  for (size_t i = 0; i < n; ++i) {
    translation[i] = nodes[i].contains("translation") ? Numbers(nodes[i]["translation"])
                                                      : Vec(Eigen::Vector3d::Zero());
    rotation[i] = nodes[i].contains("rotation") ? Numbers(nodes[i]["rotation"])
                                                : Vec(Eigen::Vector4d(0, 0, 0, 1));
    scale[i] =
        nodes[i].contains("scale") ? Numbers(nodes[i]["scale"]) : Vec(Eigen::Vector3d::Ones());
  }
  if (animation >= 0) {
    const Json& anim = ref.doc["animations"][static_cast<size_t>(animation)];
    for (const Json& channel : anim["channels"]) {
      const Json& target = channel["target"];
      const std::string path = target["path"].get<std::string>();
      if (!target.contains("node") || path == "weights") continue;
      const Json& sampler = anim["samplers"][channel["sampler"].get<size_t>()];
      const Vec v = Sample(Accessor(ref, sampler["input"].get<int>()),
                           Accessor(ref, sampler["output"].get<int>()),
                           sampler.value("interpolation", "LINEAR"), path == "rotation", t);
      const size_t node = target["node"].get<size_t>();
      (path == "translation" ? translation : path == "rotation" ? rotation : scale)[node] = v;
    }
  }
  Mat4List locals(n, Mat4::Identity());
  std::vector<int> parent(n, -1);
  for (size_t i = 0; i < n; ++i) {
    for (const Json& child : nodes[i].value("children", Json::array()))
      parent[child.get<size_t>()] = static_cast<int>(i);
    if (nodes[i].contains("matrix")) {
      locals[i] = Eigen::Map<const Mat4>(Numbers(nodes[i]["matrix"]).data());  // column-major
    } else {
      const Eigen::Quaterniond q(rotation[i][3], rotation[i][0], rotation[i][1], rotation[i][2]);
      locals[i].topLeftCorner<3, 3>() =
          q.normalized().toRotationMatrix() * Eigen::Vector3d(scale[i]).asDiagonal();
      locals[i].topRightCorner<3, 1>() = translation[i];
    }
  }
  Mat4List globals(n, Mat4::Identity());
  std::vector<size_t> stack;  // nodes whose global is known and whose children are not yet done
  for (size_t i = 0; i < n; ++i) {
    if (parent[i] < 0) {
      globals[i] = locals[i];
      stack.push_back(i);
    }
  }
  while (!stack.empty()) {
    const size_t i = stack.back();
    stack.pop_back();
    for (const Json& child : nodes[i].value("children", Json::array())) {
      globals[child.get<size_t>()] = globals[i] * locals[child.get<size_t>()];
      stack.push_back(child.get<size_t>());
    }
  }
  return globals;
}

Mat4List RefJointMatrices(const Reference& ref, size_t skin, const Mat4List& globals) {
  const Json& s = ref.doc["skins"][skin];
  const Rows inverse_binds = s.contains("inverseBindMatrices")
                                 ? Accessor(ref, s["inverseBindMatrices"].get<int>())
                                 : Rows();
  Mat4List joints;
  for (size_t j = 0; j < s["joints"].size(); ++j) {
    Mat4 inverse_bind = Mat4::Identity();
    if (inverse_binds.rows() > 0)
      inverse_bind = Eigen::Map<const Mat4>(inverse_binds.row(static_cast<Eigen::Index>(j)).data());
    joints.push_back(globals[s["joints"][j].get<size_t>()] * inverse_bind);
  }
  return joints;
}

// World positions (#V by 3) of primitive `primitive` of the mesh on node `node`. A vertex whose
// weights sum to 0 (the specification leaves it undefined; the samples have none) stays at its
// mesh-space position, as Marionette documents.
Rows RefPositions(const Reference& ref, size_t node, size_t primitive, const Mat4List& globals) {
  const Json& n = ref.doc["nodes"][node];
  const Json& attributes =
      ref.doc["meshes"][n["mesh"].get<size_t>()]["primitives"][primitive]["attributes"];
  const Rows rest = Accessor(ref, attributes["POSITION"].get<int>());
  Rows out(rest.rows(), 3);
  if (!n.contains("skin") || !attributes.contains("WEIGHTS_0")) {
    for (Eigen::Index v = 0; v < rest.rows(); ++v)
      out.row(v) = (globals[node] * Point(rest, v)).head<3>().transpose();
    return out;
  }
  const Mat4List joints = RefJointMatrices(ref, n["skin"].get<size_t>(), globals);
  std::vector<Rows> joint_sets, weight_sets;
  for (int set = 0; attributes.contains("WEIGHTS_" + std::to_string(set)); ++set) {
    joint_sets.push_back(Accessor(ref, attributes["JOINTS_" + std::to_string(set)].get<int>()));
    weight_sets.push_back(Accessor(ref, attributes["WEIGHTS_" + std::to_string(set)].get<int>()));
  }
  for (Eigen::Index v = 0; v < rest.rows(); ++v) {
    Mat4 blended = Mat4::Zero();
    double total = 0;
    for (size_t set = 0; set < weight_sets.size(); ++set) {
      for (int k = 0; k < 4; ++k) {
        const double w = weight_sets[set](v, k);
        total += w;
        blended += w * joints.at(static_cast<size_t>(joint_sets[set](v, k)));
      }
    }
    if (total > 0) {
      out.row(v) = (blended / total * Point(rest, v)).head<3>().transpose();
    } else {
      out.row(v) = rest.row(v);
    }
  }
  return out;
}

// The diagonal of the bounding box of every primitive at rest in world space (of the nodes'
// origins when there is no mesh).
double Diagonal(const Reference& ref) {
  const Mat4List globals = RefGlobals(ref, -1, 0);
  Eigen::AlignedBox3d box;
  const Json& nodes = ref.doc["nodes"];
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (!nodes[i].contains("mesh")) continue;
    const size_t count = ref.doc["meshes"][nodes[i]["mesh"].get<size_t>()]["primitives"].size();
    for (size_t p = 0; p < count; ++p) {
      const Rows positions = RefPositions(ref, i, p, globals);
      for (Eigen::Index v = 0; v < positions.rows(); ++v) box.extend(Point(positions, v).head<3>());
    }
  }
  if (box.isEmpty()) {
    for (const Mat4& g : globals) box.extend(Eigen::Vector3d(g.topRightCorner<3, 1>()));
  }
  return box.diagonal().norm();
}

// ---------------------------------------------------------------------------------------------
// The comparison.

struct Case {
  std::string file;  // relative to ../shared/data
  int animation = -1;
  double t = 0;
  std::string label;  // of the time
};

const Reference& CachedReference(const std::string& file) {
  static std::map<std::string, Reference> cache;
  auto it = cache.find(file);
  if (it == cache.end())
    it = cache.emplace(file, LoadReference(testing::SharedDataPath(file))).first;
  return it->second;
}

const Result<io::GltfScene>& CachedScene(const std::string& file) {
  static std::map<std::string, Result<io::GltfScene>> cache;
  auto it = cache.find(file);
  if (it == cache.end())
    it = cache.emplace(file, io::ReadGltf(testing::SharedDataPath(file))).first;
  return it->second;
}

// Per file: the rest pose, and for each animation t = 0, the middle and the end of its keys, a
// time between its first sampler's first two keys, one at 61.3% of its keys (between keys in
// every sample; in SkinSamplerTest's "linear" it is where a rotation takes the shorter arc) and
// a time past the end.
std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (const std::string& file : kSampleFiles) {
    cases.push_back({file, -1, 0, "rest"});
    if (!testing::HasSharedData(file)) continue;
    const Reference& ref = CachedReference(file);
    if (!ref.error.empty()) continue;  // the rest case reports it
    const Json animations = ref.doc.value("animations", Json::array());
    for (size_t a = 0; a < animations.size(); ++a) {
      double first = std::numeric_limits<double>::infinity(), last = -first, between = 0;
      try {
        for (const Json& sampler : animations[a]["samplers"]) {
          const Rows in = Accessor(ref, sampler["input"].get<int>());
          first = std::min(first, in.minCoeff());
          last = std::max(last, in.maxCoeff());
        }
        const Rows keys = Accessor(ref, animations[a]["samplers"][0]["input"].get<int>());
        if (keys.rows() > 1) between = keys(0, 0) + 0.37 * (keys(1, 0) - keys(0, 0));
      } catch (const std::exception&) {
        first = last = 0;  // the cases report the problem
      }
      const int index = static_cast<int>(a);
      cases.push_back({file, index, 0, "zero"});
      cases.push_back({file, index, (first + last) / 2, "mid"});
      cases.push_back({file, index, last, "end"});
      cases.push_back({file, index, between, "between"});
      cases.push_back({file, index, first + 0.613 * (last - first), "late"});
      cases.push_back({file, index, last + 0.5, "after"});
    }
  }
  return cases;
}

void PrintTo(const Case& c, std::ostream* out) {
  *out << c.file << " animation " << c.animation << " t = " << c.t << " (" << c.label << ")";
}

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  std::string name = std::filesystem::path(info.param.file).filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  if (info.param.animation >= 0) name += "_anim" + std::to_string(info.param.animation);
  return name + "_" + info.param.label;
}

// The furthest two affine maps send a point within `radius` of the origin apart (a bound).
double TransformError(const Mat4& a, const Mat4& b, double radius) {
  const Mat4 d = a - b;
  return d.topRightCorner<3, 1>().norm() + radius * d.topLeftCorner<3, 3>().norm();
}

struct FileErrors {
  int cases = 0;
  double diagonal = 0;
  double node = 0;    // global transforms and joint matrices
  double vertex = 0;  // primitive positions
};

std::map<std::string, FileErrors>& Errors() {
  static std::map<std::string, FileErrors> errors;
  return errors;
}

class GltfSamplesReference : public ::testing::TestWithParam<Case> {
 protected:
  static void TearDownTestSuite() {
    for (const auto& [file, e] : Errors()) {
      std::printf(
          "GltfSamplesReference %s: %d cases, diagonal %.6g, max node error %.3g (%.3g of the "
          "diagonal), max vertex error %.3g (%.3g of the diagonal)\n",
          file.c_str(), e.cases, e.diagonal, e.node, e.node / e.diagonal, e.vertex,
          e.vertex / e.diagonal);
    }
  }
};

TEST_P(GltfSamplesReference, MatchesTheSpecificationsEvaluation) {
  const Case& c = GetParam();
  MARIONETTE_REQUIRE_SHARED_DATA(c.file);
  const Reference& ref = CachedReference(c.file);
  ASSERT_TRUE(ref.error.empty()) << ref.error;
  const Result<io::GltfScene>& read = CachedScene(c.file);
  ASSERT_TRUE(read.ok()) << read.error().message;
  const io::GltfScene& scene = read.value();

  // Marionette keeps glTF's node, mesh and skin order.
  const Json& nodes = ref.doc["nodes"];
  ASSERT_EQ(scene.nodes.size(), nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i) {
    EXPECT_EQ(scene.nodes[i].name, nodes[i].value("name", "")) << "node " << i;
    EXPECT_EQ(scene.nodes[i].mesh, nodes[i].value("mesh", -1)) << "node " << i;
    EXPECT_EQ(scene.nodes[i].skin, nodes[i].value("skin", -1)) << "node " << i;
  }
  ASSERT_EQ(scene.skins.size(), ref.doc.value("skins", Json::array()).size());

  const double diagonal = Diagonal(ref);
  ASSERT_GT(diagonal, 0);
  const double tolerance = kRelativeTolerance * diagonal;
  FileErrors& errors = Errors()[c.file];
  errors.diagonal = diagonal;
  ++errors.cases;

  const AffineList globals = GlobalTransforms(scene, LocalTransforms(scene, c.animation, c.t));
  const Mat4List expected = RefGlobals(ref, c.animation, c.t);
  double node_error = 0;
  for (size_t i = 0; i < nodes.size(); ++i) {
    const double e = TransformError(globals[i].matrix(), expected[i], diagonal / 2);
    node_error = std::max(node_error, e);
    EXPECT_LE(e, tolerance) << "node " << i << " (\"" << scene.nodes[i].name << "\") at t = " << c.t
                            << "\nMarionette:\n"
                            << globals[i].matrix() << "\nreference:\n"
                            << expected[i];
  }
  for (size_t s = 0; s < scene.skins.size(); ++s) {
    const AffineList joints = JointMatrices(scene, static_cast<int>(s), globals);
    const Mat4List want = RefJointMatrices(ref, s, expected);
    ASSERT_EQ(joints.size(), want.size()) << "skin " << s;
    for (size_t j = 0; j < joints.size(); ++j) {
      const double e = TransformError(joints[j].matrix(), want[j], diagonal / 2);
      node_error = std::max(node_error, e);
      EXPECT_LE(e, tolerance) << "skin " << s << " joint " << j << " at t = " << c.t;
    }
  }

  double vertex_error = 0;
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (scene.nodes[i].mesh < 0) continue;
    const size_t count = scene.meshes[static_cast<size_t>(scene.nodes[i].mesh)].primitives.size();
    ASSERT_EQ(count, ref.doc["meshes"][nodes[i]["mesh"].get<size_t>()]["primitives"].size());
    for (size_t p = 0; p < count; ++p) {
      const MatX3d got =
          PrimitivePositions(scene, static_cast<int>(i), static_cast<int>(p), globals);
      const Rows want = RefPositions(ref, i, p, expected);
      ASSERT_EQ(got.rows(), want.rows()) << "node " << i << " primitive " << p;
      Eigen::Index worst = 0;
      const double e = got.rows() == 0 ? 0.0 : (got - want).rowwise().norm().maxCoeff(&worst);
      vertex_error = std::max(vertex_error, e);
      EXPECT_LE(e, tolerance) << "node " << i << " primitive " << p << " vertex " << worst
                              << " at t = " << c.t << ": Marionette " << got.row(worst)
                              << ", reference " << want.row(worst);
    }
  }
  errors.node = std::max(errors.node, node_error);
  errors.vertex = std::max(errors.vertex, vertex_error);
  char text[80];
  std::snprintf(text, sizeof text, "%.3g", node_error);
  RecordProperty("max_node_error", text);
  std::snprintf(text, sizeof text, "%.3g", vertex_error);
  RecordProperty("max_vertex_error", text);
}

INSTANTIATE_TEST_SUITE_P(, GltfSamplesReference, ::testing::ValuesIn(Cases()), CaseName);

TEST(GltfSamplesReferenceFiles, EverySharedSampleIsListed) {
  MARIONETTE_REQUIRE_SHARED_DATA("gltf");
  const std::filesystem::path root = testing::SharedDataPath("gltf");
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    const std::string file = "gltf/" + entry.path().lexically_relative(root).generic_string();
    EXPECT_NE(std::find(kSampleFiles.begin(), kSampleFiles.end(), file), kSampleFiles.end())
        << file << " is not checked by GltfSamplesReference";
  }
}

}  // namespace
}  // namespace marionette::gltf
