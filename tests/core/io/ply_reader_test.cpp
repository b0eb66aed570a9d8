#include "core/io/ply_reader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "tests/core/io/reader_test_files.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

using testing::AppendLittleEndian;
using testing::BadInput;
using testing::WriteTestFile;

class PlyReaderTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& name, const std::string& content) {
    return WriteTestFile(dir_, name, content);
  }
  std::string dir_ = testing::MakeTempDir("ply-reader");
};

std::string BinaryHeader(int vertices, int faces) {
  return "ply\nformat binary_little_endian 1.0\ncomment like the seed rigs\nelement vertex " +
         std::to_string(vertices) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

void AppendVertex(std::string* out, double x, double y, double z) {
  AppendLittleEndian(out, x);
  AppendLittleEndian(out, y);
  AppendLittleEndian(out, z);
}

void AppendFace(std::string* out, std::vector<int32_t> indices) {
  AppendLittleEndian(out, static_cast<uint8_t>(indices.size()));
  for (int32_t i : indices) AppendLittleEndian(out, i);
}

// A unit square in z = 0 as one quad plus a triangle over it, ASCII.
const char kAsciiQuad[] =
    "ply\n"
    "format ascii 1.0\n"
    "comment a quad and a triangle\n"
    "element vertex 5\n"
    "property float x\n"
    "property float y\n"
    "property float z\n"
    "element face 2\n"
    "property list uchar int vertex_indices\n"
    "end_header\n"
    "0 0 0\n"
    "1 0 0\n"
    "1 1 0\n"
    "0 1 0\n"
    "0.5 -0.25 1e-1\n"
    "4 0 1 2 3\n"
    "3 0 4 1\n";

TEST_F(PlyReaderTest, AsciiQuadBecomesTwoTriangles) {
  const Result<rig::Mesh> mesh = ReadPly(Write("quad.ply", kAsciiQuad));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->vertex_count(), 5);
  ASSERT_EQ(mesh->triangle_count(), 3);
  EXPECT_EQ(mesh->vertices.row(2), Eigen::RowVector3d(1, 1, 0));
  // ASCII values are read at double precision whatever the declared type.
  EXPECT_EQ(mesh->vertices.row(4), Eigen::RowVector3d(0.5, -0.25, 0.1));
  EXPECT_EQ(mesh->triangles.row(0), Eigen::RowVector3i(0, 1, 2));
  EXPECT_EQ(mesh->triangles.row(1), Eigen::RowVector3i(0, 2, 3));
  EXPECT_EQ(mesh->triangles.row(2), Eigen::RowVector3i(0, 4, 1));
  // Computed normals: the corners 2 and 3 lie only on the quad (normal +z).
  EXPECT_EQ(mesh->normals.row(2), Eigen::RowVector3d(0, 0, 1));
  EXPECT_EQ(mesh->normals.row(3), Eigen::RowVector3d(0, 0, 1));
  EXPECT_NEAR(mesh->normals.row(0).norm(), 1.0, 1e-12);
}

TEST_F(PlyReaderTest, ParsePlyReadsBytesInMemoryLikeTheFile) {
  const Result<rig::Mesh> from_file = ReadPly(Write("quad.ply", kAsciiQuad));
  const Result<rig::Mesh> from_bytes = ParsePly(kAsciiQuad, "memory.ply");
  ASSERT_TRUE(from_file.ok()) << from_file.error().message;
  ASSERT_TRUE(from_bytes.ok()) << from_bytes.error().message;
  EXPECT_EQ(from_bytes->vertices, from_file->vertices);
  EXPECT_EQ(from_bytes->triangles, from_file->triangles);
  EXPECT_EQ(from_bytes->normals, from_file->normals);
  const Result<rig::Mesh> bad = ParsePly("ply\nformat ascii 1.0\n", "memory.ply");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message.rfind("memory.ply: ", 0), 0u) << bad.error().message;
}

TEST_F(PlyReaderTest, AsciiHexagonIsFanTriangulated) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\nelement vertex 6\r\nproperty double x\r\nproperty double y\r\n"
      "property double z\r\nelement face 1\r\nproperty list uchar uint vertex_index\r\n"
      "end_header\r\n1 0 0\r\n2 0 0\r\n3 0 0\r\n4 0 0\r\n5 0 0\r\n6 0 0\r\n\r\n"
      "6   5 4 3 2 1 0\r\n";
  const Result<rig::Mesh> mesh = ReadPly(Write("hexagon.ply", text));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->triangle_count(), 4);
  const MatX3i expected = (MatX3i(4, 3) << 5, 4, 3, 5, 3, 2, 5, 2, 1, 5, 1, 0).finished();
  EXPECT_EQ(mesh->triangles, expected);
  EXPECT_EQ(mesh->vertices(5, 0), 6.0);
  // Degenerate (collinear) triangles: zero normals.
  EXPECT_EQ(mesh->normals.row(0), Eigen::RowVector3d(0, 0, 0));
}

TEST_F(PlyReaderTest, BinaryLikeTheSeedRigs) {
  std::string data = BinaryHeader(4, 2);
  AppendVertex(&data, 0.125, -2.5, 1e-300);
  AppendVertex(&data, 1, 0, 0);
  AppendVertex(&data, 0, 1, 0);
  AppendVertex(&data, 0, 0, 1);
  AppendFace(&data, {0, 1, 2});
  AppendFace(&data, {3, 2, 1});
  const Result<rig::Mesh> mesh = ReadPly(Write("seed-like.ply", data));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->vertex_count(), 4);
  ASSERT_EQ(mesh->triangle_count(), 2);
  EXPECT_EQ(mesh->vertices.row(0), Eigen::RowVector3d(0.125, -2.5, 1e-300));
  EXPECT_EQ(mesh->vertices.row(3), Eigen::RowVector3d(0, 0, 1));
  EXPECT_EQ(mesh->triangles.row(1), Eigen::RowVector3i(3, 2, 1));
  EXPECT_EQ(mesh->normals.rows(), 4);
}

TEST_F(PlyReaderTest, BinaryFloatVerticesWithExtraPropertiesAndElements) {
  std::string data =
      "ply\nformat binary_little_endian 1.0\n"
      "obj_info made by hand\n"
      "element material 2\n"  // skipped element with a list, before the vertices
      "property uchar red\nproperty list ushort float weights\n"
      "element vertex 3\n"
      "property uint8 id\nproperty float32 x\nproperty int16 temperature\nproperty float32 y\n"
      "property float32 z\nproperty float nx\nproperty float ny\nproperty float nz\n"
      "property list uchar short tags\nproperty double confidence\n"
      "element face 1\n"
      "property int flags\nproperty list int8 int32 vertex_indices\nproperty uint16 group\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n";
  // material records: red, then a list of floats.
  AppendLittleEndian(&data, uint8_t{7});
  AppendLittleEndian(&data, uint16_t{2});
  AppendLittleEndian(&data, 1.5f);
  AppendLittleEndian(&data, 2.5f);
  AppendLittleEndian(&data, uint8_t{8});
  AppendLittleEndian(&data, uint16_t{0});
  const float xyz[3][3] = {{0.5f, -1.25f, 3.0f}, {-0.75f, 2.0f, 0.0f}, {1e-3f, 0.0f, -8.5f}};
  for (int v = 0; v < 3; ++v) {
    AppendLittleEndian(&data, static_cast<uint8_t>(v));
    AppendLittleEndian(&data, xyz[v][0]);
    AppendLittleEndian(&data, int16_t{-300});
    AppendLittleEndian(&data, xyz[v][1]);
    AppendLittleEndian(&data, xyz[v][2]);
    AppendLittleEndian(&data, 0.0f);  // normal (0, 0, 2): renormalised to +z
    AppendLittleEndian(&data, 0.0f);
    AppendLittleEndian(&data, 2.0f);
    AppendLittleEndian(&data, uint8_t{1});
    AppendLittleEndian(&data, int16_t{-1});
    AppendLittleEndian(&data, 0.25);
  }
  AppendLittleEndian(&data, int32_t{-5});
  AppendLittleEndian(&data, int8_t{3});
  for (int32_t i : {2, 0, 1}) AppendLittleEndian(&data, i);
  AppendLittleEndian(&data, uint16_t{9});
  AppendLittleEndian(&data, int32_t{0});
  AppendLittleEndian(&data, int32_t{1});
  const Result<rig::Mesh> mesh = ReadPly(Write("extras.ply", data));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->vertex_count(), 3);
  ASSERT_EQ(mesh->triangle_count(), 1);
  for (int v = 0; v < 3; ++v) {
    EXPECT_EQ(mesh->vertices.row(v), Eigen::RowVector3d(xyz[v][0], xyz[v][1], xyz[v][2]))
        << "vertex " << v;
    EXPECT_EQ(mesh->normals.row(v), Eigen::RowVector3d(0, 0, 1)) << "vertex " << v;
  }
  EXPECT_EQ(mesh->triangles.row(0), Eigen::RowVector3i(2, 0, 1));
}

TEST_F(PlyReaderTest, EveryScalarTypeAndAlias) {
  // x, y, z of signed and unsigned integer types, binary; extreme values decode exactly.
  std::string data =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
      "property char a\nproperty ushort b\nproperty int32 x\nproperty uint y\nproperty int8 z\n"
      "property short c\nproperty uint16 d\nproperty float64 e\n"
      "end_header\n";
  AppendLittleEndian(&data, int8_t{-128});
  AppendLittleEndian(&data, uint16_t{65535});
  AppendLittleEndian(&data, int32_t{-2147483647 - 1});
  AppendLittleEndian(&data, uint32_t{4294967295u});
  AppendLittleEndian(&data, int8_t{-7});
  AppendLittleEndian(&data, int16_t{-32768});
  AppendLittleEndian(&data, uint16_t{1});
  AppendLittleEndian(&data, 0.5);
  AppendLittleEndian(&data, int8_t{1});
  AppendLittleEndian(&data, uint16_t{2});
  AppendLittleEndian(&data, int32_t{123456});
  AppendLittleEndian(&data, uint32_t{7});
  AppendLittleEndian(&data, int8_t{127});
  AppendLittleEndian(&data, int16_t{3});
  AppendLittleEndian(&data, uint16_t{4});
  AppendLittleEndian(&data, 5.0);
  const Result<rig::Mesh> mesh = ReadPly(Write("types.ply", data));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->vertex_count(), 2);
  EXPECT_EQ(mesh->triangle_count(), 0);
  EXPECT_EQ(mesh->vertices.row(0), Eigen::RowVector3d(-2147483648.0, 4294967295.0, -7));
  EXPECT_EQ(mesh->vertices.row(1), Eigen::RowVector3d(123456, 7, 127));
  EXPECT_EQ(mesh->normals.row(0), Eigen::RowVector3d(0, 0, 0));  // on no triangle
}

TEST_F(PlyReaderTest, AsciiIntegerTypesAndNormalsFromTheFile) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty short x\nproperty uchar y\n"
      "property double z\nproperty double nx\nproperty double ny\nproperty double nz\n"
      "element face 1\nproperty list int uint16 vertex_indices\nend_header\n"
      "-3 255 +1.5 0 3 4\n"
      "0 0 0 1 0 0\n"
      "7 8 -2e3 0 0 -1\n"
      "3 0 1 2\n";
  const Result<rig::Mesh> mesh = ReadPly(Write("normals.ply", text));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->vertices.row(0), Eigen::RowVector3d(-3, 255, 1.5));
  EXPECT_EQ(mesh->vertices.row(2), Eigen::RowVector3d(7, 8, -2000));
  EXPECT_EQ(mesh->normals.row(0), Eigen::RowVector3d(0, 0.6, 0.8));
  EXPECT_EQ(mesh->normals.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(mesh->normals.row(2), Eigen::RowVector3d(0, 0, -1));
}

TEST_F(PlyReaderTest, SharedRobotArmMesh) {
  MARIONETTE_REQUIRE_SHARED_DATA("seed-rigs/robot-arm.ply");
  const Result<rig::Mesh> mesh = ReadPly(testing::SharedDataPath("seed-rigs/robot-arm.ply"));
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->vertex_count(), 4646);
  EXPECT_EQ(mesh->triangle_count(), 9268);
  EXPECT_EQ(mesh->normals.rows(), 4646);
  EXPECT_TRUE(mesh->vertices.allFinite());
  // Values read independently from the file (Python struct.unpack of the binary data).
  EXPECT_EQ(mesh->vertices.row(0), Eigen::RowVector3d(0.013548, 0.697121, 0.036339));
  EXPECT_EQ(mesh->vertices.row(4645), Eigen::RowVector3d(0.0, 0.041415, 0.0));
  EXPECT_EQ(mesh->triangles.row(0), Eigen::RowVector3i(1074, 1610, 0));
  EXPECT_EQ(mesh->triangles.row(9267), Eigen::RowVector3i(4595, 4644, 4645));
  EXPECT_EQ(mesh->vertices.col(1).maxCoeff(), 0.878328);
  EXPECT_EQ(mesh->vertices.col(1).minCoeff(), -0.035577);
}

// ---- Bad inputs ----

std::string AsciiHeader(int vertices, int faces) {
  return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

// Header of 3 double vertices plus 58 of their 72 bytes.
BadInput TruncatedVertices() {
  std::string data = BinaryHeader(3, 0);
  const size_t header = data.size();
  AppendVertex(&data, 1, 2, 3);
  AppendVertex(&data, 4, 5, 6);
  data.append(10, '\0');
  return {"truncated_binary_vertices", data,
          "vertex 2: truncated at byte " + std::to_string(header + 58) + " (expected " +
              std::to_string(header + 72) + " bytes)"};
}

BadInput TruncatedFaces() {
  std::string data = BinaryHeader(3, 2);
  AppendVertex(&data, 1, 2, 3);
  AppendVertex(&data, 4, 5, 6);
  AppendVertex(&data, 7, 8, 9);
  AppendFace(&data, {0, 1, 2});
  AppendLittleEndian(&data, uint8_t{3});
  AppendLittleEndian(&data, int32_t{0});
  AppendLittleEndian(&data, int16_t{1});  // half an index
  return {"truncated_binary_faces", data,
          "face 1: truncated at byte " + std::to_string(data.size()) + " (expected at least " +
              std::to_string(data.size() + 2) + " bytes)"};
}

BadInput BinaryFewerVerticesThanDeclared() {
  std::string data = BinaryHeader(4, 1);  // declares 4 vertices, holds 3 and a face
  AppendVertex(&data, 1, 2, 3);
  AppendVertex(&data, 4, 5, 6);
  AppendVertex(&data, 7, 8, 9);
  AppendFace(&data, {0, 1, 2});
  return {"binary_fewer_vertices_than_declared", data, "vertex 3: truncated at byte"};
}

BadInput BinaryFaceIndexOutOfRange() {
  std::string data = BinaryHeader(3, 1);
  AppendVertex(&data, 1, 2, 3);
  AppendVertex(&data, 4, 5, 6);
  AppendVertex(&data, 7, 8, 9);
  AppendFace(&data, {0, -1, 2});
  return {"binary_negative_face_index", data, "face 0: vertex index -1 out of range [0, 3)"};
}

std::vector<BadInput> BadPlyInputs() {
  const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
  return {
      TruncatedVertices(),
      TruncatedFaces(),
      BinaryFewerVerticesThanDeclared(),
      BinaryFaceIndexOutOfRange(),
      {"ascii_fewer_vertices_than_declared", AsciiHeader(4, 1) + tri + "3 0 1 2\n",
       "vertex 3 (line 13): unexpected extra value '2'"},
      {"ascii_end_of_file_in_vertices", AsciiHeader(4, 0) + tri,
       "vertex 3: unexpected end of file after line 12"},
      {"ascii_end_of_file_in_faces", AsciiHeader(3, 2) + tri + "3 0 1 2\n",
       "face 1: unexpected end of file after line 13"},
      {"face_index_out_of_range", AsciiHeader(3, 2) + tri + "3 0 1 2\n3 0 1 7\n",
       "face 1 (line 14): vertex index 7 out of range [0, 3)"},
      {"face_with_two_vertices", AsciiHeader(3, 1) + tri + "2 0 1\n",
       "face 0 (line 13): has 2 vertices (at least 3 needed)"},
      {"face_list_too_short", AsciiHeader(3, 1) + tri + "3 0 1\n",
       "face 0 (line 13): too few values on the line (3)"},
      {"non_numeric_ascii", AsciiHeader(3, 1) + "0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n",
       "vertex 1 (line 11): 'abc' is not a number"},
      {"ascii_non_integer_index", AsciiHeader(3, 1) + tri + "3 0 1.5 2\n",
       "face 0 (line 13): '1.5' is not an integer (property type int)"},
      {"ascii_count_out_of_range", AsciiHeader(3, 1) + tri + "300 0 1 2\n",
       "face 0 (line 13): '300' is out of range for uchar"},
      {"ascii_nan_vertex", AsciiHeader(3, 1) + "0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
       "vertex 1: not a finite number"},
      {"big_endian", "ply\nformat binary_big_endian 1.0\nelement vertex 0\nend_header\n",
       "line 2: binary_big_endian PLY is not supported"},
      {"not_ply", "PLY\nformat ascii 1.0\nend_header\n", "line 1: not a PLY file"},
      {"empty_file", "", "empty file"},
      {"bad_element_count", "ply\nformat ascii 1.0\nelement vertex three\nend_header\n",
       "line 3: element count 'three' is not a non-negative integer"},
      {"negative_element_count", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n",
       "line 3: element count '-1' is not a non-negative integer"},
      {"unknown_property_type",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float3 x\nend_header\n",
       "line 4: unknown property type 'float3'"},
      {"property_before_element", "ply\nformat ascii 1.0\nproperty float x\nend_header\n",
       "line 3: property before any element"},
      {"unknown_keyword", "ply\nformat ascii 1.0\nelemnt vertex 1\nend_header\n",
       "line 3: unknown header keyword 'elemnt'"},
      {"no_end_header", "ply\nformat ascii 1.0\nelement vertex 0\n",
       "header: no 'end_header' line"},
      {"no_format", "ply\nelement vertex 0\nend_header\n", "line 3: no 'format' line"},
      {"bad_version", "ply\nformat ascii 2.0\nend_header\n", "line 2: unsupported PLY version"},
      {"float_list_count",
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
       "property float z\nelement face 0\nproperty list float int vertex_indices\nend_header\n",
       "line 8: list count type must be an integer type"},
      {"float_face_indices",
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
       "property float z\nelement face 0\nproperty list uchar float vertex_indices\nend_header\n",
       "line 7: face property 'vertex_indices' must have an integer item type"},
      {"missing_z",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
       "property float y\nend_header\n0 0\n",
       "line 3: element 'vertex' has no property 'z'"},
      {"no_vertex_element",
       "ply\nformat ascii 1.0\nelement point 1\nproperty float x\n"
       "end_header\n0\n",
       "header: no 'vertex' element"},
      {"face_without_indices",
       "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
       "property float z\nelement face 0\nproperty int material\nend_header\n",
       "line 7: element 'face' has no list property 'vertex_indices'"},
      {"negative_list_count",
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
       "property float z\nproperty list char int tags\nend_header\n0 0 0 -2 1 1\n",
       "vertex 0 (line 9): negative list count -2"},
  };
}

class PlyReaderBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(PlyReaderBadInput, FailsWithFileAndPlace) {
  const std::string dir = testing::MakeTempDir("ply-bad");
  const std::string path = WriteTestFile(dir, "bad.ply", GetParam().content);
  const Result<rig::Mesh> mesh = ReadPly(path);
  ASSERT_FALSE(mesh.ok());
  const std::string& message = mesh.error().message;
  EXPECT_EQ(message.rfind("bad.ply: ", 0), 0u) << message;
  EXPECT_NE(message.find(GetParam().expected), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << GetParam().expected;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(Table, PlyReaderBadInput, ::testing::ValuesIn(BadPlyInputs()),
                         testing::BadInputName);

TEST(PlyReaderTruncation, EveryPrefixOfABinaryFileFailsCleanly) {
  std::string data = BinaryHeader(3, 2);
  AppendVertex(&data, 1, 2, 3);
  AppendVertex(&data, 4, 5, 6);
  AppendVertex(&data, 7, 8, 9);
  AppendFace(&data, {0, 1, 2});
  AppendFace(&data, {2, 1, 0, 1});
  const std::string dir = testing::MakeTempDir("ply-prefix");
  ASSERT_TRUE(ReadPly(WriteTestFile(dir, "whole.ply", data)).ok());
  for (size_t size = 0; size < data.size(); ++size) {
    const Result<rig::Mesh> mesh = ReadPly(WriteTestFile(dir, "cut.ply", data.substr(0, size)));
    ASSERT_FALSE(mesh.ok()) << "prefix of " << size << " bytes";
    EXPECT_EQ(mesh.error().message.rfind("cut.ply: ", 0), 0u) << mesh.error().message;
  }
}

TEST(PlyReaderMissingFile, NamesTheFile) {
  const Result<rig::Mesh> mesh = ReadPly(testing::MakeTempDir("ply-missing") + "/absent.ply");
  ASSERT_FALSE(mesh.ok());
  EXPECT_EQ(mesh.error().message, "absent.ply: file not found");
}

}  // namespace
}  // namespace marionette::io
