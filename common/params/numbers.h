// Numbers as text, the same wherever CG Lab runs: std::to_chars and std::from_chars where the C++ library has
// them for doubles, else the C library's printf and strtod (Emscripten 3.1.6's libc++ has them for integers
// only: the browser build, docs/architecture.md "Two libraries").
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace cglab {

// The shortest decimal text that reads back as x, fixed or scientific whichever is shorter, fixed on a tie
// (std::to_chars's): "0.25", "100", "1e+06"; "inf", "-inf", "nan".
std::string shortestText(double x);
// The number the whole of `text` writes, after an optional '+': decimal or scientific, as std::from_chars reads
// it ("inf" and "nan" read as themselves, for the caller to refuse); nullopt for anything else and for a number
// beyond double's range.
std::optional<double> parseNumber(std::string_view text);

// The two through the C library, which the functions above use where std's are missing; built everywhere, so
// that the tests compare them with std's (tests/unit/numbers_test.cpp).
std::string shortestTextC(double x);
std::optional<double> parseNumberC(std::string_view text);

}  // namespace cglab
