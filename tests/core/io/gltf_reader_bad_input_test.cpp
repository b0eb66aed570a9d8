// Bad glTF files: the corpus in tests/data/gltf (each one a variant of valid.gltf with one
// defect, see its README.md) and files cut or written by the tests. Each must fail with exactly
// the expected one-line message.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/io/gltf_reader.h"
#include "core/io/read_file_bytes.h"
#include "tests/core/io/gltf_test_files.h"
#include "tests/support/bad_file.h"
#include "tests/support/test_data.h"

namespace marionette::io {
namespace {

const std::string kCorpus = std::string(MARIONETTE_SOURCE_DIR) + "/tests/data/gltf";

using testing::BadFile;  // files in tests/data/gltf
using testing::BadFileName;

std::vector<BadFile> BadFiles() {
  return {
      {"truncated.glb",
       "truncated.glb: truncated GLB: the header says 1716 bytes, the file has 1616"},
      {"accessor_out_of_bounds.gltf",
       "accessor_out_of_bounds.gltf: accessors[0]: count 4 × 12 bytes runs past the end of "
       "bufferViews[0] (36 bytes)"},
      {"joints_out_of_range.gltf",
       "joints_out_of_range.gltf: nodes[1] (\"Mesh\"): skins[0] has 2 joints, but vertex 1 of "
       "meshes[0].primitives[0] uses joint 2 (JOINTS_0)"},
      {"node_cycle.gltf",
       "node_cycle.gltf: nodes[2] (\"J0\"): is its own descendant (nodes[2] -> nodes[3] -> "
       "nodes[2])"},
      {"nan_animation_key.gltf",
       "nan_animation_key.gltf: animations[0] (\"Bend\").samplers[0].input: accessors[5]: "
       "element 1 is not finite (nan)"},
      {"missing_bin.gltf",
       "missing_bin.gltf: buffers[0]: cannot read missing_bin.bin (looked in " + kCorpus + ")"},
      {"bad_primitive_mode.gltf",
       "bad_primitive_mode.gltf: meshes[0] (\"Triangle\").primitives[0]: mode 1 (LINES) is not "
       "supported, only 4 (TRIANGLES)"},
      {"glb_version_1.glb", "glb_version_1.glb: GLB version 1 is not supported (only 2)"},
      {"glb_bin_chunk_too_long.glb",
       "glb_bin_chunk_too_long.glb: GLB chunk 1 (BIN): 280 bytes at byte 1444 run past the GLB "
       "length 1716"},
      {"json_syntax.gltf",
       "json_syntax.gltf: line 4, column 21 (in nodes[0]): syntax error while parsing object "
       "key - unexpected ','; expected string literal"},
      // Found by feeding fuzz_gltf deeper documents than its inputs reach: the integer check kept a
      // path per level (20000 levels took 2.4 GB) and tinygltf's recursive copy of extras
      // overflowed the stack.
      {"deep_extras.gltf",
       "deep_extras.gltf: extras: arrays and objects nested more than 256 deep"},
      {"float_index.gltf", "float_index.gltf: nodes[1].skin: 0.5 is not an integer"},
      {"negative_byte_offset.gltf",
       "negative_byte_offset.gltf: accessors[3].byteOffset: -4 is negative"},
      {"index_beyond_int.gltf",
       "index_beyond_int.gltf: nodes[1].mesh: 4294967296 is too large (at most 2147483647)"},
      {"data_uri_length.gltf",
       "data_uri_length.gltf: buffers[0]: the data URI is not base64 data of byteLength bytes"},
      {"required_extension.gltf",
       "required_extension.gltf: extensionsRequired: KHR_draco_mesh_compression is not "
       "supported"},
      {"index_out_of_range.gltf",
       "index_out_of_range.gltf: meshes[0] (\"Triangle\").primitives[0].indices: accessors[1]: "
       "element 2: vertex index 3 out of range [0, 3)"},
      {"two_parents.gltf",
       "two_parents.gltf: nodes[3] (\"J1\"): child of both nodes[0] and nodes[2]"},
      {"child_out_of_range.gltf",
       "child_out_of_range.gltf: nodes[2] (\"J0\").children[1]: node index 7 out of range "
       "[0, 4)"},
      {"skin_joint_out_of_range.gltf",
       "skin_joint_out_of_range.gltf: skins[0] (\"Rig\").joints[1]: node index 9 out of range "
       "[0, 4)"},
      {"inverse_bind_matrix_count.gltf",
       "inverse_bind_matrix_count.gltf: skins[0] (\"Rig\").inverseBindMatrices: accessors[4]: "
       "count 2, expected 3 (one per joint)"},
      {"times_not_increasing.gltf",
       "times_not_increasing.gltf: animations[0] (\"Bend\").samplers[0].input: accessors[5]: "
       "times do not increase: element 1 (0.25 s) after 0.5 s"},
      {"cubic_output_count.gltf",
       "cubic_output_count.gltf: animations[0] (\"Bend\").samplers[0].output: accessors[6]: "
       "count 2, expected 6 (3 per key for CUBICSPLINE)"},
      {"unknown_interpolation.gltf",
       "unknown_interpolation.gltf: animations[0] (\"Bend\").samplers[0]: interpolation "
       "'SMOOTH' is not STEP, LINEAR or CUBICSPLINE"},
      {"duplicate_channel.gltf",
       "duplicate_channel.gltf: animations[0] (\"Bend\").channels[1]: nodes[3] rotation is the "
       "target of an earlier channel too"},
      {"animated_matrix_node.gltf",
       "animated_matrix_node.gltf: animations[0] (\"Bend\").channels[0]: targets nodes[3], "
       "which has a matrix (an animated node needs translation, rotation, scale)"},
      {"position_component_type.gltf",
       "position_component_type.gltf: meshes[0] (\"Triangle\").primitives[0].attributes."
       "POSITION: accessors[0]: componentType UNSIGNED_SHORT (5123) is not allowed here, "
       "expected FLOAT"},
      {"joints_normalized.gltf",
       "joints_normalized.gltf: meshes[0] (\"Triangle\").primitives[0].attributes.JOINTS_0: "
       "accessors[2]: componentType normalized UNSIGNED_BYTE (5121) is not allowed here, "
       "expected UNSIGNED_BYTE or UNSIGNED_SHORT, not normalized"},
      {"buffer_view_out_of_buffer.gltf",
       "buffer_view_out_of_buffer.gltf: bufferViews[6]: byteOffset 240 + byteLength 40 runs "
       "past the end of buffers[0] (272 bytes)"},
      {"sparse_index_out_of_range.gltf",
       "sparse_index_out_of_range.gltf: accessors[0].sparse.indices: element 0: index 5 out of "
       "range [0, 3)"},
      {"byte_stride_too_small.gltf",
       "byte_stride_too_small.gltf: accessors[3]: byteStride 8 of bufferViews[3] is smaller "
       "than one element (16 bytes)"},
      {"misaligned_accessor.gltf",
       "misaligned_accessor.gltf: accessors[3]: byteOffset 2 (buffer byte 58) is not a multiple "
       "of the component size (4 bytes)"},
      {"weights_without_joints.gltf",
       "weights_without_joints.gltf: meshes[0] (\"Triangle\").primitives[0]: WEIGHTS_0 without "
       "JOINTS_0"},
      {"no_position.gltf",
       "no_position.gltf: meshes[0] (\"Triangle\").primitives[0]: no POSITION attribute"},
      {"attribute_count.gltf",
       "attribute_count.gltf: meshes[0] (\"Triangle\").primitives[0].attributes.WEIGHTS_0: "
       "accessors[3]: count 2, expected 3 (the POSITION count)"},
      {"scene_node_not_root.gltf",
       "scene_node_not_root.gltf: scenes[0].nodes[1]: nodes[3] is not a root (a child of "
       "nodes[2])"},
  };
}

class GltfReaderBadFile : public ::testing::TestWithParam<BadFile> {};

TEST_P(GltfReaderBadFile, FailsWithTheExpectedMessage) {
  const Result<GltfScene> scene = ReadGltf(kCorpus + "/" + GetParam().file);
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message, GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(GltfCorpus, GltfReaderBadFile, ::testing::ValuesIn(BadFiles()),
                         BadFileName);

TEST(GltfReaderCorpusFiles, ValidFilesRead) {
  for (const std::string name : {"valid.gltf", "valid.glb"}) {
    const Result<GltfScene> scene = ReadGltf(kCorpus + "/" + name);
    EXPECT_TRUE(scene.ok()) << scene.error().message;
  }
}

// Every prefix of a valid GLB fails cleanly (and without reading past the end).
TEST(GltfReaderTruncation, EveryPrefixOfAGlbFails) {
  const Result<std::string> whole = ReadFileBytes(kCorpus + "/valid.glb");
  ASSERT_TRUE(whole.ok());
  const std::string dir = testing::MakeTempDir("gltf-prefix");
  for (size_t size = 0; size < whole->size(); ++size) {
    const Result<GltfScene> scene =
        ReadGltf(testing::WriteTestFile(dir, "cut.glb", whole->substr(0, size)));
    ASSERT_FALSE(scene.ok()) << "prefix of " << size << " bytes";
    const std::string& message = scene.error().message;
    EXPECT_EQ(message.rfind("cut.glb: ", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

// Every prefix of a valid .gltf fails cleanly too (the JSON is cut).
TEST(GltfReaderTruncation, EveryPrefixOfAGltfFails) {
  const Result<std::string> whole = ReadFileBytes(kCorpus + "/valid.gltf");
  ASSERT_TRUE(whole.ok());
  const std::string dir = testing::MakeTempDir("gltf-prefix");
  for (size_t size = 0; size + 2 < whole->size(); size += 7) {
    const Result<GltfScene> scene =
        ReadGltf(testing::WriteTestFile(dir, "cut.gltf", whole->substr(0, size)));
    ASSERT_FALSE(scene.ok()) << "prefix of " << size << " bytes";
    EXPECT_EQ(scene.error().message.rfind("cut.gltf: ", 0), 0u) << scene.error().message;
    EXPECT_EQ(scene.error().message.find('\n'), std::string::npos) << scene.error().message;
  }
}

// Each byte of a valid GLB inverted in turn (header, JSON and BIN chunk): the file either reads
// or fails with one line naming it; nothing crashes or reads out of bounds.
TEST(GltfReaderCorruption, EveryByteInvertedReadsOrFailsCleanly) {
  const Result<std::string> whole = ReadFileBytes(kCorpus + "/valid.glb");
  ASSERT_TRUE(whole.ok());
  const std::string dir = testing::MakeTempDir("gltf-corrupt");
  int failures = 0;
  for (size_t k = 0; k < whole->size(); ++k) {
    std::string bytes = *whole;
    bytes[k] = static_cast<char>(~bytes[k]);
    const Result<GltfScene> scene = ReadGltf(testing::WriteTestFile(dir, "bad.glb", bytes));
    if (scene.ok()) continue;
    ++failures;
    const std::string& message = scene.error().message;
    EXPECT_EQ(message.rfind("bad.glb: ", 0), 0u) << "byte " << k << ": " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "byte " << k << ": " << message;
  }
  EXPECT_GT(failures, 1000);  // most bytes matter: the header, the JSON text, indices, floats
}

// Every number of valid.gltf (indices, counts, offsets, strides, component types, modes,
// transforms) replaced in turn by each of a few awkward values: the file either reads or fails
// with one line naming it.
TEST(GltfReaderCorruption, EveryNumberReplacedReadsOrFailsCleanly) {
  const Result<std::string> text = ReadFileBytes(kCorpus + "/valid.gltf");
  ASSERT_TRUE(text.ok());
  const nlohmann::json valid = nlohmann::json::parse(*text);
  std::vector<nlohmann::json::json_pointer> numbers;
  const nlohmann::json flat = valid.flatten();
  for (const auto& [pointer, value] : flat.items()) {
    if (value.is_number()) numbers.emplace_back(pointer);
  }
  ASSERT_EQ(numbers.size(), 66u);
  const nlohmann::json replacements = nlohmann::json::parse(
      "[-1, 0, 1, 2, 3, 5, 7, 16, 255, 65536, 2147483647, -2147483648, 4294967296, 1e18, 0.5, "
      "1e300]");
  const std::string dir = testing::MakeTempDir("gltf-numbers");
  int variants = 0, failures = 0;
  for (const auto& pointer : numbers) {
    for (const nlohmann::json& replacement : replacements) {
      nlohmann::json changed = valid;
      changed[pointer] = replacement;
      ++variants;
      const Result<GltfScene> scene =
          ReadGltf(testing::WriteTestFile(dir, "bad.gltf", changed.dump()));
      if (scene.ok()) continue;
      ++failures;
      const std::string& message = scene.error().message;
      const std::string where = pointer.to_string() + " = " + replacement.dump() + ": ";
      EXPECT_EQ(message.rfind("bad.gltf: ", 0), 0u) << where << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << where << message;
    }
  }
  // Most values are wrong for most numbers (an index, count, offset or component type out of
  // range, a non-integer index). What reads: any value of a translation entry (48 variants), and
  // a number replaced by itself or by another value that still fits (an index, offset or
  // count). Measured: 937 of the 1056 variants fail, 119 read.
  EXPECT_EQ(variants, 66 * 16);
  EXPECT_GE(failures, 900);
  EXPECT_GE(variants - failures, 60);
  std::printf("%d of %d variants fail, %d read\n", failures, variants, variants - failures);
}

TEST(GltfReaderBuffers, ProblemsTinygltfFindsInOurWords) {
  const std::string dir = testing::MakeTempDir("gltf-buffers");
  const std::string asset = R"("asset": {"version": "2.0"})";
  Result<GltfScene> scene = ReadGltf(testing::WriteTestFile(
      dir, "no-uri.gltf", "{" + asset + R"(, "buffers": [{"byteLength": 4}]})"));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message, "no-uri.gltf: buffers[0]: no uri (a .gltf buffer needs one)");

  testing::WriteTestFile(dir, "short.bin", "12345678");
  scene = ReadGltf(testing::WriteTestFile(
      dir, "size.gltf", "{" + asset + R"(, "buffers": [{"byteLength": 8, "uri": "short.bin"},
                                     {"byteLength": 12, "uri": "short.bin"}]})"));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message,
            "size.gltf: buffers[1]: short.bin has 8 bytes, byteLength is 12");

  scene = ReadGltf(testing::WriteTestFile(
      dir, "two.glb",
      testing::MakeGlb("{" + asset + R"(, "buffers": [{"byteLength": 4}, {"byteLength": 4}]})",
                       "abcd")));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message,
            "two.glb: buffers[1]: no uri (only buffers[0] may use the GLB BIN chunk)");
}

TEST(GltfReaderMissingFile, NamesTheFile) {
  const Result<GltfScene> scene = ReadGltf(testing::MakeTempDir("gltf-missing") + "/absent.glb");
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message, "absent.glb: file not found");
}

TEST(GltfReaderGlb, NotAGlbAndShortHeaders) {
  const std::string dir = testing::MakeTempDir("gltf-glb");
  Result<GltfScene> scene = ReadGltf(testing::WriteTestFile(dir, "text.glb", "{\"asset\": {}}"));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message, "text.glb: not a GLB file (no 'glTF' magic)");
  scene = ReadGltf(testing::WriteTestFile(dir, "short.glb", "glTF\x02"));
  ASSERT_FALSE(scene.ok());
  EXPECT_EQ(scene.error().message, "short.glb: truncated GLB: 5 bytes, the header alone needs 12");
  // A BIN chunk is optional; a GLB without one whose JSON refers to no buffer reads.
  scene = ReadGltf(testing::WriteTestFile(
      dir, "json-only.glb", testing::MakeGlb(R"({"asset": {"version": "2.0"}})", "")));
  EXPECT_TRUE(scene.ok()) << scene.error().message;
}

}  // namespace
}  // namespace marionette::io
