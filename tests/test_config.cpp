// ConfigDocument / ConfigSection: typed accessors, errors that name file, line and dotted key,
// unknown-key rejection (also inside arrays of tables) and --set overrides.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/config.hpp"
#include "core/error.hpp"

namespace spreadsim {
namespace {

// Runs `body` and returns the ConfigError it throws (fails the test if it throws none).
template <typename F>
ConfigError config_error_of(F&& body) {
  try {
    body();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ConfigError";
  return ConfigError("", 0, "", "no error");
}

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(Config, NumbersIntegersBooleansStringsAndFallbacks) {
  auto doc = ConfigDocument::from_string(
      "[material]\n"
      "restitution = 0.4\n"
      "density_kg_m3 = 4430\n"  // an integer is a fine number
      "tension_cutoff = false\n"
      "rolling_model = \"viscous\"\n"
      "count = 7\n",
      "example.toml");
  const ConfigSection m = doc.root().section("material");
  EXPECT_DOUBLE_EQ(m.number("restitution", 0.0), 0.4);
  EXPECT_DOUBLE_EQ(m.required_number("density_kg_m3"), 4430.0);
  EXPECT_FALSE(m.boolean("tension_cutoff", true));
  EXPECT_EQ(m.string("rolling_model", "coulomb"), "viscous");
  EXPECT_EQ(m.integer("count", 0, 0, 100), 7);
  // Absent keys give the fallback, or nothing.
  EXPECT_DOUBLE_EQ(m.number("friction", 0.8), 0.8);
  EXPECT_FALSE(m.optional_number("friction").has_value());
  EXPECT_EQ(m.integer("missing", -3, -10, 10), -3);
  EXPECT_TRUE(m.has("restitution"));
  EXPECT_FALSE(m.has("friction"));
  EXPECT_EQ(m.full_key("restitution"), "material.restitution");
  // An absent section reads as empty.
  const ConfigSection absent = doc.root().section("output");
  EXPECT_FALSE(absent.has("x"));
  EXPECT_DOUBLE_EQ(absent.number("x", 2.5), 2.5);
  EXPECT_NO_THROW(doc.reject_unknown_keys());
}

TEST(Config, WrongTypeNamesFileLineAndDottedKey) {
  auto doc = ConfigDocument::from_string(
      "[material]\n"
      "density_kg_m3 = 4430.0\n"
      "restitution = \"high\"\n",
      "example.toml");
  const ConfigSection m = doc.root().section("material");
  const ConfigError e = config_error_of([&] { m.number("restitution", 0.4); });
  EXPECT_EQ(e.file(), "example.toml");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "material.restitution");
  const std::string what = e.what();
  EXPECT_TRUE(mentions(what, "example.toml:3")) << what;
  EXPECT_TRUE(mentions(what, "material.restitution")) << what;
  EXPECT_TRUE(mentions(what, "a string")) << what;
}

TEST(Config, OtherWrongTypesAreErrors) {
  auto doc = ConfigDocument::from_string(
      "[s]\n"
      "real = 1.5\n"
      "flag = 1\n"
      "name = 3\n"
      "sub = 2\n",
      "types.toml");
  const ConfigSection s = doc.root().section("s");
  EXPECT_EQ(config_error_of([&] { s.integer("real", 0, 0, 10); }).key(), "s.real");
  EXPECT_EQ(config_error_of([&] { s.boolean("flag", false); }).key(), "s.flag");
  EXPECT_EQ(config_error_of([&] { s.string("name", ""); }).key(), "s.name");
  EXPECT_EQ(config_error_of([&] { s.section("sub"); }).key(), "s.sub");
  const ConfigError missing = config_error_of([&] { s.required_number("absent"); });
  EXPECT_EQ(missing.key(), "s.absent");
  EXPECT_TRUE(mentions(missing.what(), "types.toml")) << missing.what();
}

TEST(Config, FromFileNamesThePathAndKnowsItsFolder) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spreadsim-test-config-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto file = dir / "scenario.toml";
  {
    std::ofstream out(file);
    out << "# comment\n[domain]\nmin_m = [0, 0]\n";
  }
  auto doc = ConfigDocument::from_file(file);
  EXPECT_EQ(doc.base_dir(), std::filesystem::absolute(dir));
  const ConfigError e = config_error_of([&] { doc.root().section("domain").vec3("min_m", {}); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(mentions(e.what(), file.string() + ":3")) << e.what();
  EXPECT_TRUE(mentions(e.what(), "domain.min_m")) << e.what();
  // Invalid TOML is a ConfigError at the offending line.
  {
    std::ofstream out(file);
    out << "[domain]\nmin_m = [0, 0, \n\n";
  }
  EXPECT_TRUE(
      mentions(config_error_of([&] { ConfigDocument::from_file(file); }).what(), file.string()));
  EXPECT_THROW(ConfigDocument::from_file(dir / "no-such.toml"), Error);
  std::filesystem::remove_all(dir);
}

TEST(Config, ExtendsReadsTheBaseAndReplacesItsValuesTableByTable) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spreadsim-test-extends-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "base" / "parts");
  const auto write = [](const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file) << text;
  };
  write(dir / "base" / "setup.toml",
        "[a]\nx = 1\ny = 2\n[b]\nz = 3\n[c]\nf = \"parts/tool.stl\"\n");
  write(dir / "base" / "parts" / "tool.stl", "solid t\nendsolid t\n");
  write(dir / "case.toml", "extends = \"base/setup.toml\"\n[a]\ny = 20\nw = 4\n");
  auto doc = ConfigDocument::from_file(dir / "case.toml");
  const ConfigSection a = doc.root().section("a");
  EXPECT_EQ(a.number("x", 0), 1.0);   // kept from the base
  EXPECT_EQ(a.number("y", 0), 20.0);  // replaced
  EXPECT_EQ(a.number("w", 0), 4.0);   // added
  EXPECT_EQ(doc.root().section("b").number("z", 0), 3.0);
  // A path in the base is relative to the base's folder.
  EXPECT_EQ(doc.root().section("c").existing_file("f"), dir / "base" / "parts" / "tool.stl");
  doc.reject_unknown_keys();
  // Errors name the file each value came from.
  const ConfigError e = config_error_of([&] { doc.root().section("b").boolean("z", false); });
  EXPECT_TRUE(mentions(e.what(), (dir / "base" / "setup.toml").string() + ":5")) << e.what();
  write(dir / "loop.toml", "extends = \"loop.toml\"\n");
  EXPECT_TRUE(mentions(
      config_error_of([&] { ConfigDocument::from_file(dir / "loop.toml"); }).what(), "extends"));
  write(dir / "missing.toml", "extends = \"nowhere.toml\"\n");
  EXPECT_TRUE(
      mentions(config_error_of([&] { ConfigDocument::from_file(dir / "missing.toml"); }).what(),
               "nowhere.toml"));
  write(dir / "folder.toml", "extends = \"base\"\n");
  EXPECT_TRUE(
      mentions(config_error_of([&] { ConfigDocument::from_file(dir / "folder.toml"); }).what(),
               "is a folder; name the base scenario's .toml file"));
  std::filesystem::remove_all(dir);
}

TEST(Config, Vec3AndBool3) {
  auto doc = ConfigDocument::from_string(
      "[domain]\n"
      "min_m = [0, 0, 0]\n"  // integers are numbers here too
      "max_m = [1e-3, 2.0e-3, 0.5e-3]\n"
      "short = [1.0, 2.0]\n"
      "long = [1.0, 2.0, 3.0, 4.0]\n"
      "words = [\"a\", \"b\", \"c\"]\n"
      "periodic = [true, false, true]\n"
      "bad_periodic = [true, false]\n",
      "v.toml");
  const ConfigSection d = doc.root().section("domain");
  EXPECT_EQ(d.required_vec3("min_m"), (Vec3{0.0, 0.0, 0.0}));
  EXPECT_EQ(d.vec3("max_m", {}), (Vec3{1e-3, 2e-3, 0.5e-3}));
  EXPECT_EQ(d.vec3("absent", {1, 2, 3}), (Vec3{1, 2, 3}));
  const auto periodic = d.bool3("periodic", {false, false, false});
  EXPECT_TRUE(periodic[0]);
  EXPECT_FALSE(periodic[1]);
  EXPECT_TRUE(periodic[2]);

  const ConfigError shorter = config_error_of([&] { d.vec3("short", {}); });
  EXPECT_EQ(shorter.key(), "domain.short");
  EXPECT_EQ(shorter.line(), 4);
  EXPECT_TRUE(mentions(shorter.what(), "three numbers")) << shorter.what();
  EXPECT_EQ(config_error_of([&] { d.vec3("long", {}); }).line(), 5);
  EXPECT_EQ(config_error_of([&] { d.vec3("words", {}); }).key(), "domain.words");
  EXPECT_EQ(config_error_of([&] { d.bool3("bad_periodic", {}); }).key(), "domain.bad_periodic");
  EXPECT_EQ(config_error_of([&] { d.required_vec3("absent"); }).key(), "domain.absent");
}

TEST(Config, ChoiceListsTheAllowedValues) {
  auto doc = ConfigDocument::from_string("[material]\nrolling_model = \"sticky\"\nok = \"none\"\n",
                                         "c.toml");
  const ConfigSection m = doc.root().section("material");
  const std::vector<std::string> allowed{"coulomb", "viscous", "none"};
  EXPECT_EQ(m.choice("ok", "coulomb", allowed), "none");
  EXPECT_EQ(m.choice("absent", "coulomb", allowed), "coulomb");
  const ConfigError e = config_error_of([&] { m.choice("rolling_model", "coulomb", allowed); });
  EXPECT_EQ(e.key(), "material.rolling_model");
  EXPECT_EQ(e.line(), 2);
  const std::string what = e.what();
  EXPECT_TRUE(mentions(what, "sticky")) << what;
  for (const auto& value : allowed) EXPECT_TRUE(mentions(what, "\"" + value + "\"")) << what;
}

TEST(Config, UnknownKeysAreRejectedWithKeyAndLine) {
  auto doc = ConfigDocument::from_string(
      "[material]\n"
      "restitution = 0.4\n"
      "\n"
      "restitutoin = 0.5\n",
      "u.toml");
  doc.root().section("material").number("restitution", 0.0);
  const ConfigError e = config_error_of([&] { doc.reject_unknown_keys(); });
  EXPECT_EQ(e.key(), "material.restitutoin");
  EXPECT_EQ(e.line(), 4);
  EXPECT_TRUE(mentions(e.what(), "u.toml:4")) << e.what();
  EXPECT_TRUE(mentions(e.what(), "unknown key")) << e.what();
}

TEST(Config, UnreadSectionKeysAreUnknownToo) {
  auto doc = ConfigDocument::from_string("[materail]\nrestitution = 0.4\n", "u.toml");
  doc.root().section("material").number("restitution", 0.0);
  EXPECT_EQ(config_error_of([&] { doc.reject_unknown_keys(); }).key(), "materail.restitution");
}

TEST(Config, TableArraysAndUnknownKeysInside) {
  auto doc = ConfigDocument::from_string(
      "[[walls]]\n"
      "point_m = [0, 0, 0]\n"
      "friction = 0.3\n"
      "\n"
      "[[walls]]\n"
      "point_m = [0, 0, 1e-3]\n"
      "frictoin = 0.5\n",
      "w.toml");
  const auto walls = doc.root().table_array("walls");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_EQ(walls[0].full_key("friction"), "walls[0].friction");
  EXPECT_DOUBLE_EQ(walls[0].number("friction", 0.8), 0.3);
  EXPECT_EQ(walls[1].vec3("point_m", {}), (Vec3{0, 0, 1e-3}));
  EXPECT_DOUBLE_EQ(walls[1].number("friction", 0.8), 0.8);  // the misspelt key is not read
  walls[0].vec3("point_m", {});
  const ConfigError e = config_error_of([&] { doc.reject_unknown_keys(); });
  EXPECT_EQ(e.key(), "walls[1].frictoin");
  EXPECT_EQ(e.line(), 7);
  EXPECT_TRUE(mentions(e.what(), "walls[1].frictoin")) << e.what();

  // An error inside an element names the element.
  auto bad = ConfigDocument::from_string("[[walls]]\nfriction = \"x\"\n", "w.toml");
  const ConfigError typed =
      config_error_of([&] { bad.root().table_array("walls")[0].number("friction", 0.0); });
  EXPECT_EQ(typed.key(), "walls[0].friction");
  EXPECT_EQ(typed.line(), 2);
  // A plain value where an array of tables is expected.
  auto plain = ConfigDocument::from_string("walls = 3\n", "w.toml");
  EXPECT_EQ(config_error_of([&] { plain.root().table_array("walls"); }).key(), "walls");
}

TEST(Config, UnknownKeyInsideFirstWallElement) {
  auto doc = ConfigDocument::from_string("[[walls]]\nfrictoin = 0.5\n", "w.toml");
  doc.root().table_array("walls");
  const ConfigError e = config_error_of([&] { doc.reject_unknown_keys(); });
  EXPECT_EQ(e.key(), "walls[0].frictoin");
  EXPECT_EQ(e.line(), 2);
}

TEST(Config, OverridesNumbersWordsArraysAndNewTables) {
  auto doc = ConfigDocument::from_string(
      "[material]\n"
      "restitution = 0.4\n"
      "rolling_model = \"coulomb\"\n"
      "[domain]\n"
      "min_m = [1, 1, 1]\n",
      "o.toml");
  doc.apply_override("material.restitution=0.6");
  doc.apply_override("a.b=1e-3");  // tables created on the way
  doc.apply_override("material.rolling_model=viscous");
  doc.apply_override("material.label=\"quoted\"");
  doc.apply_override("domain.min_m=[0,0,0]");
  doc.apply_override("domain.periodic=[true,false,true]");
  doc.apply_override("material.tension_cutoff=false");
  const ConfigSection root = doc.root();
  const ConfigSection m = root.section("material");
  EXPECT_DOUBLE_EQ(m.number("restitution", 0.0), 0.6);
  EXPECT_DOUBLE_EQ(root.section("a").required_number("b"), 1e-3);
  EXPECT_EQ(m.choice("rolling_model", "coulomb", {"coulomb", "viscous", "none"}), "viscous");
  EXPECT_EQ(m.string("label", ""), "quoted");
  EXPECT_FALSE(m.boolean("tension_cutoff", true));
  const ConfigSection d = root.section("domain");
  EXPECT_EQ(d.required_vec3("min_m"), (Vec3{0, 0, 0}));
  const auto periodic = d.bool3("periodic", {});
  EXPECT_TRUE(periodic[0] && !periodic[1] && periodic[2]);
  EXPECT_NO_THROW(doc.reject_unknown_keys());
}

TEST(Config, OverrideOfAnArrayElementTable) {
  auto doc = ConfigDocument::from_string("[[walls]]\nfriction = 0.3\n[[walls]]\nfriction = 0.4\n",
                                         "o.toml");
  doc.apply_override("walls.1.friction=0.9");
  const auto walls = doc.root().table_array("walls");
  ASSERT_EQ(walls.size(), 2u);
  EXPECT_DOUBLE_EQ(walls[0].number("friction", 0.0), 0.3);
  EXPECT_DOUBLE_EQ(walls[1].number("friction", 0.0), 0.9);
  EXPECT_THROW(doc.apply_override("walls.5.friction=0.9"), ConfigError);
}

TEST(Config, OverrideErrorsNameSet) {
  auto doc = ConfigDocument::from_string("[material]\nrestitution = 0.4\n", "o.toml");
  for (const std::string bad : {"material.restitution", "=0.5", "material.restitution.x=1"}) {
    const ConfigError e = config_error_of([&] { doc.apply_override(bad); });
    EXPECT_TRUE(mentions(e.what(), "--set")) << e.what();
    EXPECT_TRUE(mentions(e.file(), bad)) << e.file();
  }
  // A failed override leaves the value alone.
  EXPECT_DOUBLE_EQ(doc.root().section("material").number("restitution", 0.0), 0.4);
}

// An override of the wrong type (or an unknown overridden key) should blame the --set option,
// not the file. toml::node's copy constructor drops the source region, and apply_override copies
// the parsed value into the document, so today the error names the scenario file with no line.
TEST(Config, WrongTypeFromOverrideNamesSet) {
  auto doc = ConfigDocument::from_string("[material]\nrestitution = 0.4\n", "o.toml");
  doc.apply_override("material.restitution=high");
  const ConfigError e =
      config_error_of([&] { doc.root().section("material").number("restitution", 0.4); });
  EXPECT_EQ(e.key(), "material.restitution");
  EXPECT_TRUE(mentions(e.what(), "--set")) << e.what();

  auto doc2 = ConfigDocument::from_string("[material]\nrestitution = 0.4\n", "o.toml");
  doc2.apply_override("material.restitutoin=0.5");
  doc2.root().section("material").number("restitution", 0.4);
  const ConfigError unknown = config_error_of([&] { doc2.reject_unknown_keys(); });
  EXPECT_EQ(unknown.key(), "material.restitutoin");
  EXPECT_TRUE(mentions(unknown.what(), "--set")) << unknown.what();
}

TEST(Config, OverriddenKeyOfWrongTypeIsStillAnError) {
  auto doc = ConfigDocument::from_string("[material]\nrestitution = 0.4\n", "o.toml");
  doc.apply_override("material.restitution=high");
  const ConfigError e =
      config_error_of([&] { doc.root().section("material").number("restitution", 0.4); });
  EXPECT_EQ(e.key(), "material.restitution");
  EXPECT_TRUE(mentions(e.what(), "material.restitution")) << e.what();
}

TEST(Config, UnknownOverriddenKeyIsRejected) {
  auto doc = ConfigDocument::from_string("[material]\nrestitution = 0.4\n", "o.toml");
  doc.apply_override("material.restitutoin=0.5");
  doc.root().section("material").number("restitution", 0.4);
  const ConfigError e = config_error_of([&] { doc.reject_unknown_keys(); });
  EXPECT_EQ(e.key(), "material.restitutoin");
  EXPECT_TRUE(mentions(e.what(), "material.restitutoin")) << e.what();
}

}  // namespace
}  // namespace spreadsim
