// ConfigDocument: a change by key path loads as the same config written with that value; a
// bad change is the loader's ConfigError and leaves the document as it was; ConfigError's
// parts are the pieces of its one-line message.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "hdmm/io/config_document.hpp"
#include "reference_machine.hpp"

namespace hdmm {
namespace {

using io::ConfigDocument;
using io::ConfigValue;

const io::StudySections kStudy{.trajectory = true, .emla = true};
const std::string kLead = "emla.actuators.lift.screw.lead_m";

std::string referenceText() {
  std::ifstream in(test::referenceConfigPath(), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The reference text with the lift's screw lead (the first "lead_m: 0.010" after "lift:" in
// the emla section) written as `lead`.
std::string withLiftLead(const std::string& lead) {
  std::string text = referenceText();
  const std::size_t lift = text.find("\n    lift:", text.find("\nemla:"));
  const std::string old = "lead_m: 0.010";
  const std::size_t at = text.find(old, lift);
  EXPECT_LT(at, text.find("\n    tilt:", lift));
  return text.replace(at, old.size(), "lead_m: " + lead);
}

ConfigValue number(const std::string& text) {
  return ConfigValue{.kind = ConfigValue::Kind::Number, .scalar = text};
}

std::string errorOf(const std::function<void()>& f, ConfigErrorParts* parts = nullptr) {
  try {
    f();
  } catch (const ConfigError& e) {
    if (parts) *parts = e.parts();
    return e.what();
  }
  return "no error";
}

TEST(ConfigDocument, AChangeLoadsAsTheConfigWrittenWithIt) {
  ConfigDocument doc = ConfigDocument::fromFile(test::referenceConfigPath(), kStudy);
  ASSERT_TRUE(doc.at(kLead).has_value());
  EXPECT_EQ(doc.at(kLead)->Scalar(), "0.010");
  doc.set(kLead, number("0.012"));
  ASSERT_EQ(doc.changes().size(), 1u);
  const io::StudyInputs changed = doc.load(kStudy);
  const io::StudyInputs written =
      io::loadStudy(io::YamlReader::fromString(withLiftLead("0.012"), "written.yaml"), "", kStudy);
  ASSERT_EQ(changed.emlas.size(), 3u);
  EXPECT_EQ(changed.emlas[0].name, "lift");
  EXPECT_EQ(changed.emlas[0].screw.lead_m, 0.012);
  EXPECT_EQ(changed.emlas[0].screw.lead_m, written.emlas[0].screw.lead_m);
  EXPECT_EQ(changed.emlas[1].screw.lead_m, 0.010);  // the tilt's is another node
  // Setting the same key again replaces the change.
  doc.set(kLead, number("0.014"));
  EXPECT_EQ(doc.changes().size(), 1u);
  EXPECT_EQ(doc.load(kStudy).emlas[0].screw.lead_m, 0.014);
}

TEST(ConfigDocument, ABadChangeIsTheLoadersErrorWithoutAPositionAndChangesNothing) {
  ConfigDocument doc = ConfigDocument::fromFile(test::referenceConfigPath(), kStudy);
  ConfigErrorParts parts;
  const std::string message = errorOf([&] { doc.set(kLead, number("-0.01")); }, &parts);
  // The loader's message for a file with that lead, but for its position: the value comes
  // from the caller, not from a line of the file.
  const std::string in_file =
      errorOf([&] { ConfigDocument::fromText(withLiftLead("-0.01"), "x.yaml", "", kStudy); });
  const std::string tail =
      ": emla.actuators.lift.screw.lead_m: got '-0.01', expected a number > 0 m";
  EXPECT_EQ(message, test::referenceConfigPath() + tail);
  EXPECT_EQ(in_file.substr(in_file.find(": ")), tail) << in_file;
  EXPECT_EQ(in_file.rfind("x.yaml:185:", 0), 0u) << in_file;
  EXPECT_EQ(parts.file, test::referenceConfigPath());
  EXPECT_EQ(parts.line, 0);
  EXPECT_EQ(parts.key, kLead);
  EXPECT_EQ(parts.value, "'-0.01'");
  EXPECT_EQ(parts.expected, "a number > 0 m");
  EXPECT_TRUE(doc.changes().empty());
  EXPECT_EQ(doc.at(kLead)->Scalar(), "0.010");
}

TEST(ConfigDocument, KeyPathsThroughSequencesAndMissingKeys) {
  ConfigDocument doc = ConfigDocument::fromFile(test::referenceConfigPath(), kStudy);
  ASSERT_TRUE(doc.at("machine.bodies[0].name").has_value());
  EXPECT_EQ(doc.at("machine.bodies[0].name")->Scalar(), "base");
  EXPECT_FALSE(doc.at("machine.bodies[99]").has_value());
  EXPECT_FALSE(doc.at("study.no_such_key").has_value());
  EXPECT_FALSE(doc.at(kLead + ".below").has_value());
  ConfigErrorParts parts;
  errorOf([&] { doc.set("machine.bodies[99].name", ConfigValue{}); }, &parts);
  EXPECT_EQ(parts.key, "machine.bodies");
  EXPECT_GT(parts.line, 0);
  for (const char* path : {"", "a..b", "a.", ".a", "a[x]", "a[1]b", "a[]"}) {
    errorOf([&] { doc.set(path, number("1")); }, &parts);
    EXPECT_EQ(parts.expected.rfind("keys joined by '.'", 0), 0u) << path;
  }
  EXPECT_TRUE(doc.changes().empty());
}

// The parts of the loader's messages, against the message written out by hand.
TEST(ConfigErrorParts, ArePiecesOfTheMessage) {
  ConfigErrorParts parts;
  const std::string message = errorOf(
      [] { io::YamlReader::fromString("a:\n  b_m: -1\n", "t.yaml").child("a").positive("b_m"); },
      &parts);
  EXPECT_EQ(message, "t.yaml:2:8: a.b_m: got '-1', expected a number > 0 m");
  EXPECT_EQ(parts.file, "t.yaml");
  EXPECT_EQ(parts.line, 2);
  EXPECT_EQ(parts.column, 8);
  EXPECT_EQ(parts.key, "a.b_m");
  EXPECT_EQ(parts.value, "'-1'");
  EXPECT_EQ(parts.expected, "a number > 0 m");

  errorOf([] { io::YamlReader::fromString("a: 1\nb: [", "t.yaml"); }, &parts);
  EXPECT_EQ(parts.file, "t.yaml");
  EXPECT_GT(parts.line, 0);
  EXPECT_EQ(parts.key, "");
}

}  // namespace
}  // namespace hdmm
