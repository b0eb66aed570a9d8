// Writes the generated seed inputs of the reader harnesses into <folder>/<harness>/ (usage:
// fuzz_make_seeds FOLDER), made with the project's own writers from small rigs, so that every
// seed is a valid file of its format (each is read back with its reader to check that).
// tests/fuzz/corpus/ holds their output; the BVH and glTF files of tests/data are added to the
// working corpora by scripts/fuzz.sh.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/animation/track.h"
#include "core/io/dmat_reader.h"
#include "core/io/dmat_writer.h"
#include "core/io/gltf_reader.h"
#include "core/io/gltf_writer.h"
#include "core/io/json_access.h"
#include "core/io/keyframe_file.h"
#include "core/io/ply_reader.h"
#include "core/io/ply_writer.h"
#include "core/io/pose_file_reader.h"
#include "core/io/read_file_bytes.h"
#include "core/io/seed_rig_reader.h"
#include "core/io/seed_rig_writer.h"
#include "tests/fuzz/fuzz_fixtures.h"
#include "tests/support/gltf_scenes.h"
#include "tests/support/rig_builders.h"

namespace marionette::fuzz {
namespace {

namespace fs = std::filesystem;

bool Write(const fs::path& folder, const std::string& harness, const std::string& name,
           const std::string& bytes) {
  fs::create_directories(folder / harness);
  std::ofstream out(folder / harness / name, std::ios::binary);
  out << bytes;
  return out.good();
}

// FixtureMesh as ASCII PLY with float normals, a uchar list count and one quad (fan-split).
std::string AsciiPly() {
  return "ply\n"
         "format ascii 1.0\n"
         "comment tetrahedron with a quad\n"
         "element vertex 5\n"
         "property float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\n"
         "element face 3\n"
         "property list uchar int vertex_indices\n"
         "end_header\n"
         "0 0 0 -1 -1 -1\n1 0 0 1 0 0\n0 1 0 0 1 0\n0 0 1 0 0 1\n1 1 0 1 1 0\n"
         "3 0 2 1\n3 0 1 3\n4 1 4 2 3\n";
}

// SeedRigJsonText of FixtureChain with IK tuning and an "fk_animation" added.
std::string SeedRigWithAnimation() {
  std::string text = io::SeedRigJsonText(FixtureChain(), "mesh.ply", "weights.dmat", {2});
  text.erase(text.find_last_of('}'));
  return text +
         ", \"fk_animation\": [{\"bone_id\": 1, \"keys\": [{\"t\": 0, \"xzx\": [0, 0, 0]}, "
         "{\"t\": 0.5, \"xzx\": [10, 20, 30]}]}, {\"bone_id\": 2, \"keys\": [{\"t\": 1, "
         "\"xzx\": [-5, 45, 5]}]}]}\n";
}

// A keyframe document on the first bones of MakeTPoseHumanoid, with every interpolation.
io::KeyframeDocument KeyframeSeed() {
  using animation::Interpolation;
  using animation::Key;
  io::KeyframeDocument document;
  document.rig_path = "mesh.ply";
  document.range = {30.0, -5, 90};
  document.clip.tracks = {
      animation::Track{0,
                       {Key{0.0, Vec3(0, 0, 0), Interpolation::kCatmullRom},
                        Key{0.5, Vec3(10, -20, 30), Interpolation::kLinear},
                        Key{1.0, Vec3(0, 90, 0), Interpolation::kStep}}},
      animation::Track{3, {Key{0.25, Vec3(1, 2, 3), Interpolation::kCatmullRom}}},
  };
  document.handles = {{3, true, 2, false}, {1, false, 0, true}};
  return document;
}

template <typename T>
std::string Problem(const Result<T>& result) {
  return result.ok() ? std::string() : result.error().message;
}

// The problem of reading seed `name` of `harness` back, as the harness reads it; "" if none.
std::string ReadBack(const fs::path& folder, const std::string& harness, const std::string& name) {
  const Result<std::string> bytes = io::ReadFileBytes((folder / harness / name).string());
  if (!bytes.ok()) return bytes.error().message;
  const std::string fixture = FixtureFolder() + "/" + name;
  if (harness == "ply") return Problem(io::ParsePly(*bytes, name));
  if (harness == "dmat") return Problem(io::ParseDmat(*bytes, name));
  if (harness == "pose") return Problem(io::ParsePoseFile(*bytes, name, 3));
  if (harness == "gltf" || harness == "glb") return Problem(io::ParseGltf(*bytes, fixture));
  if (harness == "keyframe") {
    return Problem(io::ReadKeyframeText(*bytes, name, testing::MakeTPoseHumanoid()));
  }
  if (harness == "seed_rig") {
    const Result<io::JsonDocument> json = io::JsonDocument::Parse(*bytes, name);
    return json.ok() ? Problem(io::ReadSeedRig(*json, fixture)) : Problem(json);
  }
  return {};  // bvh: the files of tests/data
}

// Every generated seed under `folder` reads back; prints the problems.
bool CheckAll(const fs::path& folder) {
  bool ok = true;
  for (const fs::directory_entry& harness : fs::directory_iterator(folder)) {
    for (const fs::directory_entry& seed : fs::directory_iterator(harness.path())) {
      const std::string problem =
          ReadBack(folder, harness.path().filename().string(), seed.path().filename().string());
      if (!problem.empty()) std::fprintf(stderr, "fuzz_make_seeds: %s\n", problem.c_str());
      ok = ok && problem.empty();
    }
  }
  return ok;
}

// TwoJointScene (positions, joints and weights only) with a third vertex on joint 0 and one
// indexed triangle, so that it reads back.
io::GltfScene TriangleScene() {
  io::GltfScene scene = testing::TwoJointScene();
  io::GltfPrimitive& primitive = scene.meshes[0].primitives[0];
  primitive.positions.conservativeResize(3, Eigen::NoChange);
  primitive.positions.row(2) = Eigen::RowVector3d(0, 0, 1);
  primitive.joints.conservativeResize(3, Eigen::NoChange);
  primitive.joints.row(2).setZero();
  primitive.weights.conservativeResize(3, Eigen::NoChange);
  primitive.weights.row(2).setZero();
  primitive.weights(2, 0) = 1;
  primitive.triangles.resize(1, 3);
  primitive.triangles << 0, 1, 2;
  return scene;
}

bool WriteAll(const fs::path& folder) {
  const rig::Skeleton humanoid = testing::MakeTPoseHumanoid();
  const io::GltfScene scene = TriangleScene();
  return Write(folder, "ply", "tetra_binary.ply", io::PlyBytes(FixtureMesh())) &&
         Write(folder, "ply", "tetra_ascii.ply", AsciiPly()) &&
         Write(folder, "dmat", "weights.dmat", io::DmatText(FixtureWeights())) &&
         Write(folder, "pose", "array.json", "[[0, 0, 0], [10, -20, 30.5], [0, 90, 0]]\n") &&
         Write(folder, "pose", "object.json",
               "{\"pose\": [[1, 2, 3], [0, 0, 0], [-180, 180, 1e-3]]}\n") &&
         Write(folder, "seed_rig", "chain.json",
               io::SeedRigJsonText(FixtureChain(), "mesh.ply", "weights.dmat", {2})) &&
         Write(folder, "seed_rig", "chain_animated.json", SeedRigWithAnimation()) &&
         Write(folder, "keyframe", "walk.keys.json",
               io::WriteKeyframeText(KeyframeSeed(), humanoid)) &&
         Write(folder, "gltf", "two_joints.gltf", io::GltfBytes(scene, false)) &&
         Write(folder, "glb", "two_joints.glb", io::GltfBytes(scene, true));
}

}  // namespace
}  // namespace marionette::fuzz

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds FOLDER\n");
    return 2;
  }
  if (!marionette::fuzz::WriteAll(argv[1])) {
    std::fprintf(stderr, "fuzz_make_seeds: cannot write the seeds under %s\n", argv[1]);
    return 1;
  }
  return marionette::fuzz::CheckAll(argv[1]) ? 0 : 1;
}
