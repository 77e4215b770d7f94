#include "common/params/numbers.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace cglab {

std::string shortestTextC(double x) {
  char sci[40], fixed[400];
  if (!std::isfinite(x)) return std::snprintf(sci, sizeof sci, "%g", x), sci;
  // the fewest significant digits that read back as x, in scientific form: d.ddde±XX
  int digits = 1;
  for (; digits < 17; ++digits) {
    std::snprintf(sci, sizeof sci, "%.*e", digits - 1, x);
    if (std::strtod(sci, nullptr) == x) break;
  }
  std::snprintf(sci, sizeof sci, "%.*e", digits - 1, x);
  // the same digits in fixed form: as many decimals as the digits reach below the units
  const int exponent = std::atoi(std::strchr(sci, 'e') + 1);
  std::snprintf(fixed, sizeof fixed, "%.*f", std::max(0, digits - 1 - exponent), x);
  return std::string(fixed).size() <= std::string(sci).size() ? fixed : sci;
}

std::optional<double> parseNumberC(std::string_view text) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  // from_chars's grammar: a '-', then digits, '.', an exponent, or inf / infinity / nan; no space, no hex
  const size_t start = !text.empty() && text[0] == '-' ? 1 : 0;
  if (text.size() <= start || std::isspace(static_cast<unsigned char>(text[start])) || text[start] == '+' ||
      text.find_first_of("xX") != std::string_view::npos)
    return std::nullopt;
  const std::string s(text);
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return d;
}

#if defined(__cpp_lib_to_chars)
std::string shortestText(double x) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
}

std::optional<double> parseNumber(std::string_view text) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  double d = 0;
  const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), d);
  if (text.empty() || err != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return d;
}
#else
std::string shortestText(double x) { return shortestTextC(x); }
std::optional<double> parseNumber(std::string_view text) { return parseNumberC(text); }
#endif

}  // namespace cglab
