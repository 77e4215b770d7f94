#include "common/app/toml_text.h"

#include <string_view>

#include "common/params/params.h"

namespace cglab {

void checkTomlText(const std::string& text, const std::string& file) {
  enum State { Plain, Comment, Basic, Literal, MultiBasic, MultiLiteral } state = Plain;
  int line = 1;
  bool nonAscii = false;   // in the current string
  // The last character outside strings and comments that is not a space or tab ('\n' at a line's start): a
  // quote opens a string only where TOML allows one (a key at a line's start or after '.', a value after '=',
  // '[', ',' or '{'). Elsewhere (`x = 76.1spit"...`) toml++ scans on through the quote as part of a bare
  // value, asking about whitespace, so what follows is not in a string for it either.
  char before = '\n';
  auto fail = [&](const std::string& why) { throw InputError(file + ":" + std::to_string(line) + ": " + why); };
  const size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  for (size_t i = start; i < text.size(); ++i) {
    const unsigned char c = (unsigned char)text[i];
    if (c == '\n') ++line;
    const bool high = c >= 0x80;
    switch (state) {
      case Plain:
        if (high) fail("a non-ASCII character outside a string; TOML allows it only in quotes or comments");
        if (c == '#') state = Comment;
        if ((c == '"' || c == '\'') && std::string_view("\n=[,{.").find(before) != std::string_view::npos) {
          const bool triple = text.compare(i, 3, std::string(3, char(c))) == 0;
          state = c == '"' ? (triple ? MultiBasic : Basic) : (triple ? MultiLiteral : Literal);
          i += triple ? 2 : 0;
          nonAscii = false;
        }
        if (c == '\n' || (c != ' ' && c != '\t' && c != '\r')) before = char(c);
        break;
      case Comment:
        if (c == '\n') state = Plain, before = '\n';
        break;
      case Basic: case MultiBasic:
        if (c == '\\') {  // the escaped character, and after a line-ending backslash the first non-space one
          size_t j = i + 1;
          if (state == MultiBasic)
            while (j < text.size() && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n')) ++j;
          if (j < text.size() && (unsigned char)text[j] >= 0x80)
            fail("a non-ASCII character right after a backslash in a string; escape it as \\uXXXX");
          if (j == i + 1) ++i;  // skip the escaped character (\" or \\ must not end or restart the string)
          break;
        }
        [[fallthrough]];
      case Literal: case MultiLiteral: {
        nonAscii = nonAscii || high;
        const char quote = state == Basic || state == MultiBasic ? '"' : '\'';
        const bool multi = state == MultiBasic || state == MultiLiteral;
        if (c != (unsigned char)quote || (multi && text.compare(i, 3, std::string(3, quote)) != 0)) break;
        i += multi ? 2 : 0;
        state = Plain, before = quote;
        // a quoted key is followed by '=', '.' or ']': toml++ reads keys asking about whitespace
        size_t j = i + 1;
        while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
        if (nonAscii && j < text.size() && (text[j] == '=' || text[j] == '.' || text[j] == ']'))
          fail("a non-ASCII character in a key; use an ASCII name");
        break;
      }
    }
  }
}

}  // namespace cglab
