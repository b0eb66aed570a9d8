#include "core/io/ply_data_reader.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace marionette::io {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::vector<std::string_view> SplitValues(std::string_view line) {
  std::vector<std::string_view> values;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && IsSpace(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !IsSpace(line[i])) ++i;
    if (i > start) values.push_back(line.substr(start, i - start));
  }
  return values;
}

// The value of `size` little-endian bytes at `bytes`, as an unsigned integer.
uint64_t LittleEndianBits(const char* bytes, size_t size) {
  uint64_t bits = 0;
  for (size_t k = 0; k < size; ++k) {
    bits |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[k])) << (8 * k);
  }
  return bits;
}

double DecodeBinary(PlyType type, uint64_t bits) {
  switch (type) {
    case PlyType::kInt8:
      return static_cast<int8_t>(static_cast<uint8_t>(bits));
    case PlyType::kUint8:
      return static_cast<uint8_t>(bits);
    case PlyType::kInt16:
      return static_cast<int16_t>(static_cast<uint16_t>(bits));
    case PlyType::kUint16:
      return static_cast<uint16_t>(bits);
    case PlyType::kInt32:
      return static_cast<int32_t>(static_cast<uint32_t>(bits));
    case PlyType::kUint32:
      return static_cast<uint32_t>(bits);
    case PlyType::kFloat32:
      return std::bit_cast<float>(static_cast<uint32_t>(bits));
    case PlyType::kFloat64:
      return std::bit_cast<double>(bits);
  }
  return 0;
}

// [lowest, highest] of an integer PLY type.
void IntegerRange(PlyType type, double* lowest, double* highest) {
  switch (type) {
    case PlyType::kInt8:
      *lowest = std::numeric_limits<int8_t>::min();
      *highest = std::numeric_limits<int8_t>::max();
      return;
    case PlyType::kUint8:
      *lowest = 0;
      *highest = std::numeric_limits<uint8_t>::max();
      return;
    case PlyType::kInt16:
      *lowest = std::numeric_limits<int16_t>::min();
      *highest = std::numeric_limits<int16_t>::max();
      return;
    case PlyType::kUint16:
      *lowest = 0;
      *highest = std::numeric_limits<uint16_t>::max();
      return;
    case PlyType::kInt32:
      *lowest = std::numeric_limits<int32_t>::min();
      *highest = std::numeric_limits<int32_t>::max();
      return;
    default:
      *lowest = 0;
      *highest = std::numeric_limits<uint32_t>::max();
      return;
  }
}

// "'token'", for messages.
std::string Quoted(std::string_view token) {
  std::string quoted(1, '\'');
  quoted += token;
  quoted += '\'';
  return quoted;
}

// Parses an ASCII token ("12", "-0.5", "1e-3", "+2"); "" or the problem.
std::string ParseToken(std::string_view token, PlyType type, double* value) {
  std::string_view digits = token;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
  const char* end = digits.data() + digits.size();
  const auto [stop, ec] = std::from_chars(digits.data(), end, *value);
  if (ec == std::errc::result_out_of_range) return Quoted(token) + " is out of range";
  if (ec != std::errc() || stop != end) return Quoted(token) + " is not a number";
  if (!PlyTypeIsInteger(type)) return {};
  double lowest = 0, highest = 0;
  IntegerRange(type, &lowest, &highest);
  if (!std::isfinite(*value) || *value != std::floor(*value)) {
    return Quoted(token) + " is not an integer (property type " + std::string(PlyTypeName(type)) +
           ")";
  }
  if (*value < lowest || *value > highest) {
    return Quoted(token) + " is out of range for " + std::string(PlyTypeName(type));
  }
  return {};
}

}  // namespace

PlyDataReader::PlyDataReader(std::string_view data, const PlyHeader& header)
    : data_(data),
      binary_(header.format == PlyFormat::kBinaryLittleEndian),
      offset_(std::min(header.data_offset, data.size())),
      line_(header.data_line - 1) {}

std::string PlyDataReader::BeginRecord() {
  if (binary_) return {};
  tokens_.clear();
  next_token_ = 0;
  while (offset_ < data_.size()) {
    const size_t newline = std::min(data_.find('\n', offset_), data_.size());
    const std::string_view line = data_.substr(offset_, newline - offset_);
    offset_ = std::min(newline + 1, data_.size());
    ++line_;
    tokens_ = SplitValues(line);
    if (!tokens_.empty()) return {};
  }
  at_end_ = true;
  return "unexpected end of file after line " + std::to_string(line_);
}

std::string PlyDataReader::Read(PlyType type, double* value) {
  return binary_ ? ReadBinary(type, value) : ReadAscii(type, value);
}

std::string PlyDataReader::EndRecord() {
  if (binary_ || next_token_ == tokens_.size()) return {};
  return "unexpected extra value '" + std::string(tokens_[next_token_]) + "' (" +
         std::to_string(tokens_.size()) + " values on the line, " + std::to_string(next_token_) +
         " expected)";
}

std::string PlyDataReader::CheckRecords(size_t count, size_t record_bytes,
                                        size_t* complete_records) const {
  *complete_records = count;
  if (!binary_ || record_bytes == 0) return {};
  const size_t available = data_.size() - offset_;
  if (count <= available / record_bytes) return {};
  *complete_records = available / record_bytes;
  const double expected =
      static_cast<double>(offset_) + static_cast<double>(count) * static_cast<double>(record_bytes);
  return "truncated at byte " + std::to_string(data_.size()) + " (expected " +
         (expected < 1e18 ? std::to_string(static_cast<uint64_t>(expected)) : "more") + " bytes)";
}

std::string PlyDataReader::Where() const {
  if (binary_ || at_end_) return {};
  return " (line " + std::to_string(line_) + ")";
}

std::string PlyDataReader::ReadBinary(PlyType type, double* value) {
  const size_t size = PlyTypeSize(type);
  if (data_.size() - offset_ < size) {
    return "truncated at byte " + std::to_string(data_.size()) + " (expected at least " +
           std::to_string(offset_ + size) + " bytes)";
  }
  *value = DecodeBinary(type, LittleEndianBits(data_.data() + offset_, size));
  offset_ += size;
  return {};
}

std::string PlyDataReader::ReadAscii(PlyType type, double* value) {
  if (next_token_ >= tokens_.size()) {
    std::string problem = "too few values on the line (";
    problem += std::to_string(tokens_.size());
    problem += ")";
    return problem;
  }
  return ParseToken(tokens_[next_token_++], type, value);
}

}  // namespace marionette::io
