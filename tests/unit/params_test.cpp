// The parameter registry: parsing, validation and the one-line messages of every bad-input case.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <map>
#include <tuple>

#include "common/lesson/step.h"
#include "common/params/params.h"

using namespace cglab;

namespace {

ParamSet sample() {
  return ParamSet({ParamDecl::real("a", 0.25, -2, 2, "", "height of the bumps"),
                   ParamDecl::real("b", 100, 0, 1e6, "rad/unit", "width").log(),
                   ParamDecl::integer("prec", 48, 3, 1024, "", "resolution"),
                   ParamDecl::flag("wire", false, "wireframe"),
                   ParamDecl::choice("variant", "lecture", {"lecture", "surface_gradient"}, "formula"),
                   ParamDecl::vec3("light_pos", {5, 2, 2}, -50, 50, "units", "light")});
}

// The message of the InputError thrown by f, or "" when none is thrown.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Params, DefaultsAndTypedAccess) {
  ParamSet p = sample();
  EXPECT_DOUBLE_EQ(p.f("a"), 0.25);
  EXPECT_EQ(p.i("prec"), 48);
  EXPECT_FALSE(p.b("wire"));
  EXPECT_EQ(p.choice("variant"), "lecture");
  EXPECT_EQ(p.v3("light_pos"), (std::array<double, 3>{5, 2, 2}));
}

TEST(Params, SetParsesEveryType) {
  ParamSet p = sample();
  p.set("a=-1.5");
  p.set("b=1e4");
  p.set("prec=1024");
  p.set("wire=true");
  p.set("variant=surface_gradient");
  p.set("light_pos=-50, 0.5,50");
  EXPECT_DOUBLE_EQ(p.f("a"), -1.5);
  EXPECT_DOUBLE_EQ(p.f("b"), 1e4);
  EXPECT_EQ(p.i("prec"), 1024);
  EXPECT_TRUE(p.b("wire"));
  EXPECT_EQ(p.choice("variant"), "surface_gradient");
  EXPECT_EQ(p.v3("light_pos"), (std::array<double, 3>{-50, 0.5, 50}));
}

TEST(Params, RangeBoundsAreInclusive) {
  ParamSet p = sample();
  EXPECT_NO_THROW(p.set("a=-2"));
  EXPECT_NO_THROW(p.set("a=2"));
  EXPECT_NO_THROW(p.set("b=0"));
}

TEST(Params, BadValuesNameParameterRangeAndValue) {
  ParamSet p = sample();
  struct Case {
    std::string assignment, mustContain;
  };
  const Case cases[] = {
      {"a=2.0001", "out of range"}, {"a=-3", "out of range"},    {"a=nan", "not a finite"},
      {"a=inf", "not a finite"},    {"a=-inf", "not a finite"},  {"a=abc", "not a number"},
      {"a=", "not a number"},       {"a=0.5x", "not a number"},  {"a=1,2", "not a number"},
      {"prec=2", "out of range"},   {"prec=4.5", "not an integer"}, {"wire=maybe", "not a boolean"},
      {"variant=flat", "unknown choice"}, {"light_pos=1,2", "three"}, {"light_pos=1,2,99", "out of range"},
      {"light_pos=1,nan,2", "not a finite"},
  };
  const std::map<std::string, std::string> range = {{"a", "[-2, 2]"}, {"prec", "[3, 1024]"}, {"wire", "true|false"},
                                                    {"variant", "one of lecture|surface_gradient"},
                                                    {"light_pos", "x,y,z each in [-50, 50]"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.assignment);
    const std::string name = c.assignment.substr(0, c.assignment.find('='));
    const std::string value = c.assignment.substr(c.assignment.find('=') + 1);
    const std::string msg = errorOf([&] { p.set(c.assignment); });
    EXPECT_NE(msg.find("parameter '" + name + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.mustContain), std::string::npos) << msg;
    EXPECT_NE(msg.find("'" + value + "'"), std::string::npos) << msg;  // the value given
    EXPECT_NE(msg.find(range.at(name)), std::string::npos) << msg;  // and the range
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
  // nothing changed
  EXPECT_DOUBLE_EQ(p.f("a"), 0.25);
  EXPECT_EQ(p.i("prec"), 48);
}

TEST(Params, UnknownParameterListsTheKnownOnes) {
  ParamSet p = sample();
  const std::string msg = errorOf([&] { p.set("height=3"); });
  EXPECT_NE(msg.find("unknown parameter 'height'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a, b, prec"), std::string::npos) << msg;
  EXPECT_NE(errorOf([&] { p.set("noequals"); }).find("name=value"), std::string::npos);
  EXPECT_NE(errorOf([&] { p.set("=3"); }).find("name=value"), std::string::npos);
}

TEST(Params, CanonicalTextRoundTripsExactly) {
  ParamSet p = sample();
  p.set("a=0.1");
  p.set("b=12345.678901234567");
  p.set("light_pos=0.3,-1e-7,49.999999999999");
  // the shortest decimal texts that parse back to the same doubles
  const std::map<std::string, std::string> texts = p.texts();
  EXPECT_EQ(texts.at("a"), "0.1");
  EXPECT_EQ(texts.at("b"), "12345.678901234567");
  EXPECT_EQ(texts.at("light_pos"), "0.3,-1e-07,49.999999999999");
  EXPECT_EQ(texts.at("prec"), "48");
  ParamSet q = sample();
  for (const auto& [name, text] : texts) q.set(name, text);
  for (const auto& d : p.decls()) EXPECT_EQ(p.value(d.name), q.value(d.name)) << d.name;
}

TEST(Params, JsonListsEveryDeclarationField) {
  const nlohmann::json j = sample().json();
  ASSERT_EQ(j.size(), 6u);
  for (const auto& e : j)
    for (const char* key : {"name", "type", "default", "min", "max", "unit", "doc"})
      EXPECT_TRUE(e.contains(key)) << e.dump() << " lacks " << key;
  EXPECT_EQ(j[0]["default"], 0.25);
  EXPECT_EQ(j[4]["type"], "enum");
  EXPECT_EQ(j[4]["choices"], (nlohmann::json{"lecture", "surface_gradient"}));
  EXPECT_EQ(j[4]["default"], "lecture");
  EXPECT_EQ(j[2]["default"], 48);
}

TEST(Params, RevisionCountsChanges) {
  ParamSet p = sample();
  const auto r0 = p.revision();
  p.set("a=1");
  EXPECT_GT(p.revision(), r0);
  p.reset();
  EXPECT_DOUBLE_EQ(p.f("a"), 0.25);
}

TEST(Params, DuplicateDeclarationIsAProgrammingError) {
  EXPECT_THROW(ParamSet({ParamDecl::real("a", 0, 0, 1, "", ""), ParamDecl::real("a", 0, 0, 1, "", "")}),
               std::logic_error);
}

// An image or mesh input that allows none takes empty text as "none"; one that does not refuses it.
TEST(Params, EmptyMeansNoneWhereTheParameterAllowsIt) {
  ParamSet p({ParamDecl::file("mesh", ParamType::Mesh, "", "an OBJ instead of the object").orNone(),
              ParamDecl::file("normal_map", ParamType::Image, "stone_normal", "the map")});
  p.set("mesh=quad.obj");
  p.set("mesh=");
  EXPECT_EQ(p.str("mesh"), "");
  p.set("mesh", "  ");
  EXPECT_EQ(p.str("mesh"), "");
  EXPECT_NE(p.decl("mesh").rangeText().find("or empty for none"), std::string::npos);
  EXPECT_THROW(p.set("normal_map="), InputError);
  EXPECT_EQ(p.str("normal_map"), "stone_normal");
  // the real declarations: 10.5's colour map and 10.2's mesh are optional, their normal maps are not
  for (const auto& [step, name, optional] : {std::tuple{"10.5", "color_map", true}, std::tuple{"10.2", "mesh", true},
                                             std::tuple{"10.2", "normal_map", false}, std::tuple{"10.5", "heightmap", false}}) {
    ParamSet q(makeStep(step)->params());
    EXPECT_EQ(q.decl(name).allowNone, optional) << step << " " << name;
  }
}

// A choice that needs what the drawing GL lacks (common/gl/tier.h: tessellation on OpenGL ES 3.0) is refused
// with the reason, the others are taken; the panel shows it disabled with the same reason.
TEST(Params, AChoiceTheGlCannotDrawIsRefusedWithTheReason) {
  const ParamDecl d = ParamDecl::choice("variant", "vertex", {"vertex", "tessellation"}, "").needing("tessellation", "tessellation");
  const CapabilityCheck before = setCapabilityCheck(
      [](const std::string& c) { return c == "tessellation" ? std::string("ES has no tessellation shaders") : std::string(); });
  EXPECT_EQ(d.parse("vertex")[0], 0);
  EXPECT_EQ(unavailableChoice(d, 0), "");
  EXPECT_EQ(unavailableChoice(d, 1), "ES has no tessellation shaders");
  try {
    d.parse("tessellation");
    ADD_FAILURE() << "a choice the GL cannot draw was taken";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tessellation cannot be drawn here: ES has no tessellation shaders"), std::string::npos)
        << e.what();
  }
  setCapabilityCheck(before);
  EXPECT_EQ(d.parse("tessellation")[0], 1) << "where the GL has it, it is taken";
}

// A value typed in the panel: out of range, the nearest end of the range (each component of a vector, an
// integer's end an integer); text that is no value is refused as with --set.
TEST(Params, TypedValuesTakeTheNearestEndOfTheRange) {
  const ParamSet p = sample();
  using V = std::array<double, 3>;
  EXPECT_EQ(p.decl("a").parse("5", true), (V{2, 0, 0}));
  EXPECT_EQ(p.decl("a").parse("-1e9", true), (V{-2, 0, 0}));
  EXPECT_EQ(p.decl("a").parse("0.5", true), (V{0.5, 0, 0}));
  EXPECT_EQ(p.decl("prec").parse("2000", true), (V{1024, 0, 0}));
  EXPECT_EQ(p.decl("light_pos").parse("60, 0, -99", true), (V{50, 0, -50}));
  EXPECT_NE(errorOf([&] { p.decl("a").parse("5"); }).find("out of range"), std::string::npos);
  bool clamped = false;  // and says whether it did
  p.decl("a").parse("5", true, &clamped);
  EXPECT_TRUE(clamped);
  p.decl("a").parse("2", true, &clamped);
  EXPECT_FALSE(clamped);
  p.decl("light_pos").parse("1, 2, -51", true, &clamped);
  EXPECT_TRUE(clamped);
  for (const char* bad : {"abc", "nan", "inf", "", "1,2"})
    EXPECT_NE(errorOf([&] { p.decl("a").parse(bad, true); }), "") << bad;
  EXPECT_NE(errorOf([&] { p.decl("prec").parse("7.5", true); }).find("not an integer"), std::string::npos);
}
