// TOML text checked before toml++ sees it. Debian's toml++ 3.3.0 classifies non-ASCII code points as
// whitespace with a table that reaches __builtin_unreachable for U+00A1..U+0499, U+2BD6..U+2FFF and
// U+FBF6..U+FEFE wherever it asks "is this whitespace?": outside strings, in keys, after a backslash in a
// """ string (found by the figures_toml and assignment_toml fuzz targets: undefined behaviour on bad
// input). TOML allows non-ASCII only inside strings and comments, so everything else is refused here,
// with the line; the places inside strings where toml++ asks (a key, an escape) are refused too.
#pragma once

#include <string>

#include <toml++/toml.h>

namespace cglab {

// Throws InputError "file:LINE: ..." for a non-ASCII byte outside a string or comment, in a quoted key,
// or right after a backslash (or a line-ending backslash) in a basic string. A leading UTF-8 BOM is fine.
void checkTomlText(const std::string& text, const std::string& file);

// checkTomlText, then toml++: the document, or InputError "file:LINE: what toml++ says".
toml::table parseTomlText(const std::string& text, const std::string& file);

}  // namespace cglab
