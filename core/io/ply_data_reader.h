// Sequential reading of the data section of a PLY file, one element record at a time, for ASCII
// and binary little-endian data. Never reads past the buffer. Internal to the PLY reader.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/ply_header.h"

namespace marionette::io {

// Each reading step returns "" on success or the problem ("truncated at byte 100 (expected at
// least 104 bytes)", "'abc' is not a number"); the caller adds the file and the element.
class PlyDataReader {
 public:
  // `data` is the whole file (it must outlive the reader); reading starts at header.data_offset.
  PlyDataReader(std::string_view data, const PlyHeader& header);

  // Starts the next record. ASCII: moves to the next non-empty line (one record per line).
  std::string BeginRecord();
  // Reads one value stored as `type` into *value (integers are exact up to 2^53).
  std::string Read(PlyType type, double* value);
  // Ends the record. ASCII: no values may be left on the line.
  std::string EndRecord();

  // Binary: "" when `count` records of `record_bytes` each follow, else the truncation problem
  // and *complete_records = how many whole records do. ASCII: always "".
  std::string CheckRecords(size_t count, size_t record_bytes, size_t* complete_records) const;

  // Where the reader is, for messages: " (line 12)" for ASCII, "" for binary or at the end.
  std::string Where() const;

 private:
  std::string ReadBinary(PlyType type, double* value);
  std::string ReadAscii(PlyType type, double* value);

  std::string_view data_;
  bool binary_ = false;
  size_t offset_ = 0;                     // next unread byte
  int line_ = 0;                          // ASCII: 1-based line of the current record
  std::vector<std::string_view> tokens_;  // ASCII: the current record's values
  size_t next_token_ = 0;
  bool at_end_ = false;  // ASCII: a record was asked for after the last line
};

}  // namespace marionette::io
