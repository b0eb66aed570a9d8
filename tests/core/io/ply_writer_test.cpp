#include "core/io/ply_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "core/io/ply_reader.h"
#include "tests/core/io/reader_test_files.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

// Two triangles over the unit square in z = 0.1 plus a vertex on no triangle; its normals have
// norm exactly 1 (or 0) in floating point, so the reader's renormalisation keeps their bits.
rig::Mesh SquareWithNormals() {
  rig::Mesh mesh;
  mesh.vertices.resize(5, 3);
  mesh.vertices << 0, 0, 0.1, 1, 0, 0.1, 1, 1.0 / 3.0, 0.1, 0, 1, 0.1, -2.5, 1e-300, 7;
  mesh.triangles.resize(2, 3);
  mesh.triangles << 0, 1, 2, 0, 2, 3;
  mesh.normals.resize(5, 3);
  mesh.normals << 0, 0, 1, 0.6, 0.8, 0, 0, -1, 0, 0, 0, -1, 0, 0, 0;
  return mesh;
}

const char kHeaderWithNormals[] =
    "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty double x\n"
    "property double y\nproperty double z\nproperty double nx\nproperty double ny\n"
    "property double nz\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";

double DoubleAt(const std::string& bytes, size_t offset) {
  double value = 0;
  std::memcpy(&value, bytes.data() + offset, sizeof(value));
  return value;
}

class PlyWriterTest : public ::testing::Test {
 protected:
  std::string dir_ = testing::MakeTempDir("ply-writer");
};

TEST_F(PlyWriterTest, LaysOutHeaderVerticesAndFaces) {
  const std::string bytes = PlyBytes(SquareWithNormals());
  const std::string header = kHeaderWithNormals;
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  ASSERT_EQ(bytes.size(), header.size() + 5 * 6 * 8 + 2 * (1 + 3 * 4));
  // Vertex 2: x y z nx ny nz at 2 * 48 bytes after the header.
  EXPECT_EQ(DoubleAt(bytes, header.size() + 96 + 8), 1.0 / 3.0);
  EXPECT_EQ(DoubleAt(bytes, header.size() + 96 + 32), -1.0);
  // Face 1: count 3, then 0 2 3 as little-endian int32.
  std::string face;
  testing::AppendLittleEndian(&face, uint8_t{3});
  for (int32_t index : {0, 2, 3}) testing::AppendLittleEndian(&face, index);
  EXPECT_EQ(bytes.substr(bytes.size() - 13), face);
}

TEST_F(PlyWriterTest, RoundTripKeepsVerticesNormalsAndTrianglesBitwise) {
  const rig::Mesh mesh = SquareWithNormals();
  const std::string path = dir_ + "/square.ply";
  const Status status = WritePly(mesh, path);
  ASSERT_TRUE(status.ok()) << status.error().message;
  const Result<rig::Mesh> back = ReadPly(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->vertices, mesh.vertices);
  EXPECT_EQ(back->normals, mesh.normals);
  EXPECT_EQ(back->triangles, mesh.triangles);
}

TEST_F(PlyWriterTest, WithoutNormalsTheReaderComputesThem) {
  rig::Mesh mesh = SquareWithNormals();
  mesh.normals.resize(0, 3);
  const std::string bytes = PlyBytes(mesh);
  EXPECT_EQ(bytes.find("property double nx"), std::string::npos);
  const std::string path = dir_ + "/plain.ply";
  ASSERT_TRUE(WritePly(mesh, path).ok());
  const Result<rig::Mesh> back = ReadPly(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->vertices, mesh.vertices);
  EXPECT_EQ(back->triangles, mesh.triangles);
  ASSERT_EQ(back->normals.rows(), 5);
  EXPECT_EQ(back->normals, rig::ComputeVertexNormals(mesh.vertices, mesh.triangles));
  EXPECT_EQ(back->normals.row(1), Eigen::RowVector3d(0, 0, 1));  // the square faces +z
  EXPECT_EQ(back->normals.row(4), Eigen::RowVector3d(0, 0, 0));  // on no triangle
}

TEST_F(PlyWriterTest, EmptyMeshReadsBackEmpty) {
  const std::string path = dir_ + "/empty.ply";
  ASSERT_TRUE(WritePly(rig::Mesh(), path).ok());
  const Result<rig::Mesh> back = ReadPly(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->vertex_count(), 0);
  EXPECT_EQ(back->triangle_count(), 0);
}

TEST_F(PlyWriterTest, ErrorNamesTheFile) {
  const Status status = WritePly(SquareWithNormals(), dir_ + "/missing/square.ply");
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("square.ply"), std::string::npos) << status.error().message;
}

}  // namespace
}  // namespace marionette::io
