#include "core/io/json_access.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace marionette::io {
namespace {

JsonDocument ParseOrDie(std::string_view text) {
  Result<JsonDocument> document = JsonDocument::Parse(text, "doc.json");
  EXPECT_TRUE(document.ok()) << document.error().message;
  return std::move(document).value();
}

TEST(JsonAccess, PathsOfMembersAndElements) {
  const JsonDocument document = ParseOrDie(R"({"bones": [{"rest_T": [[1, 2], [3, "x"]]}]})");
  const JsonValue root = document.root();
  EXPECT_EQ(root.path(), "");
  const Result<JsonValue> bones = root.Get("bones");
  ASSERT_TRUE(bones.ok());
  EXPECT_EQ(bones->path(), "bones");
  const Result<std::vector<JsonValue>> elements = bones->Elements(1);
  ASSERT_TRUE(elements.ok());
  const Result<JsonValue> rest = (*elements)[0].Get("rest_T");
  ASSERT_TRUE(rest.ok());
  EXPECT_EQ(rest->path(), "bones[0].rest_T");
  const Result<Eigen::MatrixXd> matrix = rest->Matrix(2, 2);
  ASSERT_FALSE(matrix.ok());
  EXPECT_EQ(matrix.error().message, "doc.json: bones[0].rest_T[1][1]: not a number (got a string)");
  const Result<Eigen::MatrixXd> wrong_shape = rest->Matrix(3, 2);
  ASSERT_FALSE(wrong_shape.ok());
  EXPECT_EQ(wrong_shape.error().message,
            "doc.json: bones[0].rest_T: expected an array of 3 elements, got 2");
}

TEST(JsonAccess, MatrixIsRowMajorRows) {
  const JsonDocument document = ParseOrDie("[[1, 2, 3], [4, 5, 6]]");
  const Result<Eigen::MatrixXd> matrix = document.root().Matrix(2, 3);
  ASSERT_TRUE(matrix.ok()) << matrix.error().message;
  EXPECT_EQ(*matrix, (Eigen::MatrixXd(2, 3) << 1, 2, 3, 4, 5, 6).finished());
}

TEST(JsonAccess, MissingMemberAndWrongTypes) {
  const JsonDocument document = ParseOrDie(R"({"a": {"b": true}, "n": null, "s": "text"})");
  const JsonValue root = document.root();
  EXPECT_FALSE(root.Find("z").has_value());
  EXPECT_TRUE(root.Find("a").has_value());
  const Result<JsonValue> missing = root.Get("a")->Get("c");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().message, "doc.json: a.c: missing");
  EXPECT_EQ(root.Get("a")->Get("b")->Number().error().message,
            "doc.json: a.b: not a number (got a boolean)");
  EXPECT_EQ(root.Get("n")->Int().error().message, "doc.json: n: not an integer (got null)");
  EXPECT_EQ(root.Get("s")->Get("x").error().message, "doc.json: s: not an object (got a string)");
  EXPECT_EQ(root.Get("s")->Elements().error().message, "doc.json: s: not an array (got a string)");
  EXPECT_EQ(root.Get("a")->String().error().message, "doc.json: a: not a string (got an object)");
  EXPECT_EQ(*root.Get("s")->String(), "text");
  EXPECT_EQ(root.Elements().error().message, "doc.json: not an array (got an object)");
}

TEST(JsonAccess, Integers) {
  const JsonDocument document =
      ParseOrDie(R"([3, -4, 5.0, 1.5, 3000000000, -3000000000, 1e300, 2147483647])");
  const std::vector<JsonValue> values = *document.root().Elements();
  EXPECT_EQ(*values[0].Int(), 3);
  EXPECT_EQ(*values[1].Int(), -4);
  EXPECT_EQ(*values[2].Int(), 5);
  EXPECT_EQ(values[3].Int().error().message, "doc.json: [3]: not an integer (got 1.5)");
  EXPECT_EQ(values[4].Int().error().message, "doc.json: [4]: integer out of range");
  EXPECT_EQ(values[5].Int().error().message, "doc.json: [5]: integer out of range");
  EXPECT_EQ(values[6].Int().error().message, "doc.json: [6]: integer out of range");
  EXPECT_EQ(*values[7].Int(), 2147483647);
  EXPECT_EQ(*values[4].Number(), 3e9);
}

TEST(JsonAccess, Vector3) {
  const JsonDocument document = ParseOrDie(R"({"v": [1, -2.5, 1e-3], "w": [1, 2]})");
  EXPECT_EQ(*document.root().Get("v")->Vector3(), Vec3(1, -2.5, 1e-3));
  EXPECT_EQ(document.root().Get("w")->Vector3().error().message,
            "doc.json: w: expected an array of 3 elements, got 2");
}

TEST(JsonAccess, SyntaxErrorsNameLineAndColumn) {
  const Result<JsonDocument> document =
      JsonDocument::Parse("{\n  \"bones\": [\n    {\"a\": 1,}\n  ]\n}\n", "doc.json");
  ASSERT_FALSE(document.ok());
  EXPECT_EQ(document.error().message,
            "doc.json: line 3, column 13 (in bones[0]): syntax error while parsing object key - "
            "unexpected '}'; expected string literal");
}

TEST(JsonAccess, NumberOverflowIsASyntaxError) {
  const Result<JsonDocument> document =
      JsonDocument::Parse("{\"m\": [[1, 2], [3, -1e999]]}", "doc.json");
  ASSERT_FALSE(document.ok());
  EXPECT_EQ(document.error().message,
            "doc.json: line 1, column 25 (in m[1]): number overflow parsing '-1e999'");
}

TEST(JsonAccess, TrailingGarbage) {
  const Result<JsonDocument> document = JsonDocument::Parse("[1]\n]", "doc.json");
  ASSERT_FALSE(document.ok());
  EXPECT_NE(document.error().message.find("doc.json: line 2, column 1: syntax error"),
            std::string::npos)
      << document.error().message;
}

TEST(JsonAccess, DocumentMoveKeepsValues) {
  JsonDocument document = ParseOrDie(R"({"x": 2})");
  const JsonValue x = *document.root().Get("x");
  JsonDocument moved = std::move(document);
  EXPECT_EQ(*x.Number(), 2.0);
  EXPECT_EQ(moved.file(), "doc.json");
}

TEST(JsonAccess, ReadMissingFile) {
  const Result<JsonDocument> document = JsonDocument::Read("/nonexistent/dir/none.json");
  ASSERT_FALSE(document.ok());
  EXPECT_EQ(document.error().message, "none.json: file not found");
}

}  // namespace
}  // namespace marionette::io
