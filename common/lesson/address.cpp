#include "common/lesson/address.h"

#include <cstdio>

#include "common/params/params.h"

namespace cglab {

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// %XX to its byte, '+' to a space (a form's encoding, which a pasted link may carry); a stray '%' stays itself
std::string decode(const std::string& text) {
  std::string out;
  for (size_t k = 0; k < text.size(); ++k) {
    const int hi = k + 2 < text.size() ? hexDigit(text[k + 1]) : -1, lo = k + 2 < text.size() ? hexDigit(text[k + 2]) : -1;
    if (text[k] == '%' && hi >= 0 && lo >= 0) out += char(hi * 16 + lo), k += 2;
    else out += text[k] == '+' ? ' ' : text[k];
  }
  return out;
}

std::string encode(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    const bool plain = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                       std::string("._~,/-").find(char(c)) != std::string::npos;
    if (plain) {
      out += char(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

std::string join(const std::string& step, const std::vector<std::pair<std::string, std::string>>& values,
                 const std::string& lang) {
  std::string out = "#" + encode(step), sep = "?";
  for (const auto& [name, value] : values) out += sep + encode(name) + "=" + encode(value), sep = "&";
  if (!lang.empty()) out += sep + "lang=" + encode(lang);
  return out;
}

}  // namespace

Address parseAddress(const std::string& fragment) {
  Address a;
  const std::string text = !fragment.empty() && fragment[0] == '#' ? fragment.substr(1) : fragment;
  const size_t q = text.find('?');
  a.step = decode(text.substr(0, q));
  if (q == std::string::npos) return a;
  for (size_t at = q + 1; at <= text.size();) {
    size_t end = text.find('&', at);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(at, end - at);
    at = end + 1;
    if (item.empty()) continue;
    const size_t eq = item.find('=');
    const std::string name = decode(item.substr(0, eq)), value = eq == std::string::npos ? "" : decode(item.substr(eq + 1));
    if (name == "lang") a.lang = value;
    else a.values.emplace_back(name, value);
  }
  return a;
}

std::string formatAddress(const std::string& step, const ParamSet& p, const std::string& lang) {
  std::vector<std::pair<std::string, std::string>> values;
  for (const ParamDecl& d : p.decls()) values.emplace_back(d.name, p.text(d.name));
  return formatAddress(step, ParamSet(p.decls()), values, lang);
}

std::string formatAddress(const std::string& step, const ParamSet& defaults,
                          const std::vector<std::pair<std::string, std::string>>& values, const std::string& lang) {
  std::vector<std::pair<std::string, std::string>> changed;
  for (const auto& [name, value] : values)
    if (!defaults.has(name) || defaults.text(name) != value) changed.emplace_back(name, value);
  return join(step, changed, lang);
}

}  // namespace cglab
