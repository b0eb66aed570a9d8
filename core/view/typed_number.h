// The number typed during a modal tool (Blender-style numeric input), e.g. an exact angle in
// degrees while rotating a bone: digits and one decimal point; '-' toggles the sign wherever it is
// typed; Backspace removes the last digit or point (then the sign once nothing else is left).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace marionette::view {

// The value of `text` as typed so far: a decimal number with an optional leading '-' ("-12.5",
// "12.", ".5"); a sign or point with no digit yet ("-", ".", "-.") is 0. Nothing for "" or
// anything else (letters, two points, a sign after the first character, exponents).
std::optional<double> ParseTypedNumber(std::string_view text);

class TypedNumber {
 public:
  // Takes '0'–'9', '.' (once) and '-' (toggles the leading sign); returns whether `c` was taken.
  bool Type(char c);
  void Backspace();
  void Clear() { text_.clear(); }

  bool empty() const { return text_.empty(); }
  const std::string& text() const { return text_; }  // e.g. "-12.5"
  // ParseTypedNumber(text()): nothing while empty.
  std::optional<double> value() const { return ParseTypedNumber(text_); }

 private:
  std::string text_;
};

}  // namespace marionette::view
