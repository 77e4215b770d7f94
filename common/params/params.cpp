#include "common/params/params.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "common/i18n/text.h"
#include "common/params/numbers.h"

namespace cglab {

namespace {


std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

ParamDecl ParamDecl::real(std::string name, double def, double min, double max, std::string unit,
                          std::string doc) {
  ParamDecl d;
  d.name = std::move(name), d.type = ParamType::Float, d.def = {def, 0, 0};
  d.min = min, d.max = max, d.unit = std::move(unit), d.doc = std::move(doc);
  return d;
}

ParamDecl ParamDecl::integer(std::string name, int def, int min, int max, std::string unit, std::string doc) {
  ParamDecl d = real(std::move(name), def, min, max, std::move(unit), std::move(doc));
  d.type = ParamType::Int;
  return d;
}

ParamDecl ParamDecl::flag(std::string name, bool def, std::string doc) {
  ParamDecl d = real(std::move(name), def, 0, 1, "", std::move(doc));
  d.type = ParamType::Bool;
  return d;
}

ParamDecl ParamDecl::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string doc) {
  ParamDecl d;
  d.name = std::move(name), d.type = ParamType::Enum, d.doc = std::move(doc);
  for (size_t k = 0; k < choices.size(); ++k)
    if (choices[k] == def) d.def = {double(k), 0, 0};
  d.min = 0, d.max = double(choices.size()) - 1;
  d.choices = std::move(choices);
  d.uniform = false, d.compiled = true;  // a choice picks code: compiled in (docs/architecture.md, "Speed")
  return d;
}

ParamDecl ParamDecl::vec3(std::string name, std::array<double, 3> def, double min, double max, std::string unit,
                          std::string doc) {
  ParamDecl d = real(std::move(name), 0, min, max, std::move(unit), std::move(doc));
  d.type = ParamType::Vec3, d.def = def;
  return d;
}

ParamDecl ParamDecl::file(std::string name, ParamType type, std::string defaultAsset, std::string doc) {
  ParamDecl d;
  d.name = std::move(name), d.type = type, d.defText = std::move(defaultAsset), d.doc = std::move(doc);
  d.uniform = false;  // a texture or mesh is bound by the step, not uploaded as a value
  return d;
}

ParamDecl& ParamDecl::compiledIn() {
  if (type != ParamType::Enum && type != ParamType::Int && type != ParamType::Bool)
    throw std::logic_error("parameter " + name + ": only a choice, integer or flag can be compiled in");
  uniform = false, compiled = true;
  return *this;
}

std::string ParamDecl::typeName() const {
  switch (type) {
    case ParamType::Float: return "float";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Enum: return "enum";
    case ParamType::Vec3: return "vec3";
    case ParamType::Image: return "image";
    case ParamType::Mesh: return "mesh";
  }
  return "?";
}

std::string ParamDecl::rangeText() const {
  if (type == ParamType::Enum) {
    std::string s = tr("one of ");
    for (size_t k = 0; k < choices.size(); ++k) s += (k ? "|" : "") + choices[k];
    return s;
  }
  if (type == ParamType::Bool) return "true|false";
  if (isText())
    return tr("an asset name or a file path") + (type == ParamType::Mesh ? " (.obj, .gltf, .glb)" : "") +
           (allowNone ? tr(", or empty for none") : "");
  std::string r = "[" + shortestText(min) + ", " + shortestText(max) + "]";
  return type == ParamType::Vec3 ? tr("x,y,z each in ") + r : r;
}

std::string ParamDecl::format(const std::array<double, 3>& v) const {
  switch (type) {
    case ParamType::Bool: return v[0] != 0 ? "true" : "false";
    case ParamType::Enum: return choices.at(size_t(v[0]));
    case ParamType::Int: return std::to_string(long(v[0]));
    case ParamType::Vec3: return shortestText(v[0]) + "," + shortestText(v[1]) + "," + shortestText(v[2]);
    case ParamType::Float: case ParamType::Image: case ParamType::Mesh: break;
  }
  return shortestText(v[0]);
}

namespace {
CapabilityCheck g_capabilityCheck = nullptr;
}  // namespace

CapabilityCheck setCapabilityCheck(CapabilityCheck check) { return std::exchange(g_capabilityCheck, check); }

std::string unavailableChoice(const ParamDecl& d, size_t k) {
  if (!g_capabilityCheck || k >= d.choices.size()) return "";
  for (const auto& [choice, capability] : d.needs)
    if (choice == d.choices[k])
      if (std::string why = g_capabilityCheck(capability); !why.empty()) return why;
  return "";
}

std::array<double, 3> ParamDecl::parse(const std::string& raw, bool nearest, bool* clamped) const {
  if (clamped) *clamped = false;
  const std::string text = trim(raw);
  auto fail = [&](const std::string& why) -> InputError {
    return InputError(trf("parameter '%s': %s '%s'; give %s %s", name.c_str(), tr(why).c_str(), raw.c_str(),
                          typeName().c_str(), rangeText().c_str()) + (unit.empty() ? "" : " (" + unit + ")"));
  };
  if (type == ParamType::Enum) {
    for (size_t k = 0; k < choices.size(); ++k) {
      if (choices[k] != text) continue;
      if (const std::string why = unavailableChoice(*this, k); !why.empty())
        throw InputError(trf("parameter '%s': %s cannot be drawn here: %s; choose %s", name.c_str(),
                             text.c_str(), why.c_str(), rangeText().c_str()));
      return {double(k), 0, 0};
    }
    throw fail("unknown choice");
  }
  if (type == ParamType::Bool) {
    if (text == "true" || text == "1" || text == "on") return {1, 0, 0};
    if (text == "false" || text == "0" || text == "off") return {0, 0, 0};
    throw fail("not a boolean");
  }
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    size_t comma = text.find(',', start);
    parts.push_back(trim(text.substr(start, comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  const size_t n = type == ParamType::Vec3 ? 3 : 1;
  if (parts.size() != n) throw fail(n == 3 ? "needs three comma-separated numbers, got" : "not a number:");
  std::array<double, 3> v{};
  for (size_t k = 0; k < n; ++k) {
    const std::string& p = parts[k];
    const std::optional<double> x = parseNumber(p);
    if (!x) throw fail("not a number:");
    v[k] = *x;
    if (!std::isfinite(v[k])) throw fail("not a finite number:");
    if (type == ParamType::Int && v[k] != std::floor(v[k])) throw fail("not an integer:");
    if (v[k] < min || v[k] > max) {
      if (!nearest) throw fail("out of range:");
      v[k] = std::clamp(v[k], min, max);
      if (clamped) *clamped = true;
    }
  }
  return v;
}

nlohmann::json ParamDecl::json() const {
  nlohmann::json j;
  j["name"] = name;
  j["type"] = typeName();
  switch (type) {
    case ParamType::Enum: j["default"] = choices.at(size_t(def[0])), j["choices"] = choices; break;
    case ParamType::Bool: j["default"] = def[0] != 0; break;
    case ParamType::Vec3: j["default"] = def; break;
    case ParamType::Int: j["default"] = long(def[0]); break;
    case ParamType::Float: j["default"] = def[0]; break;
    case ParamType::Image: case ParamType::Mesh: j["default"] = defText; break;
  }
  j["min"] = min;
  j["max"] = max;
  j["unit"] = unit;
  j["doc"] = doc;
  return j;
}

ParamSet::ParamSet(std::vector<ParamDecl> decls) : decls_(std::move(decls)) {
  for (size_t k = 0; k < decls_.size(); ++k) {
    if (!index_.emplace(decls_[k].name, k).second)
      throw std::logic_error("parameter '" + decls_[k].name + "' declared twice");
    values_.push_back(decls_[k].def);
    strings_.push_back(decls_[k].defText);
  }
}

const ParamDecl& ParamSet::decl(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) {
    std::string known;
    for (const auto& d : decls_) known += (known.empty() ? "" : ", ") + d.name;
    throw InputError(trf("unknown parameter '%s'; this step has: %s", name.c_str(), known.c_str()));
  }
  return decls_[it->second];
}

const std::array<double, 3>& ParamSet::value(const std::string& name) const {
  return values_[index_.find(decl(name).name)->second];
}

std::array<double, 3>& ParamSet::edit(const std::string& name) {
  ++revision_;
  return values_[index_.find(decl(name).name)->second];
}

const std::string& ParamSet::choice(const std::string& name) const {
  return decl(name).choices.at(size_t(value(name)[0]));
}

void ParamSet::setValue(const std::string& name, const std::array<double, 3>& v) {
  const ParamDecl& d = decl(name);
  edit(name) = d.parse(d.format(v));
}

const std::string& ParamSet::str(const std::string& name) const {
  return strings_[index_.find(decl(name).name)->second];
}

void ParamSet::set(const std::string& name, const std::string& raw) {
  const ParamDecl& d = decl(name);
  if (!d.isText()) {
    edit(name) = d.parse(raw);
    return;
  }
  const std::string text = trim(raw);
  if (text.empty() && !d.allowNone)
    throw InputError(trf("parameter '%s': empty; give %s", name.c_str(), d.rangeText().c_str()));
  ++revision_;
  strings_[index_.find(name)->second] = text;
}

void ParamSet::set(const std::string& assignment) {
  size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(trf("--set '%s': expected name=value, e.g. --set a=0.5", assignment.c_str()));
  const std::string name = trim(assignment.substr(0, eq));
  decl(name);  // unknown names fail before the value is looked at
  set(name, assignment.substr(eq + 1));
}

void ParamSet::reset() {
  for (size_t k = 0; k < decls_.size(); ++k) values_[k] = decls_[k].def, strings_[k] = decls_[k].defText;
  ++revision_;
}

std::string ParamSet::text(const std::string& name) const {
  const ParamDecl& d = decl(name);
  return d.isText() ? str(name) : d.format(value(name));
}

std::map<std::string, std::string> ParamSet::texts() const {
  std::map<std::string, std::string> m;
  for (const auto& d : decls_) m[d.name] = text(d.name);
  return m;
}

nlohmann::json ParamSet::json() const {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& d : decls_) j.push_back(d.json());
  return j;
}

}  // namespace cglab
