#include "core/io/gltf_json_check.h"

#include <algorithm>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "core/base/error_location.h"
#include "core/io/json_access.h"

namespace marionette::io {
namespace {

using Json = nlohmann::json;

// Integer properties of glTF 2.0 whose value is one number.
constexpr std::string_view kIntegerKeys[] = {
    "scene",      "mesh",       "skin",    "camera",        "skeleton", "inverseBindMatrices",
    "bufferView", "buffer",     "indices", "material",      "sampler",  "input",
    "output",     "node",       "source",  "index",         "texCoord", "byteOffset",
    "byteLength", "byteStride", "count",   "componentType", "mode",     "target",
    "magFilter",  "minFilter",  "wrapS",   "wrapT"};
// Integer properties whose value is an array of numbers.
constexpr std::string_view kIntegerArrayKeys[] = {"nodes", "children", "joints"};
// Objects whose member values are accessor indices.
constexpr std::string_view kIndexObjects[] = {"attributes", "targets"};
// Properties that may exceed the int range (tinygltf reads them as size_t).
constexpr std::string_view kSizeKeys[] = {"byteOffset", "byteLength", "count"};
constexpr uint64_t kMaxInt = std::numeric_limits<int>::max();
// Arrays and objects nested deeper than this are refused: glTF needs a handful of levels, and
// tinygltf converts "extras" recursively (a deep one would overflow the stack).
constexpr size_t kMaxDepth = 256;

template <size_t N>
bool Contains(const std::string_view (&keys)[N], std::string_view key) {
  return std::find(std::begin(keys), std::end(keys), key) != std::end(keys);
}

// A SAX pass that tracks the JSON path and checks each number under an integer property; it
// stops at the first problem (or syntax error).
class IntegerChecker : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return Skip(); }
  bool boolean(bool /*value*/) override { return Skip(); }
  bool number_integer(number_integer_t value) override {
    return value < 0 ? Check(std::to_string(value) + " is negative")
                     : Unsigned(static_cast<uint64_t>(value));
  }
  bool number_unsigned(number_unsigned_t value) override { return Unsigned(value); }
  bool number_float(number_float_t /*value*/, const string_t& text) override {
    return Check(text + " is not an integer");
  }
  bool string(string_t& /*value*/) override { return Skip(); }
  bool binary(binary_t& /*value*/) override { return Skip(); }
  bool start_object(std::size_t /*size*/) override { return Open(false); }
  bool key(string_t& name) override {
    frames_.back().key = name;
    return true;
  }
  bool end_object() override { return Close(); }
  bool start_array(std::size_t /*size*/) override { return Open(true); }
  bool end_array() override { return Close(); }
  bool parse_error(std::size_t /*position*/, const std::string& /*token*/,
                   const nlohmann::detail::exception& /*error*/) override {
    syntax_error_ = true;
    return false;
  }

  bool syntax_error() const { return syntax_error_; }
  const std::string& problem_path() const { return problem_path_; }
  const std::string& problem() const { return problem_; }

 private:
  struct Frame {
    bool is_array = false;
    size_t count = 0;
    std::string key;        // the member being read (objects)
    std::string path;       // "meshes[0].primitives[1]"
    std::string owner_key;  // the property this container is (array elements inherit it)
    bool skipped = false;   // inside "extensions" or "extras"
  };

  // The path of the value that starts now; counts it in its parent array.
  std::string NextPath() {
    if (frames_.empty()) return {};
    Frame& top = frames_.back();
    if (top.is_array) return top.path + "[" + std::to_string(top.count++) + "]";
    return top.path.empty() ? top.key : top.path + "." + top.key;
  }
  // The property the next value belongs to: the member's key, or the array's property.
  std::string NextKey() const {
    if (frames_.empty()) return {};
    return frames_.back().is_array ? frames_.back().owner_key : frames_.back().key;
  }
  bool Skip() {
    NextPath();
    return true;
  }
  bool Open(bool is_array) {
    if (frames_.size() >= kMaxDepth) {
      problem_path_ = frames_.size() > 1 ? frames_[1].path : std::string();
      problem_ = "arrays and objects nested more than " + std::to_string(kMaxDepth) + " deep";
      return false;
    }
    const std::string key = NextKey();
    const bool skipped =
        (!frames_.empty() && frames_.back().skipped) || key == "extensions" || key == "extras";
    std::string path = NextPath();
    frames_.push_back(Frame{is_array, 0, {}, std::move(path), key, skipped});
    return true;
  }
  bool Close() {
    frames_.pop_back();
    return true;
  }
  // Whether the number that starts now is under an integer property.
  bool IsInteger() const {
    if (frames_.empty() || frames_.back().skipped) return false;
    const Frame& top = frames_.back();
    if (top.is_array) return Contains(kIntegerArrayKeys, top.owner_key);
    return Contains(kIntegerKeys, top.key) || Contains(kIndexObjects, top.owner_key);
  }
  bool Unsigned(uint64_t value) {
    if (value <= kMaxInt || Contains(kSizeKeys, NextKey())) return Skip();
    return Check(std::to_string(value) + " is too large (at most " + std::to_string(kMaxInt) + ")");
  }
  // Records `problem` (and stops) when the number that starts now is under an integer property.
  bool Check(std::string problem) {
    const bool integer = IsInteger();
    std::string path = NextPath();
    if (!integer) return true;
    problem_path_ = std::move(path);
    problem_ = std::move(problem);
    return false;
  }

  std::vector<Frame> frames_;
  bool syntax_error_ = false;
  std::string problem_path_;
  std::string problem_;
};

}  // namespace

Status CheckGltfJson(std::string_view json, std::string_view file) {
  IntegerChecker checker;
  try {
    Json::sax_parse(json, &checker);
  } catch (const std::exception&) {
    return Status::Ok();  // tinygltf parses it again and reports what is wrong
  }
  if (checker.syntax_error()) {
    const Result<JsonDocument> document = JsonDocument::Parse(json, file);
    return document.ok() ? Status::Ok() : Status(document.error());
  }
  if (!checker.problem().empty()) return MakeError(file, checker.problem_path(), checker.problem());
  return Status::Ok();
}

}  // namespace marionette::io
