// The one JSON writer of every file Marionette writes (eval, ik, the keyframe file, the seed rig,
// the editor's report). The caller chooses the layout: items (members or elements) follow one
// another as ", ", unless NewLine(n) put the next item, or the closing bracket, on a new line
// indented by n spaces. Numbers have 17 significant digits (FormatNumber), so every double reads
// back exactly and a file written, read and written again keeps its bytes. Strings are escaped.
// Programmer mistakes (a value where a key is due, unbalanced brackets) are asserted.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::io {

class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  // A member's key, inside an object: "key": (its value comes next).
  JsonWriter& Key(std::string_view key);

  JsonWriter& String(std::string_view text);
  JsonWriter& Number(double value);  // finite (asserted)
  JsonWriter& Int(int64_t value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();
  JsonWriter& Vec3(const marionette::Vec3& v);  // [x, y, z]
  JsonWriter& Vec4(const marionette::Vec4& v);  // [x, y, z, w]

  // The next item or closing bracket starts a new line, indented by `indent` spaces.
  JsonWriter& NewLine(int indent);

  // The text so far, every bracket closed (asserted), plus a final newline.
  std::string Finish();

 private:
  void BeforeItem();  // the separator and any new line before a member or an element
  void BeforeClose();
  void Open(char bracket, bool object);

  struct Level {
    bool object = false;
    bool empty = true;  // no item yet
  };
  std::string out_;
  std::vector<Level> levels_;
  int pending_indent_ = -1;  // ≥ 0: NewLine was asked for
  bool after_key_ = false;   // a key was written and its value is due
};

// JSON string literal for `text` (quotes included; ", \ and control characters escaped).
std::string JsonString(std::string_view text);

}  // namespace marionette::io
