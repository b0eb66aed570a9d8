// Whitespace-separated tokens of a text, with their 1-based line numbers, for the line-oriented
// text formats (DMAT, BVH).
#pragma once

#include <string_view>
#include <vector>

namespace marionette::io {

class LineTokens {
 public:
  explicit LineTokens(std::string_view text) : text_(text) {}

  // The next token (in *token) and its 1-based line (in *line); false at the end of the text.
  bool Next(std::string_view* token, int* line);
  // The tokens left on the current line (consumed).
  std::vector<std::string_view> RestOfLine();
  // The line of the next token (the last line at the end of the text), without consuming it.
  int PeekLine();

 private:
  std::string_view text_;
  size_t offset_ = 0;
  int line_ = 1;
};

}  // namespace marionette::io
