// Path-aware read access to a parsed JSON document, shared by the JSON readers (seed rig, pose
// file, keyframe file).
//
// Every accessor checks the type before reading and returns an Error naming the file and the JSON
// path of the value ("robot-arm.json: bones[3].rest_T[1][2]: not a number (got a string)"), so no
// exception escapes. nlohmann::json stays inside json_access.cpp.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math_types.h"
#include "core/base/result.h"

namespace marionette::io {

class JsonValue;

// A parsed JSON document. Owns the tree; JsonValue views into it stay valid while it lives
// (moving the document keeps them valid).
class JsonDocument {
 public:
  // Parses `text` (strict JSON, no comments). Syntax errors name `file` and the place where
  // parsing stopped as "line L, column C" (1-based, the last character read), plus the innermost
  // array or object being read ("line 3, column 40 (in bones[0].rest_T[1])"). Numbers that
  // overflow a double (1e999) are syntax errors too.
  static Result<JsonDocument> Parse(std::string_view text, std::string_view file);
  // Reads the file at `path` and parses it; errors name BaseName(path).
  static Result<JsonDocument> Read(const std::string& path);

  JsonDocument(JsonDocument&& other) noexcept;
  JsonDocument& operator=(JsonDocument&& other) noexcept;
  ~JsonDocument();

  JsonValue root() const;
  const std::string& file() const;  // the file name used in error messages

 private:
  struct Impl;
  explicit JsonDocument(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// A view of one value of a JsonDocument, with its path from the root ("bones[3].rest_T").
class JsonValue {
 public:
  // JSON path of this value: "" for the root, then ".key" / "[i]" steps ("bones[3].rest_T[1]").
  const std::string& path() const { return path_; }
  // "<file>: <path>: <what>" (no path part for the root).
  Error ErrorAt(std::string_view what) const;

  bool IsObject() const;
  bool IsArray() const;
  bool IsString() const;
  // "null", "a boolean", "a number", "a string", "an array", "an object".
  std::string_view TypeName() const;

  // The member `key` of an object; nullopt when this is not an object or has no such member.
  std::optional<JsonValue> Find(std::string_view key) const;
  // The member `key` of an object. Errors: this is not an object; "<path>.key: missing".
  Result<JsonValue> Get(std::string_view key) const;
  // The elements of an array. Error: this is not an array.
  Result<std::vector<JsonValue>> Elements() const;
  // The elements of an array of exactly `count` elements.
  Result<std::vector<JsonValue>> Elements(size_t count) const;

  // A finite number (integer or floating point). Error: "not a number (got a string)".
  Result<double> Number() const;
  // A number with an integral value that fits an int (1 and 1.0 both read as 1).
  Result<int> Int() const;
  Result<std::string> String() const;
  Result<bool> Bool() const;
  // An array of 3 numbers.
  Result<Vec3> Vector3() const;
  // An array of `rows` arrays of `cols` numbers each (row-major rows): rows by cols.
  Result<Eigen::MatrixXd> Matrix(int rows, int cols) const;

 private:
  friend class JsonDocument;
  // `node` is a const nlohmann::json* of the owning document; `file` outlives the view.
  JsonValue(const void* node, const std::string* file, std::string path);
  JsonValue Child(const void* node, std::string step) const;

  const void* node_;
  const std::string* file_;
  std::string path_;
};

}  // namespace marionette::io
