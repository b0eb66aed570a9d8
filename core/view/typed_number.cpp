#include "core/view/typed_number.h"

#include <charconv>

namespace marionette::view {

std::optional<double> ParseTypedNumber(std::string_view text) {
  if (text.empty()) return std::nullopt;
  const bool negative = text.front() == '-';
  const std::string_view magnitude = negative ? text.substr(1) : text;
  if (magnitude.empty() || magnitude == ".") return negative ? -0.0 : 0.0;
  for (char c : magnitude) {
    if ((c < '0' || c > '9') && c != '.') return std::nullopt;
  }
  double value = 0;
  const char* end = magnitude.data() + magnitude.size();
  const std::from_chars_result parsed = std::from_chars(magnitude.data(), end, value);
  if (parsed.ec != std::errc() || parsed.ptr != end) return std::nullopt;
  return negative ? -value : value;
}

bool TypedNumber::Type(char c) {
  if (c == '-') {
    if (!text_.empty() && text_.front() == '-') {
      text_.erase(0, 1);
    } else {
      text_.insert(0, 1, '-');
    }
    return true;
  }
  if (c == '.' && text_.find('.') != std::string::npos) return false;
  if ((c < '0' || c > '9') && c != '.') return false;
  text_ += c;
  return true;
}

void TypedNumber::Backspace() {
  if (!text_.empty()) text_.pop_back();
}

}  // namespace marionette::view
