// The header of a PLY 1.0 file: its format, elements and their properties.
//
// Format reference: Greg Turk, "The PLY Polygon File Format"
// (http://paulbourke.net/dataformats/ply/). Internal to the PLY reader.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/result.h"

namespace marionette::io {

enum class PlyFormat { kAscii, kBinaryLittleEndian };

// The PLY scalar types; the names "char"/"int8", "uchar"/"uint8", ... "double"/"float64" map here.
enum class PlyType { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

// Bytes of one binary value of `type` (1, 2, 4 or 8).
size_t PlyTypeSize(PlyType type);
bool PlyTypeIsInteger(PlyType type);
// The canonical PLY name ("uchar", "float", ...), for messages.
std::string_view PlyTypeName(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::kFloat64;  // the value type; for a list, the type of its items
  bool is_list = false;
  PlyType count_type = PlyType::kUint8;  // lists only: the type of the item count (an integer)
};

struct PlyElement {
  std::string name;
  size_t count = 0;                     // number of records in the data section
  std::vector<PlyProperty> properties;  // in record order
  int line = 0;                         // 1-based header line of the "element" statement

  // Index of the property called `property_name`, or -1.
  int FindProperty(std::string_view property_name) const;
  bool HasLists() const;
  // Bytes of one binary record; only meaningful when !HasLists().
  size_t RecordBytes() const;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;  // in data order
  size_t data_offset = 0;            // byte offset of the data section (after "end_header\n")
  int data_line = 0;                 // 1-based line number where the data section starts

  // Index of the element called `element_name`, or -1.
  int FindElement(std::string_view element_name) const;
};

// Parses the header at the start of `data` (the whole file). Errors name `file` and the header
// line ("line 3: unknown property type 'float3'"); big-endian files are rejected.
Result<PlyHeader> ParsePlyHeader(std::string_view data, std::string_view file);

}  // namespace marionette::io
