// The parameter registry: a parameter is declared once (name, type, default, range, unit, meaning) and
// that declaration drives the ImGui widget, `--set name=value`, the uniform of the same name, the PNG
// metadata, `cglab params --json` and the benchmark sweeps.
#pragma once

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace cglab {

// Bad input from a user: the message names the thing and the fix; the CLI turns it into exit status 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Image and Mesh parameters hold text: an asset name from assets/manifest or a file path.
enum class ParamType { Float, Int, Bool, Enum, Vec3, Image, Mesh };

struct ParamDecl {
  std::string name;
  ParamType type = ParamType::Float;
  std::array<double, 3> def{};  // Enum: index of the default choice; Bool: 0/1
  double min = 0, max = 0;      // inclusive range (Vec3: per component)
  std::string unit;
  std::string doc;
  std::vector<std::string> choices;  // Enum only
  std::string defText;               // Image, Mesh: the default asset
  bool logarithmic = false;          // slider spacing (UI only)
  bool uniform = true;               // uploaded as a GLSL uniform of the same name
  bool compiled = false;             // instead a #define of the name in upper case (every choice): one
                                     // program per value, and the code the value rules out is not in it
  bool allowNone = false;            // Image, Mesh: empty text means "none" (the step does without)
  std::string group;                 // "": the step's own; else a shared group the panel folds ("light", "camera")
  // Enum: choices that need a GL capability some tiers lack (common/gl/tier.h): choice, capability
  std::vector<std::pair<std::string, std::string>> needs;

  // Builders, so a declaration reads as one line in a step.
  static ParamDecl real(std::string name, double def, double min, double max, std::string unit, std::string doc);
  static ParamDecl integer(std::string name, int def, int min, int max, std::string unit, std::string doc);
  static ParamDecl flag(std::string name, bool def, std::string doc);
  static ParamDecl choice(std::string name, std::string def, std::vector<std::string> choices, std::string doc);
  static ParamDecl vec3(std::string name, std::array<double, 3> def, double min, double max, std::string unit,
                        std::string doc);
  // An image or mesh input: an asset name or a file path (checked to exist when set; read when used).
  static ParamDecl file(std::string name, ParamType type, std::string defaultAsset, std::string doc);
  ParamDecl& log() { logarithmic = true; return *this; }
  ParamDecl& cpuOnly() { uniform = false, compiled = false; return *this; }
  ParamDecl& compiledIn();  // a choice, integer or flag only: the #define holds its index, value or true/false
  ParamDecl& orNone() { allowNone = true; return *this; }
  ParamDecl& inGroup(std::string g) { group = std::move(g); return *this; }
  ParamDecl& needing(std::string choice, std::string capability) {
    needs.emplace_back(std::move(choice), std::move(capability));
    return *this;
  }

  std::string typeName() const;
  bool isText() const { return type == ParamType::Image || type == ParamType::Mesh; }
  std::string rangeText() const;               // "[-2, 2]" or "one of torus|sphere"
  std::string defaultText() const { return isText() ? defText : format(def); }
  std::string format(const std::array<double, 3>& v) const;  // canonical text, parses back exactly
  // Parses and validates text for this parameter; throws InputError naming parameter, range and value.
  // `nearest`: a number out of range becomes the nearest end of it instead (a value typed in the panel), and
  // `clamped`, where given, says whether one did.
  std::array<double, 3> parse(const std::string& text, bool nearest = false, bool* clamped = nullptr) const;
  nlohmann::json json() const;
};

// Why the GL that draws cannot do `capability` ("" where it can or where that is not known yet): set by the GL
// layer (common/gl/tier.h), so that a choice needing it is refused by --set and shown disabled in the panel,
// with the reason, before any shader fails.
using CapabilityCheck = std::string (*)(const std::string& capability);
CapabilityCheck setCapabilityCheck(CapabilityCheck check);  // returns the one before
// Why choice `k` of `d` cannot be drawn here; "" when it can.
std::string unavailableChoice(const ParamDecl& d, size_t k);

// The values of one step's parameters. Declaration order is kept (it is the panel's order).
class ParamSet {
 public:
  ParamSet() = default;
  explicit ParamSet(std::vector<ParamDecl> decls);

  const std::vector<ParamDecl>& decls() const { return decls_; }
  const ParamDecl& decl(const std::string& name) const;
  bool has(const std::string& name) const { return index_.count(name) != 0; }

  double f(const std::string& name) const { return value(name)[0]; }
  int i(const std::string& name) const { return static_cast<int>(value(name)[0]); }
  bool b(const std::string& name) const { return value(name)[0] != 0; }
  const std::string& choice(const std::string& name) const;
  std::array<double, 3> v3(const std::string& name) const { return value(name); }
  const std::string& str(const std::string& name) const;  // Image and Mesh parameters

  const std::array<double, 3>& value(const std::string& name) const;
  void setValue(const std::string& name, const std::array<double, 3>& v);  // validates range
  // `--set name=value`: throws InputError for an unknown name or a bad value.
  void set(const std::string& assignment);
  void set(const std::string& name, const std::string& text);
  void reset();

  // Every value as canonical text: name -> text (PNG metadata, figure manifests).
  std::map<std::string, std::string> texts() const;
  std::string text(const std::string& name) const;
  nlohmann::json json() const;  // the declarations as `cglab params --json` prints them

  // Incremented on every change: caches (meshes, measurements) compare it.
  unsigned long revision() const { return revision_; }
  // Raw access for UI widgets, which validate through their own ranges; bumps the revision.
  std::array<double, 3>& edit(const std::string& name);

 private:
  std::vector<ParamDecl> decls_;
  std::vector<std::array<double, 3>> values_;
  std::vector<std::string> strings_;  // the text of Image and Mesh parameters
  std::map<std::string, size_t> index_;
  unsigned long revision_ = 0;
};

}  // namespace cglab
