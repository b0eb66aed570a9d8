#include "core/io/line_tokens.h"

namespace marionette::io {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

}  // namespace

bool LineTokens::Next(std::string_view* token, int* line) {
  while (offset_ < text_.size()) {
    const char c = text_[offset_];
    if (c == '\n') {
      ++line_;
      ++offset_;
    } else if (IsSpace(c)) {
      ++offset_;
    } else {
      const size_t start = offset_;
      while (offset_ < text_.size() && text_[offset_] != '\n' && !IsSpace(text_[offset_])) {
        ++offset_;
      }
      *token = text_.substr(start, offset_ - start);
      *line = line_;
      return true;
    }
  }
  return false;
}

std::vector<std::string_view> LineTokens::RestOfLine() {
  std::vector<std::string_view> tokens;
  const int line = line_;
  std::string_view token;
  int token_line = 0;
  size_t before = offset_;
  while (Next(&token, &token_line)) {
    if (token_line != line) {
      offset_ = before;  // give the token on the next line back
      line_ = line;
      break;
    }
    tokens.push_back(token);
    before = offset_;
  }
  return tokens;
}

int LineTokens::PeekLine() {
  const size_t offset = offset_;
  const int line = line_;
  std::string_view token;
  int token_line = line_;
  const bool found = Next(&token, &token_line);
  offset_ = offset;
  const int result = found ? token_line : line_;
  line_ = line;
  return result;
}

}  // namespace marionette::io
