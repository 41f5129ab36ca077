#include "common/yaml_reader.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace jointload {
namespace {

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* kSubject =
    "name: s1\n"           // line 1
    "mass_kg: 70\n"        // 2
    "cruciates:\n"         // 3
    "  acl: true\n"        // 4
    "  pcll: false\n"      // 5
    "paramters: p.yaml\n"  // 6
    "list: [1, 2, 3]\n";   // 7

TEST(YamlReader, ReadsValuesWithTheirTypes) {
  const YamlDocument doc = YamlDocument::parse(kSubject, "s.yaml");
  const YamlNode root = doc.root();
  EXPECT_EQ(root.text("name"), "s1");
  EXPECT_EQ(root.positive("mass_kg"), 70.0);
  EXPECT_TRUE(root.child("cruciates").boolean("acl"));
  EXPECT_EQ(root.child("list").vector3(), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(root.number_or("absent", 4.5), 4.5);
  EXPECT_FALSE(root.optional("absent").has_value());
}

TEST(YamlReader, UnknownKeyNamesLineAndClosestKnownKey) {
  const YamlDocument doc = YamlDocument::parse(kSubject, "s.yaml");
  const YamlNode root = doc.root();
  root.text("name");
  root.number("mass_kg");
  root.child("cruciates").boolean("acl");
  root.child("cruciates").has("pcl");
  root.has("parameters");
  root.child("list").numbers();
  // The first unknown key in file order is cruciates.pcll (line 5), close to 'pcl'.
  EXPECT_EQ(message_of([&] { doc.check_unknown_keys(); }),
            "s.yaml:5: 'cruciates.pcll': unknown key (did you mean 'pcl'?)");
}

TEST(YamlReader, UnknownTopLevelKeySuggestsTheSpellingAskedFor) {
  const YamlDocument doc = YamlDocument::parse("name: a\nparamters: p.yaml\n", "s.yaml");
  doc.root().text("name");
  doc.root().has("parameters");
  EXPECT_EQ(message_of([&] { doc.check_unknown_keys(); }),
            "s.yaml:2: 'paramters': unknown key (did you mean 'parameters'?)");
}

TEST(YamlReader, AMissingKeyPointsAtItsMisspelling) {
  const YamlDocument doc = YamlDocument::parse("motion:\n  orientaton: BodyXYZ\n", "m.yaml");
  EXPECT_EQ(message_of([&] { doc.root().child("motion").text("orientation"); }),
            "m.yaml:2: 'motion.orientation': missing (is 'orientaton' a misspelling of it?)");
}

TEST(YamlReader, AllKeysReadPassesTheCheck) {
  const YamlDocument doc = YamlDocument::parse("a: 1\nb: {c: 2}\n", "x.yaml");
  doc.root().number("a");
  doc.root().child("b").number("c");
  EXPECT_NO_THROW(doc.check_unknown_keys());
}

TEST(YamlReader, DuplicateKeyIsRejectedWithBothLines) {
  EXPECT_EQ(message_of([] { YamlDocument::parse("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml:3: 'a': duplicate key (first given on line 1)");
  EXPECT_EQ(message_of([] { YamlDocument::parse("m:\n  x: 1\n  x: 2\n", "d.yaml"); }),
            "d.yaml:3: 'm.x': duplicate key (first given on line 2)");
}

TEST(YamlReader, ErrorsNameFileLineAndPath) {
  const YamlDocument doc =
      YamlDocument::parse("m:\n  k: abc\n  n: .nan\n  s: [1, 2]\n  w: maybe\n", "e.yaml");
  const YamlNode m = doc.root().child("m");
  EXPECT_EQ(message_of([&] { m.number("k"); }), "e.yaml:2: 'm.k': 'abc' is not a finite number");
  EXPECT_EQ(message_of([&] { m.number("n"); }), "e.yaml:3: 'm.n': '.nan' is not a finite number");
  EXPECT_EQ(message_of([&] { m.vector3("s"); }), "e.yaml:4: 'm.s': expected [x, y, z]");
  EXPECT_EQ(message_of([&] { m.child("absent"); }), "e.yaml:2: 'm.absent': missing");
  EXPECT_EQ(message_of([&] {
              m.choice<int>("w", {{"yes", 1}, {"no", 0}, {"mostly", 2}});
            }),
            "e.yaml:5: 'm.w': 'maybe' is not yes, no or mostly");
  EXPECT_EQ(message_of([&] {
              m.choice<int>("w", {{"mayby", 1}, {"no", 0}});
            }),
            "e.yaml:5: 'm.w': 'maybe' is not mayby or no (did you mean 'mayby'?)");
  EXPECT_EQ(message_of([] { YamlDocument::parse("a: [1,\n", "bad.yaml"); }).rfind("bad.yaml:", 0),
            0u);
}

TEST(YamlReader, LayeredReadingMergesMapsAndKeepsEachFilesLines) {
  const YamlDocument base = YamlDocument::parse("a: 1\nb: {c: 2, d: 3}\ne: [1, 2]\n", "base.yaml");
  const YamlDocument user = YamlDocument::parse("\nb:\n  dd: 4\n  c: 5\ne: [7]\n", "user.yaml");
  const YamlNode root = layered(user.root(), base.root());
  EXPECT_EQ(root.number("a"), 1.0);                        // from the base
  EXPECT_EQ(root.child("b").number("c"), 5.0);             // the user's wins
  EXPECT_EQ(root.child("b").number("d"), 3.0);             // merged map keeps the rest
  EXPECT_EQ(root.numbers("e"), std::vector<double>{7.0});  // lists replace
  EXPECT_EQ(message_of([&] {
              root.child("b").child("d").text();
              root.child("e").text();
            }),
            "user.yaml:5: 'e': expected a text value");  // the user's line
  EXPECT_EQ(message_of([&] { root.child("a").vector3(); }),
            "base.yaml:1: 'a': expected a list of numbers");
  EXPECT_EQ(root.child("b").entries().size(), 3u);
  EXPECT_NO_THROW(base.check_unknown_keys());
  const YamlDocument typo = YamlDocument::parse("b:\n  dd: 4\n", "typo.yaml");
  const YamlNode r2 = layered(typo.root(), base.root());
  r2.child("b").number("c");
  r2.child("b").number("d");
  EXPECT_EQ(message_of([&] { typo.check_unknown_keys(); }),
            "typo.yaml:2: 'b.dd': unknown key (did you mean 'd'?)");
}

TEST(YamlReader, ClosestWordNeedsToBeClose) {
  EXPECT_EQ(closest_name("metrik", {"metric", "cohort"}), "metric");
  EXPECT_EQ(closest_name("zzzzzz", {"metric", "cohort"}), "");
}

}  // namespace
}  // namespace jointload
