// The strict YAML reader: values, defaults, and the exact wording of its errors.
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tracker/core/strict_yaml.hpp"

namespace tracker {
namespace {

using ::testing::HasSubstr;

enum class Kind { Constant, Random };
const EnumNames<Kind> kKinds{{"constant", Kind::Constant}, {"random", Kind::Random}};

StrictReader readerOf(const std::string& text) {
  return StrictReader(parseYaml(text, "x.yaml"), "x.yaml");
}

// Runs `body` and returns the ConfigError message it throws ("" when it does not throw).
template <class F>
std::string errorOf(F&& body) {
  try {
    body();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(StrictYaml, ReadsTypedValuesAndKeepsDefaultsForAbsentKeys) {
  auto r = readerOf(
      "rate: 7.5\ncount: 3\non: true\nname: smoke\nkind: random\nxy: [1, -2.5]\nseed: "
      "18446744073709551615\n");
  double rate = 0, missing = 42;
  int count = 0;
  bool on = false;
  std::string name;
  Kind kind = Kind::Constant;
  Eigen::Vector2d xy;
  uint64_t seed = 0;
  EXPECT_TRUE(r.read("rate", rate, Range::closed(0, 50), "rad/s"));
  EXPECT_FALSE(r.read("absent", missing, Range::closed(0, 50)));
  EXPECT_TRUE(r.read("count", count, 0, 10));
  EXPECT_TRUE(r.read("on", on));
  EXPECT_TRUE(r.read("name", name));
  EXPECT_TRUE(r.readEnum("kind", kind, kKinds));
  EXPECT_TRUE(r.read("xy", xy, Range::anyFinite(), "m"));
  EXPECT_TRUE(r.read("seed", seed));
  EXPECT_NO_THROW(r.finish());
  EXPECT_EQ(rate, 7.5);
  EXPECT_EQ(missing, 42);
  EXPECT_EQ(count, 3);
  EXPECT_TRUE(on);
  EXPECT_EQ(name, "smoke");
  EXPECT_EQ(kind, Kind::Random);
  EXPECT_EQ(xy, Eigen::Vector2d(1, -2.5));
  EXPECT_EQ(seed, 18446744073709551615ull);
}

TEST(StrictYaml, NumberErrorNamesFileKeyRangeUnitAndValue) {
  auto r = StrictReader(parseYaml("spin: {rate: fast}", "scenarios/x.yaml"), "scenarios/x.yaml",
                        "enemy");
  const std::string msg = errorOf([&] {
    r.readSection("spin", [](StrictReader& s) {
      double rate;
      s.read("rate", rate, Range::closed(0, 50), "rad/s");
    });
  });
  EXPECT_EQ(msg,
            "scenarios/x.yaml: enemy.spin.rate: expected a number in [0, 50] rad/s, got \"fast\"");
}

TEST(StrictYaml, RangeEndsOpenAndClosed) {
  double v;
  EXPECT_THAT(errorOf([&] { readerOf("fps: 0").read("fps", v, Range::openMin(0, 1000), "Hz"); }),
              HasSubstr("fps: expected a number in (0, 1000] Hz, got \"0\""));
  EXPECT_EQ(errorOf([&] { readerOf("fps: 1000").read("fps", v, Range::openMin(0, 1000), "Hz"); }),
            "");
  EXPECT_THAT(errorOf([&] { readerOf("f: 179").read("f", v, Range::open(1, 179)); }),
              HasSubstr("expected a number in (1, 179), got \"179\""));
  EXPECT_THAT(errorOf([&] {
                readerOf("d: -0.5").read("d", v, Range{0, INFINITY, true, false}, "s");
              }),
              HasSubstr("expected a number > 0 s, got \"-0.5\""));
  EXPECT_THAT(errorOf([&] { readerOf("d: .inf").read("d", v, Range::anyFinite()); }),
              HasSubstr("expected a finite number, got \".inf\""));
  EXPECT_THAT(errorOf([&] { readerOf("d: 1e999").read("d", v, Range::anyFinite()); }),
              HasSubstr("got \"1e999\""));
  EXPECT_EQ(errorOf([&] { readerOf("d: +2.5e-1").read("d", v, Range::closed(0, 1)); }), "");
  EXPECT_EQ(v, 0.25);
}

TEST(StrictYaml, IntegerBoolAndStringErrors) {
  int i;
  bool b;
  uint64_t u;
  std::string s;
  EXPECT_THAT(errorOf([&] { readerOf("n: 3.5").read("n", i, 0, 8); }),
              HasSubstr("x.yaml: n: expected an integer in [0, 8], got \"3.5\""));
  EXPECT_THAT(errorOf([&] { readerOf("n: 9").read("n", i, 0, 8); }), HasSubstr("got \"9\""));
  EXPECT_THAT(errorOf([&] { readerOf("seed: -1").read("seed", u); }),
              HasSubstr("seed: expected an integer in [0, 18446744073709551615], got \"-1\""));
  EXPECT_THAT(errorOf([&] { readerOf("on: yes").read("on", b); }),
              HasSubstr("on: expected true or false, got \"yes\""));
  EXPECT_THAT(errorOf([&] { readerOf("name: [a, b]").read("name", s); }),
              HasSubstr("name: expected a string, got a sequence"));
}

TEST(StrictYaml, EnumErrorListsAllowedNames) {
  Kind k;
  EXPECT_EQ(errorOf([&] { readerOf("kind: fast").readEnum("kind", k, kKinds); }),
            "x.yaml: kind: expected one of constant, random, got \"fast\"");
  EXPECT_THAT(errorOf([&] { readerOf("kind: {a: 1}").readEnum("kind", k, kKinds); }),
              HasSubstr("got a mapping"));
}

TEST(StrictYaml, WrongYamlTypes) {
  double v;
  EXPECT_THAT(errorOf([&] { readerOf("rate: {a: 1}").read("rate", v, Range::anyFinite()); }),
              HasSubstr("rate: expected a finite number, got a mapping"));
  EXPECT_THAT(errorOf([&] { readerOf("rate:").read("rate", v, Range::anyFinite()); }),
              HasSubstr("got nothing (null)"));
  EXPECT_THAT(errorOf([&] { readerOf("spin: 5").readSection("spin", [](StrictReader&) {}); }),
              HasSubstr("x.yaml: spin: expected a mapping, got \"5\""));
  EXPECT_THAT(errorOf([] { StrictReader(parseYaml("[1, 2]", "top.yaml"), "top.yaml"); }),
              HasSubstr("top.yaml: expected a mapping at the top level, got a sequence"));
  EXPECT_THAT(errorOf([] { StrictReader(parseYaml("[a]: 1", "k.yaml"), "k.yaml"); }),
              HasSubstr("keys must be plain names"));
}

TEST(StrictYaml, FixedSizeVectorErrorsNameTheElement) {
  std::array<double, 5> d;
  EXPECT_THAT(errorOf([&] { readerOf("dist: [0.1, 0, 0]").read("dist", d, Range::closed(-1, 1)); }),
              HasSubstr("dist: expected a sequence of 5 elements, got 3"));
  EXPECT_THAT(errorOf([&] { readerOf("dist: 0.1").read("dist", d, Range::closed(-1, 1)); }),
              HasSubstr("dist: expected a sequence of 5 elements, got \"0.1\""));
  EXPECT_THAT(
      errorOf([&] { readerOf("dist: [0, 0, x, 0, 0]").read("dist", d, Range::closed(-1, 1)); }),
      HasSubstr("dist[2]: expected a number in [-1, 1], got \"x\""));
}

TEST(StrictYaml, UnknownKeyListsAllowedKeysAndSuggests) {
  auto r = StrictReader(parseYaml("rate: 1\nspinn: 2\n", "s.yaml"), "s.yaml", "enemy");
  double rate, spin;
  r.read("rate", rate, Range::anyFinite());
  r.read("kind", spin, Range::anyFinite());
  r.has("spin");
  EXPECT_EQ(
      errorOf([&] { r.finish(); }),
      "s.yaml: enemy: unknown key \"spinn\" (allowed: rate, kind, spin); did you mean \"spin\"?");
  auto far = readerOf("zzzzzz: 1");
  far.has("rate");
  EXPECT_EQ(errorOf([&] { far.finish(); }), "x.yaml: unknown key \"zzzzzz\" (allowed: rate)");
}

TEST(StrictYaml, NestedSectionRejectsItsOwnUnknownKeys) {
  auto r = readerOf("enemy: {spin: {rate: 3, hold: 1}}");
  const std::string msg = errorOf([&] {
    r.readSection("enemy", [](StrictReader& e) {
      e.readSection("spin", [](StrictReader& s) {
        double rate;
        s.read("rate", rate, Range::anyFinite());
      });
    });
  });
  EXPECT_EQ(msg, "x.yaml: enemy.spin: unknown key \"hold\" (allowed: rate)");
}

TEST(StrictYaml, DuplicateKeysAreErrors) {
  EXPECT_THAT(errorOf([] { readerOf("rate: 1\nrate: 2\n"); }),
              HasSubstr("x.yaml: rate: duplicate key"));
}

TEST(StrictYaml, SyntaxErrorNamesFileLineAndColumn) {
  const std::string msg = errorOf([] { parseYaml("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_THAT(msg, HasSubstr("bad.yaml: YAML syntax error at line"));
  EXPECT_THAT(msg, HasSubstr("column"));
  const std::string msg2 = errorOf([] { parseYaml("a: 1\n  b: 2\n", "indent.yaml"); });
  EXPECT_THAT(msg2, HasSubstr("indent.yaml: YAML syntax error at line 2"));
}

TEST(StrictYaml, MissingFileIsAnError) {
  EXPECT_EQ(errorOf([] { loadYamlFile("/nonexistent/dir/none.yaml"); }),
            "/nonexistent/dir/none.yaml: cannot open file");
}

// A directory opens and reads as no text: it must not pass for an empty config (the
// tracker's --config and the scenario loader both read through here).
TEST(StrictYaml, DirectoryIsAnErrorNotAnEmptyDocument) {
  const auto dir = std::filesystem::temp_directory_path() / "strict_yaml_test_dir.yaml";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(errorOf([&] { loadYamlFile(dir.string()); }),
            dir.string() + ": is a directory, expected a YAML file");
  std::filesystem::remove(dir);
}

TEST(StrictYaml, LoadsFileAndRawCopiesAreIndependent) {
  const auto path = std::filesystem::temp_directory_path() / "strict_yaml_test_raw.yaml";
  std::ofstream(path) << "tracker: {gain: 2}\n";
  auto root = loadYamlFile(path.string());
  StrictReader r(root, path.string());
  YAML::Node copy = r.raw("tracker");
  r.finish();
  copy["gain"] = 5;
  EXPECT_EQ(root["tracker"]["gain"].as<int>(), 2);
  std::filesystem::remove(path);
}

TEST(StrictYaml, CrossKeyFailNamesKeyPath) {
  auto r = StrictReader(parseYaml("{}", "g.yaml"), "g.yaml", "gimbal");
  EXPECT_EQ(errorOf([&] { r.fail("pitch_min", "must be < pitch_max (0.6)"); }),
            "g.yaml: gimbal.pitch_min: must be < pitch_max (0.6)");
}

}  // namespace
}  // namespace tracker
