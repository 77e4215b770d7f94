#include "common/lesson/toml_text.h"

#include <string_view>

#include "common/i18n/text.h"
#include "common/params/params.h"

namespace cglab {

void checkTomlText(const std::string& text, const std::string& file) {
  enum State { Plain, Bare, Comment, Basic, Literal, MultiBasic, MultiLiteral } state = Plain;
  int line = 1;
  bool nonAscii = false;   // in the current string
  // Where the scan is outside strings and comments: the last structural character, not a space or tab ('\n'
  // at a line's start, 'A' an array's '[', 'H' a table header's, 'v' the end of a bare value). A quote opens
  // a string only where TOML allows one: a key at a line's start, after '.' or '{' or ','; a value after
  // '=', ',' or an array's '['. A value that starts otherwise is bare (a number, a date, a boolean, or an
  // error) and toml++ reads it on, quotes and brackets included, up to whitespace, ']', '}', ',' or '#',
  // asking of every character whether it is whitespace: there non-ASCII is refused too (`id = 76.1spit"…`).
  char before = '\n', openedAt = '\n';  // openedAt: `before` where the current string opened
  auto fail = [&](const std::string& why) { throw InputError(trf("%s:%d: %s", file.c_str(), line, tr(why).c_str())); };
  const size_t start = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  for (size_t i = start; i < text.size(); ++i) {
    const unsigned char c = (unsigned char)text[i];
    if (c == '\n') ++line;
    const bool high = c >= 0x80, space = c == ' ' || c == '\t' || c == '\r';
    switch (state) {
      case Bare:
        if (high) fail("a non-ASCII character in or after a bare value; TOML allows it only in quotes or comments");
        if (!(space || c == '\n' || c == ']' || c == '}' || c == ',' || c == '#')) break;
        state = Plain, before = 'v';
        [[fallthrough]];
      case Plain:
        if (high) fail("a non-ASCII character outside a string; TOML allows it only in quotes or comments");
        if (space) break;
        if (c == '#') {
          state = Comment;
        } else if (c == '"' || c == '\'') {
          if (std::string_view("\n.{,=AH").find(before) == std::string_view::npos) {
            state = Bare;  // not where a string can start: toml++ reads on as a bare value
            break;
          }
          const bool triple = text.compare(i, 3, std::string(3, char(c))) == 0;
          state = c == '"' ? (triple ? MultiBasic : Basic) : (triple ? MultiLiteral : Literal);
          i += triple ? 2 : 0;
          nonAscii = false, openedAt = before;
        } else if (c == '[') {
          before = std::string_view("=,A").find(before) != std::string_view::npos ? 'A' : 'H';
        } else if (std::string_view("\n]}=,.{").find(char(c)) == std::string_view::npos &&
                   std::string_view("=,A").find(before) != std::string_view::npos) {
          state = Bare;  // a value that is not a string, an array or an inline table
        } else {
          before = char(c);
        }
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
        // a quoted key (not a value: opened after '=' or an array's '[') is followed by '=' or '.', in a table
        // header by ']' too: toml++ reads keys asking about whitespace
        size_t j = i + 1;
        while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
        const char next = j < text.size() ? text[j] : '\n';
        const bool key = openedAt != '=' && openedAt != 'A' &&
                         (next == '=' || next == '.' || (next == ']' && (openedAt == 'H' || openedAt == '.')));
        if (nonAscii && key) fail("a non-ASCII character in a key; use an ASCII name");
        break;
      }
    }
  }
}

toml::table parseTomlText(const std::string& text, const std::string& file) {
  checkTomlText(text, file);
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    throw InputError(trf("%s:%d: %s", file.c_str(), int(e.source().begin.line), std::string(e.description()).c_str()));
  }
}

}  // namespace cglab
