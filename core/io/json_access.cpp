#include "core/io/json_access.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>

#include "core/base/error_location.h"
#include "core/base/format_number.h"
#include "core/io/read_file_bytes.h"

namespace marionette::io {
namespace {

using Json = nlohmann::json;

const Json& AsJson(const void* node) { return *static_cast<const Json*>(node); }

// A SAX pass that only tracks where the parser is, to describe a syntax error: the byte offset
// and the path of the innermost open array or object.
class ErrorLocator : public nlohmann::json_sax<Json> {
 public:
  bool null() override { return Value(); }
  bool boolean(bool) override { return Value(); }
  bool number_integer(number_integer_t) override { return Value(); }
  bool number_unsigned(number_unsigned_t) override { return Value(); }
  bool number_float(number_float_t, const string_t&) override { return Value(); }
  bool string(string_t&) override { return Value(); }
  bool binary(binary_t&) override { return Value(); }
  bool start_object(std::size_t) override { return Open(false); }
  bool key(string_t& name) override {
    frames_.back().key = name;
    return true;
  }
  bool end_object() override { return Close(); }
  bool start_array(std::size_t) override { return Open(true); }
  bool end_array() override { return Close(); }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    position_ = position;
    reason_ = ex.what();
    failed_ = true;
    return false;
  }

  bool failed() const { return failed_; }
  size_t position() const { return position_; }
  const std::string& reason() const { return reason_; }
  std::string open_path() const { return frames_.empty() ? std::string() : frames_.back().path; }

 private:
  struct Frame {
    bool is_array = false;
    size_t count = 0;
    std::string key;
    std::string path;
  };

  // The path of the value that starts now; counts it in its parent array.
  std::string NextPath() {
    if (frames_.empty()) return {};
    Frame& top = frames_.back();
    if (top.is_array) return top.path + "[" + std::to_string(top.count++) + "]";
    return top.path.empty() ? top.key : top.path + "." + top.key;
  }
  bool Value() {
    NextPath();
    return true;
  }
  bool Open(bool is_array) {
    std::string path = NextPath();
    frames_.push_back(Frame{is_array, 0, {}, std::move(path)});
    return true;
  }
  bool Close() {
    frames_.pop_back();
    return true;
  }

  std::vector<Frame> frames_;
  size_t position_ = 0;
  std::string reason_;
  bool failed_ = false;
};

// nlohmann's message without "[json.exception.parse_error.101] parse error at line 1, column 5: ".
std::string StripExceptionPrefix(std::string reason) {
  if (!reason.empty() && reason.front() == '[') {
    const size_t close = reason.find("] ");
    if (close != std::string::npos) reason.erase(0, close + 2);
  }
  if (reason.rfind("parse error", 0) == 0) {
    const size_t colon = reason.find(": ");
    if (colon != std::string::npos) reason.erase(0, colon + 2);
  }
  return reason;
}

Error SyntaxError(std::string_view text, std::string_view file, const std::string& fallback) {
  ErrorLocator locator;
  try {
    Json::sax_parse(text, &locator);
  } catch (const std::exception&) {
    // The locator never throws; a failure here leaves the fallback message.
  }
  if (!locator.failed()) return MakeError(file, "", StripExceptionPrefix(fallback));
  std::string place = LineColumnAt(text, locator.position() > 0 ? locator.position() - 1 : 0);
  if (!locator.open_path().empty()) place += " (in " + locator.open_path() + ")";
  return MakeError(file, place, StripExceptionPrefix(locator.reason()));
}

}  // namespace

struct JsonDocument::Impl {
  Json root;
  std::string file;
};

JsonDocument::JsonDocument(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
JsonDocument::JsonDocument(JsonDocument&& other) noexcept = default;
JsonDocument& JsonDocument::operator=(JsonDocument&& other) noexcept = default;
JsonDocument::~JsonDocument() = default;

Result<JsonDocument> JsonDocument::Parse(std::string_view text, std::string_view file) {
  auto impl = std::make_unique<Impl>();
  impl->file = std::string(file);
  try {
    impl->root = Json::parse(text);
  } catch (const Json::exception& e) {
    return SyntaxError(text, file, e.what());
  }
  return JsonDocument(std::move(impl));
}

Result<JsonDocument> JsonDocument::Read(const std::string& path) {
  Result<std::string> text = ReadFileBytes(path);
  if (!text.ok()) return text.error();
  return Parse(*text, BaseName(path));
}

JsonValue JsonDocument::root() const { return JsonValue(&impl_->root, &impl_->file, ""); }

const std::string& JsonDocument::file() const { return impl_->file; }

JsonValue::JsonValue(const void* node, const std::string* file, std::string path)
    : node_(node), file_(file), path_(std::move(path)) {}

JsonValue JsonValue::Child(const void* node, std::string step) const {
  return JsonValue(node, file_, path_ + step);
}

Error JsonValue::ErrorAt(std::string_view what) const { return MakeError(*file_, path_, what); }

bool JsonValue::IsObject() const { return AsJson(node_).is_object(); }
bool JsonValue::IsArray() const { return AsJson(node_).is_array(); }
bool JsonValue::IsString() const { return AsJson(node_).is_string(); }

std::string_view JsonValue::TypeName() const {
  const Json& json = AsJson(node_);
  if (json.is_null()) return "null";
  if (json.is_boolean()) return "a boolean";
  if (json.is_number()) return "a number";
  if (json.is_string()) return "a string";
  if (json.is_array()) return "an array";
  if (json.is_object()) return "an object";
  return "a binary value";
}

std::optional<JsonValue> JsonValue::Find(std::string_view key) const {
  const Json& json = AsJson(node_);
  if (!json.is_object()) return std::nullopt;
  const auto it = json.find(key);
  if (it == json.end()) return std::nullopt;
  return Child(&*it, (path_.empty() ? "" : ".") + std::string(key));
}

Result<JsonValue> JsonValue::Get(std::string_view key) const {
  if (!IsObject()) return ErrorAt("not an object (got " + std::string(TypeName()) + ")");
  std::optional<JsonValue> member = Find(key);
  if (!member) {
    return Child(node_, (path_.empty() ? "" : ".") + std::string(key)).ErrorAt("missing");
  }
  return std::move(member).value();
}

Result<std::vector<JsonValue>> JsonValue::Elements() const {
  const Json& json = AsJson(node_);
  if (!json.is_array()) return ErrorAt("not an array (got " + std::string(TypeName()) + ")");
  std::vector<JsonValue> elements;
  elements.reserve(json.size());
  for (size_t i = 0; i < json.size(); ++i) {
    elements.push_back(Child(&json[i], "[" + std::to_string(i) + "]"));
  }
  return elements;
}

Result<std::vector<JsonValue>> JsonValue::Elements(size_t count) const {
  Result<std::vector<JsonValue>> elements = Elements();
  if (elements.ok() && elements->size() != count) {
    return ErrorAt("expected an array of " + std::to_string(count) + " elements, got " +
                   std::to_string(elements->size()));
  }
  return elements;
}

Result<double> JsonValue::Number() const {
  const Json& json = AsJson(node_);
  if (!json.is_number()) return ErrorAt("not a number (got " + std::string(TypeName()) + ")");
  const double value = json.get<double>();
  if (!std::isfinite(value)) return ErrorAt("not a finite number");
  return value;
}

Result<int> JsonValue::Int() const {
  const Json& json = AsJson(node_);
  if (!json.is_number()) return ErrorAt("not an integer (got " + std::string(TypeName()) + ")");
  constexpr int kMax = std::numeric_limits<int>::max();
  constexpr int kMin = std::numeric_limits<int>::min();
  if (json.is_number_unsigned()) {
    const auto value = json.get<uint64_t>();
    if (value > static_cast<uint64_t>(kMax)) return ErrorAt("integer out of range");
    return static_cast<int>(value);
  }
  if (json.is_number_integer()) {
    const auto value = json.get<int64_t>();
    if (value > kMax || value < kMin) return ErrorAt("integer out of range");
    return static_cast<int>(value);
  }
  const double value = json.get<double>();
  if (!std::isfinite(value)) return ErrorAt("not a finite number");
  if (value != std::floor(value)) {
    return ErrorAt("not an integer (got " + FormatNumber(value) + ")");
  }
  if (value > kMax || value < kMin) return ErrorAt("integer out of range");
  return static_cast<int>(value);
}

Result<bool> JsonValue::Bool() const {
  const Json& json = AsJson(node_);
  if (!json.is_boolean()) return ErrorAt("not a boolean (got " + std::string(TypeName()) + ")");
  return json.get<bool>();
}

Result<std::string> JsonValue::String() const {
  const Json& json = AsJson(node_);
  if (!json.is_string()) return ErrorAt("not a string (got " + std::string(TypeName()) + ")");
  return json.get<std::string>();
}

Result<Vec3> JsonValue::Vector3() const {
  Result<std::vector<JsonValue>> elements = Elements(3);
  if (!elements.ok()) return elements.error();
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    Result<double> number = (*elements)[static_cast<size_t>(k)].Number();
    if (!number.ok()) return number.error();
    v[k] = *number;
  }
  return v;
}

Result<Eigen::MatrixXd> JsonValue::Matrix(int rows, int cols) const {
  Result<std::vector<JsonValue>> row_values = Elements(static_cast<size_t>(rows));
  if (!row_values.ok()) return row_values.error();
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    Result<std::vector<JsonValue>> row =
        (*row_values)[static_cast<size_t>(r)].Elements(static_cast<size_t>(cols));
    if (!row.ok()) return row.error();
    for (int c = 0; c < cols; ++c) {
      Result<double> number = (*row)[static_cast<size_t>(c)].Number();
      if (!number.ok()) return number.error();
      m(r, c) = *number;
    }
  }
  return m;
}

}  // namespace marionette::io
