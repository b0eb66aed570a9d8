#include "tests/fuzz/fuzz_fixtures.h"

#include <unistd.h>

#include <cassert>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include "core/io/dmat_writer.h"
#include "core/io/ply_writer.h"
#include "tests/support/rig_builders.h"

namespace marionette::fuzz {
namespace {

namespace fs = std::filesystem;

void WriteBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
  assert(out.good() && "cannot write a fuzz fixture file");
}

std::string& FolderStorage() {
  static std::string folder;
  return folder;
}

void RemoveFolder() {
  std::error_code ec;
  fs::remove_all(FolderStorage(), ec);
}

}  // namespace

rig::Mesh FixtureMesh() {
  rig::Mesh mesh;
  mesh.vertices.resize(4, 3);
  mesh.vertices << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
  mesh.triangles.resize(4, 3);
  mesh.triangles << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
  mesh.normals = rig::ComputeVertexNormals(mesh.vertices, mesh.triangles);
  return mesh;
}

Eigen::MatrixXd FixtureWeights() {
  Eigen::MatrixXd weights(4, 3);
  weights << 1, 0, 0, 0.5, 0.5, 0, 0, 0.25, 0.75, 0, 0, 1;
  return weights;
}

rig::Skeleton FixtureChain() {
  const rig::Skeleton chain = testing::MakeChain(3, 1.0);
  std::vector<rig::Bone> bones(chain.bones().begin(), chain.bones().end());
  for (size_t i = 0; i < bones.size(); ++i) {
    bones[i].name = "bone_" + std::to_string(i);
    bones[i].weight_column = static_cast<int>(i);
  }
  Result<rig::Skeleton> skeleton = rig::Skeleton::Create(std::move(bones), "chain");
  assert(skeleton.ok());
  return std::move(skeleton).value();
}

const std::string& FixtureFolder() {
  std::string& folder = FolderStorage();
  if (!folder.empty()) return folder;
  const fs::path path = fs::temp_directory_path() / ("marionette-fuzz-" + std::to_string(getpid()));
  fs::create_directories(path);
  WriteBytes(path / "mesh.ply", io::PlyBytes(FixtureMesh()));
  WriteBytes(path / "weights.dmat", io::DmatText(FixtureWeights()));
  WriteBytes(path / "buffer.bin", std::string(64, '\0'));
  folder = path.string();
  std::atexit(&RemoveFolder);
  return folder;
}

}  // namespace marionette::fuzz
