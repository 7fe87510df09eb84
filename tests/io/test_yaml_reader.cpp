// YamlReader on small inline documents: what loading rejects before any section is read
// (empty file, several documents, duplicate keys anywhere), numbers (quoted, non-finite,
// out of range), units taken from key names, suggestions for misspelt keys, and messages
// that stay one line whatever the value holds.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hdmm/io/yaml_reader.hpp"

namespace hdmm {
namespace {

using io::YamlReader;

std::string loadError(const std::string& text) {
  try {
    YamlReader::fromString(text, "t.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

// The message of reading `key` from the root of `text` with `read`.
template <class Read>
std::string readError(const std::string& text, Read read) {
  try {
    read(YamlReader::fromString(text, "t.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlReader, EmptyAndCommentOnlyFilesAreRejected) {
  const std::string expected = "t.yaml:1:1: (root): got an empty document, expected a YAML mapping";
  EXPECT_EQ(loadError(""), expected);
  EXPECT_EQ(loadError("# nothing\n\n"), expected);
  EXPECT_EQ(loadError("---\n"), expected);
}

// yaml-cpp 0.7's LoadAll never returns on a lone ',' (a fuzzer finding): the reader parses at
// most two documents and answers at once.
TEST(YamlReader, InputsThatHangLoadAllAreAnsweredAtOnce) {
  const std::string expected = "t.yaml:1:1: (root): got an empty document, expected a YAML mapping";
  EXPECT_EQ(loadError(","), expected);
  EXPECT_EQ(loadError(", \x10"), expected);
}

TEST(YamlReader, RootMustBeAMapping) {
  EXPECT_EQ(loadError("just text\n"),
            "t.yaml:1:1: (root): got 'just text', expected a YAML mapping");
  EXPECT_EQ(loadError("- a\n- b\n"),
            "t.yaml:1:1: (root): got a sequence of 2, expected a YAML mapping");
}

// A second document would be ignored by YAML::Load: rejected at its first line (line 3 here).
TEST(YamlReader, SecondDocumentIsRejected) {
  EXPECT_EQ(loadError("a: 1\n---\nb: 2\n"),
            "t.yaml:3:1: (root): got YAML document 2, expected one document per file (a second "
            "'---' starts a new one)");
  // A trailing document marker with nothing after it is harmless.
  EXPECT_EQ(loadError("a: 1\n---\n"), "no error");
}

// Duplicate keys anywhere: inside a mapping in a sequence in a mapping (line 4, column 5).
TEST(YamlReader, DuplicateKeyAnywhereIsRejected) {
  EXPECT_EQ(loadError("top:\n  list:\n    - {x: 1}\n    - y: 1\n      y: 2\n"),
            "t.yaml:5:7: top.list[1].y: got duplicate key 'y' (first at line 4), expected each "
            "key once");
  EXPECT_EQ(loadError("a: 1\nb: 2\na: 3\n"),
            "t.yaml:3:1: a: got duplicate key 'a' (first at line 1), expected each key once");
}

TEST(YamlReader, NumbersArePlainFiniteScalars) {
  const auto mass = [](const YamlReader& r) { r.number("mass_kg"); };
  EXPECT_EQ(readError("mass_kg: \"5\"\n", mass),
            "t.yaml:1:10: mass_kg: got \"5\", expected a number in kg, written without quotes");
  EXPECT_EQ(readError("mass_kg: '5'\n", mass),
            "t.yaml:1:10: mass_kg: got \"5\", expected a number in kg, written without quotes");
  EXPECT_EQ(readError("mass_kg: 1e400\n", mass),
            "t.yaml:1:10: mass_kg: got '1e400', expected a finite number in kg");
  EXPECT_EQ(readError("mass_kg: -.inf\n", mass),
            "t.yaml:1:10: mass_kg: got '-.inf', expected a finite number in kg");
  EXPECT_EQ(readError("mass_kg: 5 kg\n", mass),
            "t.yaml:1:10: mass_kg: got '5 kg', expected a number in kg");
  EXPECT_EQ(readError("mass_kg: 5\n", mass), "no error");
  EXPECT_EQ(readError("mass_kg: !!float 5\n", mass), "no error");
}

// An optional key written without a value is an error (pointing at the key), not the default.
TEST(YamlReader, EmptyOptionalValueIsRejected) {
  const auto turns = [](const YamlReader& r) { r.positive("turns", 4.0); };
  EXPECT_EQ(readError("a: 1\nturns:\n", turns),
            "t.yaml:2:1: turns: got nothing, expected a number > 0 (the key is written without a "
            "value; leave it out for the default)");
  EXPECT_EQ(readError("a: 1\n", turns), "no error");
}

// The unit comes from the key's name, else from the enclosing key's.
TEST(YamlReader, UnitsFromKeyNames) {
  const YamlReader root = YamlReader::fromString(
      "grid_kg: {from: 0}\ninertia_kg_m2: {xx: 1}\nrate_hz: 1\nturns: 1\n", "t.yaml");
  EXPECT_EQ(root.unitOf("mass_kg"), "kg");
  EXPECT_EQ(root.unitOf("gravity_m_s2"), "m/s^2");
  EXPECT_EQ(root.unitOf("stiffness_N_m_rad"), "N m/rad");
  EXPECT_EQ(root.unitOf("viscous_N_m_s_rad"), "N m s/rad");
  EXPECT_EQ(root.unitOf("viscous_N_s_m"), "N s/m");
  EXPECT_EQ(root.unitOf("axial_stiffness_N_m"), "N/m");
  EXPECT_EQ(root.unitOf("eddy_W_s2_rad2"), "W s^2/rad^2");
  EXPECT_EQ(root.unitOf("kp_1_s2"), "1/s^2");
  EXPECT_EQ(root.unitOf("switching_frequency_Hz"), "Hz");
  EXPECT_EQ(root.unitOf("max_speed_rad_s"), "rad/s");
  EXPECT_EQ(root.unitOf("turns"), "");
  EXPECT_EQ(root.unitOf("pole_pairs"), "");
  EXPECT_EQ(root.child("grid_kg").unitOf("from"), "kg");
  EXPECT_EQ(root.child("inertia_kg_m2").unitOf("xx"), "kg m^2");
  EXPECT_EQ(readError("rate_hz: 0\n", [](const YamlReader& r) { r.positive("rate_hz"); }),
            "t.yaml:1:10: rate_hz: got '0', expected a number > 0 Hz");
}

TEST(YamlReader, NearestKnownKey) {
  const std::vector<std::string> inertia = {"xx", "yy", "zz", "xy", "xz", "yz"};
  EXPECT_EQ(YamlReader::nearest("zy", inertia), "yz");  // a transposition, not "zz"
  EXPECT_EQ(YamlReader::nearest("typ", {"name", "type", "joint"}), "type");
  EXPECT_EQ(YamlReader::nearest("Sample_Rate_HZ", {"sample_rate_hz", "mode"}), "sample_rate_hz");
  EXPECT_EQ(YamlReader::nearest("pin_length", {"pin_length_at_zero_stroke_m", "joint"}),
            "pin_length_at_zero_stroke_m");
  EXPECT_EQ(YamlReader::nearest("colour", {"mode", "regeneration"}), "");
  EXPECT_EQ(YamlReader::nearest("a", {"xx", "yy"}), "");
}

TEST(YamlReader, UnknownKeyWithoutANearOneListsTheKnownKeys) {
  const auto keys = [](const YamlReader& r) { r.expectKeys({"mode", "rate_hz"}); };
  EXPECT_EQ(readError("mode: a\ncolour: red\n", keys),
            "t.yaml:2:1: colour: got unknown key 'colour', expected a known key (one of: mode, "
            "rate_hz)");
  EXPECT_EQ(readError("mode: a\nrate_Hz: 1\n", keys),
            "t.yaml:2:1: rate_Hz: got unknown key 'rate_Hz', expected a known key (did you mean "
            "'rate_hz'?)");
}

// Values with line breaks, control characters or bytes that are not UTF-8 stay on one line;
// UTF-8 text is kept; long values are shortened.
TEST(YamlReader, MessagesStayOneLine) {
  const auto mass = [](const YamlReader& r) { r.number("mass_kg"); };
  EXPECT_EQ(readError("mass_kg: |\n  1\n  2\n", mass),
            "t.yaml:1:10: mass_kg: got \"1\\n2\\n\", expected a number in kg");
  EXPECT_EQ(readError("mass_kg: \"a\\tb\\x01\"\n", mass),
            "t.yaml:1:10: mass_kg: got \"a\\tb\\x01\", expected a number in kg");
  EXPECT_EQ(readError("mass_kg: schwer\xc3\xa4\n", mass),
            "t.yaml:1:10: mass_kg: got 'schwer\xc3\xa4', expected a number in kg");
  EXPECT_EQ(readError("mass_kg: a\xff\n", mass),
            "t.yaml:1:10: mass_kg: got 'a\\xff', expected a number in kg");
  const std::string msg = readError("mass_kg: " + std::string(200, 'x') + "\n", mass);
  EXPECT_NE(msg.find("got '" + std::string(57, 'x') + "...'"), std::string::npos) << msg;
  EXPECT_EQ(readError("\"a\\nb\": 1\n", [](const YamlReader& r) { r.expectKeys({"c"}); }),
            "t.yaml:1:1: a\\nb: got unknown key 'a\\nb', expected a known key (one of: c)");
}

TEST(YamlReader, IntervalsNameTheirBoundsAndUnit) {
  const auto limits = [](const YamlReader& r) { r.interval("stroke_limits_m"); };
  EXPECT_EQ(readError("stroke_limits_m: [0.5, 0.1]\n", limits),
            "t.yaml:1:18: stroke_limits_m: got a sequence of 2, expected [lower, upper] with lower "
            "< upper, in m (lower 0.5 is not below upper 0.1)");
  EXPECT_EQ(readError("stroke_limits_m: [0, .nan]\n", limits),
            "t.yaml:1:18: stroke_limits_m: got a sequence of 2, expected [lower, upper] with "
            "finite numbers, in m (upper is '.nan')");
}

}  // namespace
}  // namespace hdmm
