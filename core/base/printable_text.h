// Text that is safe to print: what reaches a terminal or a dialog from a file (a token, JSON's
// "last read" bytes) may hold control characters or bytes that are not UTF-8.
#pragma once

#include <string>
#include <string_view>

namespace marionette {

// `text` with every byte that is not printable escaped as \xNN (two uppercase hex digits): the C0
// controls (tab and newline included, so a message stays on one line), DEL, the C1 controls
// (U+0080 to U+009F, escaped byte by byte), and every byte that is not part of a well-formed UTF-8
// sequence (overlong forms, surrogates and code points above U+10FFFF included). Printable ASCII
// and well-formed UTF-8 (such as "≥" or "θ") pass unchanged.
std::string PrintableText(std::string_view text);

}  // namespace marionette
