#include "core/io/dmat_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/base/error_location.h"
#include "core/io/line_tokens.h"
#include "core/io/read_file_bytes.h"

namespace marionette::io {
namespace {

bool ParseInt(std::string_view token, int64_t* value) {
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size();
}

// Parses the "cols rows" header line; errors name the file and "line 1".
Result<Eigen::Index> ParseHeader(LineTokens* tokens, std::string_view file, int64_t* cols,
                                 int64_t* rows) {
  const std::vector<std::string_view> header = tokens->RestOfLine();
  if (header.empty()) return MakeError(file, "line 1", "missing header 'cols rows'");
  if (header.size() != 2 || !ParseInt(header[0], cols) || !ParseInt(header[1], rows)) {
    return MakeError(file, "line 1", "header must be two integers 'cols rows'");
  }
  if (*cols < 0 || *rows < 0) return MakeError(file, "line 1", "negative dimensions");
  if (*cols == 0 && *rows == 0) {
    return MakeError(file, "line 1", "binary DMAT is not supported (header '0 0')");
  }
  constexpr int64_t kMaxValues = int64_t{1} << 40;
  // cols * rows > kMaxValues, tested without computing a product that could overflow.
  if (*cols > kMaxValues || *rows > kMaxValues || (*rows > 0 && *cols > kMaxValues / *rows)) {
    return MakeError(file, "line 1", "dimensions too large");
  }
  return static_cast<Eigen::Index>(*cols * *rows);
}

// Reads exactly `count` finite values after the header; errors name the line.
Result<std::vector<double>> ReadValues(LineTokens* tokens, std::string_view file, size_t count,
                                       size_t text_size) {
  std::vector<double> values;
  values.reserve(std::min(count, text_size / 2));
  std::string_view token;
  int line = 0;
  while (tokens->Next(&token, &line)) {
    const std::string place = "line " + std::to_string(line);
    if (values.size() == count) {
      return MakeError(file, place,
                       "more values than the header's cols * rows = " + std::to_string(count));
    }
    double value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec == std::errc::result_out_of_range) {
      return MakeError(file, place, "value '" + std::string(token) + "' is out of range");
    }
    if (ec != std::errc() || end != token.data() + token.size()) {
      return MakeError(file, place, "value '" + std::string(token) + "' is not a number");
    }
    if (!std::isfinite(value)) {
      return MakeError(file, place, "value '" + std::string(token) + "' is not finite");
    }
    values.push_back(value);
  }
  if (values.size() < count) {
    return MakeError(file, "",
                     "expected " + std::to_string(count) + " values (cols * rows), found " +
                         std::to_string(values.size()));
  }
  return values;
}

}  // namespace

Result<Eigen::MatrixXd> ReadDmat(const std::string& path) {
  const Result<std::string> text = ReadFileBytes(path);
  if (!text.ok()) return text.error();
  return ParseDmat(*text, BaseName(path));
}

Result<Eigen::MatrixXd> ParseDmat(std::string_view text, std::string_view file) {
  LineTokens tokens(text);
  int64_t cols = 0, rows = 0;
  const Result<Eigen::Index> count = ParseHeader(&tokens, file, &cols, &rows);
  if (!count.ok()) return count.error();
  const Result<std::vector<double>> values =
      ReadValues(&tokens, file, static_cast<size_t>(*count), text.size());
  if (!values.ok()) return values.error();
  return Eigen::MatrixXd(Eigen::Map<const Eigen::MatrixXd>(
      values->data(), static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols)));
}

}  // namespace marionette::io
