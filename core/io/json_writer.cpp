#include "core/io/json_writer.h"

#include <cassert>
#include <cstdio>

#include "core/base/format_number.h"

namespace marionette::io {

void JsonWriter::BeforeItem() {
  if (after_key_) {  // a member's value: right after its key
    after_key_ = false;
    return;
  }
  if (levels_.empty()) return;
  Level& level = levels_.back();
  if (!level.empty) out_ += ',';
  if (pending_indent_ >= 0) {
    out_ += '\n';
    out_.append(static_cast<size_t>(pending_indent_), ' ');
  } else if (!level.empty) {
    out_ += ' ';
  }
  pending_indent_ = -1;
  level.empty = false;
}

void JsonWriter::BeforeClose() {
  assert(!levels_.empty() && !after_key_ && "a closing bracket where none is open");
  if (pending_indent_ >= 0) {
    out_ += '\n';
    out_.append(static_cast<size_t>(pending_indent_), ' ');
  }
  pending_indent_ = -1;
  levels_.pop_back();
}

void JsonWriter::Open(char bracket, bool object) {
  assert((levels_.empty() || !levels_.back().object || after_key_) && "a value needs a key");
  BeforeItem();
  out_ += bracket;
  levels_.push_back({object, true});
}

JsonWriter& JsonWriter::BeginObject() {
  Open('{', true);
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  Open('[', false);
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  assert(!levels_.empty() && levels_.back().object && "EndObject without BeginObject");
  BeforeClose();
  out_ += '}';
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  assert(!levels_.empty() && !levels_.back().object && "EndArray without BeginArray");
  BeforeClose();
  out_ += ']';
  return *this;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  assert(!levels_.empty() && levels_.back().object && !after_key_ && "a key outside an object");
  BeforeItem();
  out_ += JsonString(key);
  out_ += ": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::String(std::string_view text) {
  assert((levels_.empty() || !levels_.back().object || after_key_) && "a value needs a key");
  BeforeItem();
  out_ += JsonString(text);
  return *this;
}

JsonWriter& JsonWriter::Number(double value) {
  assert((levels_.empty() || !levels_.back().object || after_key_) && "a value needs a key");
  BeforeItem();
  AppendNumber(value, &out_);
  return *this;
}

JsonWriter& JsonWriter::Int(int64_t value) {
  assert((levels_.empty() || !levels_.back().object || after_key_) && "a value needs a key");
  BeforeItem();
  out_ += std::to_string(value);
  return *this;
}

JsonWriter& JsonWriter::Bool(bool value) {
  assert((levels_.empty() || !levels_.back().object || after_key_) && "a value needs a key");
  BeforeItem();
  out_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::Null() {
  assert((levels_.empty() || !levels_.back().object || after_key_) && "a value needs a key");
  BeforeItem();
  out_ += "null";
  return *this;
}

JsonWriter& JsonWriter::Vec3(const marionette::Vec3& v) {
  BeginArray();
  for (int k = 0; k < 3; ++k) Number(v[k]);
  return EndArray();
}

JsonWriter& JsonWriter::Vec4(const marionette::Vec4& v) {
  BeginArray();
  for (int k = 0; k < 4; ++k) Number(v[k]);
  return EndArray();
}

JsonWriter& JsonWriter::NewLine(int indent) {
  pending_indent_ = indent;
  return *this;
}

std::string JsonWriter::Finish() {
  assert(levels_.empty() && !after_key_ && "Finish with a bracket still open");
  out_ += '\n';
  return std::move(out_);
}

std::string JsonString(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(c);
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
      out.append(buffer);
    } else {
      out.push_back(c);
    }
  }
  out.push_back('"');
  return out;
}

}  // namespace marionette::io
