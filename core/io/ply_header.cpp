#include "core/io/ply_header.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <optional>
#include <utility>

#include "core/base/error_location.h"

namespace marionette::io {
namespace {

struct TypeName {
  std::string_view name;
  PlyType type;
};

constexpr std::array<TypeName, 16> kTypeNames = {{
    {"char", PlyType::kInt8},
    {"int8", PlyType::kInt8},
    {"uchar", PlyType::kUint8},
    {"uint8", PlyType::kUint8},
    {"short", PlyType::kInt16},
    {"int16", PlyType::kInt16},
    {"ushort", PlyType::kUint16},
    {"uint16", PlyType::kUint16},
    {"int", PlyType::kInt32},
    {"int32", PlyType::kInt32},
    {"uint", PlyType::kUint32},
    {"uint32", PlyType::kUint32},
    {"float", PlyType::kFloat32},
    {"float32", PlyType::kFloat32},
    {"double", PlyType::kFloat64},
    {"float64", PlyType::kFloat64},
}};

std::optional<PlyType> ParseType(std::string_view name) {
  for (const TypeName& entry : kTypeNames) {
    if (entry.name == name) return entry.type;
  }
  return std::nullopt;
}

std::vector<std::string_view> SplitWords(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

// Builds a header line by line; each statement returns "" or the problem with that line.
class HeaderParser {
 public:
  std::string Statement(const std::vector<std::string_view>& words) {
    const std::string_view keyword = words[0];
    if (keyword == "comment" || keyword == "obj_info") return {};
    if (keyword == "format") return Format(words);
    if (keyword == "element") return Element(words);
    if (keyword == "property") return Property(words);
    return "unknown header keyword '" + std::string(keyword) + "'";
  }
  // Checks made at "end_header".
  std::string Finish() const { return has_format_ ? std::string() : "no 'format' line"; }
  PlyHeader TakeHeader() { return std::move(header_); }
  // The 1-based number of the line being parsed.
  int NextLine() { return ++line_; }

 private:
  std::string Format(const std::vector<std::string_view>& words) {
    if (words.size() != 3) return "expected 'format <type> 1.0'";
    if (has_format_) return "second 'format' line";
    if (words[1] == "ascii") {
      header_.format = PlyFormat::kAscii;
    } else if (words[1] == "binary_little_endian") {
      header_.format = PlyFormat::kBinaryLittleEndian;
    } else if (words[1] == "binary_big_endian") {
      return "binary_big_endian PLY is not supported (only ascii and binary_little_endian)";
    } else {
      return "unknown format '" + std::string(words[1]) + "'";
    }
    if (words[2] != "1.0") return "unsupported PLY version '" + std::string(words[2]) + "'";
    has_format_ = true;
    return {};
  }

  std::string Element(const std::vector<std::string_view>& words) {
    if (words.size() != 3) return "expected 'element <name> <count>'";
    PlyElement element;
    element.name = std::string(words[1]);
    element.line = line_;
    const std::string_view count = words[2];
    const auto [end, ec] =
        std::from_chars(count.data(), count.data() + count.size(), element.count);
    if (ec != std::errc() || end != count.data() + count.size()) {
      return "element count '" + std::string(count) + "' is not a non-negative integer";
    }
    if (header_.FindElement(element.name) >= 0) {
      return "second element named '" + element.name + "'";
    }
    header_.elements.push_back(std::move(element));
    return {};
  }

  std::string Property(const std::vector<std::string_view>& words) {
    if (header_.elements.empty()) return "property before any element";
    PlyProperty property;
    const bool is_list = words.size() >= 2 && words[1] == "list";
    if (words.size() != (is_list ? 5u : 3u)) {
      return is_list ? "expected 'property list <count type> <item type> <name>'"
                     : "expected 'property <type> <name>'";
    }
    const size_t type_word = is_list ? 3 : 1;
    const std::optional<PlyType> type = ParseType(words[type_word]);
    if (!type) return "unknown property type '" + std::string(words[type_word]) + "'";
    property.type = *type;
    property.is_list = is_list;
    if (is_list) {
      const std::optional<PlyType> count_type = ParseType(words[2]);
      if (!count_type) return "unknown property type '" + std::string(words[2]) + "'";
      if (!PlyTypeIsInteger(*count_type)) return "list count type must be an integer type";
      property.count_type = *count_type;
    }
    property.name = std::string(words.back());
    PlyElement& element = header_.elements.back();
    if (element.FindProperty(property.name) >= 0) {
      return "second property named '" + property.name + "' in element '" + element.name + "'";
    }
    element.properties.push_back(std::move(property));
    return {};
  }

  PlyHeader header_;
  int line_ = 0;
  bool has_format_ = false;
};

}  // namespace

size_t PlyTypeSize(PlyType type) {
  switch (type) {
    case PlyType::kInt8:
    case PlyType::kUint8:
      return 1;
    case PlyType::kInt16:
    case PlyType::kUint16:
      return 2;
    case PlyType::kInt32:
    case PlyType::kUint32:
    case PlyType::kFloat32:
      return 4;
    case PlyType::kFloat64:
      return 8;
  }
  return 8;
}

bool PlyTypeIsInteger(PlyType type) {
  return type != PlyType::kFloat32 && type != PlyType::kFloat64;
}

std::string_view PlyTypeName(PlyType type) {
  for (const TypeName& entry : kTypeNames) {
    if (entry.type == type) return entry.name;
  }
  return "double";
}

int PlyElement::FindProperty(std::string_view property_name) const {
  for (size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == property_name) return static_cast<int>(i);
  }
  return -1;
}

bool PlyElement::HasLists() const {
  for (const PlyProperty& property : properties) {
    if (property.is_list) return true;
  }
  return false;
}

size_t PlyElement::RecordBytes() const {
  size_t bytes = 0;
  for (const PlyProperty& property : properties) bytes += PlyTypeSize(property.type);
  return bytes;
}

int PlyHeader::FindElement(std::string_view element_name) const {
  for (size_t i = 0; i < elements.size(); ++i) {
    if (elements[i].name == element_name) return static_cast<int>(i);
  }
  return -1;
}

Result<PlyHeader> ParsePlyHeader(std::string_view data, std::string_view file) {
  if (data.empty()) return MakeError(file, "", "empty file (not a PLY file)");
  HeaderParser parser;
  size_t pos = 0;
  while (pos < data.size()) {
    const int line_number = parser.NextLine();
    const std::string place = "line " + std::to_string(line_number);
    const size_t newline = std::min(data.find('\n', pos), data.size());
    std::string_view line = data.substr(pos, newline - pos);
    pos = std::min(newline + 1, data.size());
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_number == 1) {
      if (line != "ply") return MakeError(file, place, "not a PLY file (first line is not 'ply')");
      continue;
    }
    const std::vector<std::string_view> words = SplitWords(line);
    if (words.empty()) continue;
    if (words[0] == "end_header" && words.size() == 1) {
      const std::string problem = parser.Finish();
      if (!problem.empty()) return MakeError(file, place, problem);
      PlyHeader header = parser.TakeHeader();
      header.data_offset = pos;
      header.data_line = line_number + 1;
      return header;
    }
    const std::string problem = parser.Statement(words);
    if (!problem.empty()) return MakeError(file, place, problem);
  }
  return MakeError(file, "header", "no 'end_header' line");
}

}  // namespace marionette::io
