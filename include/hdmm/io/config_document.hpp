#pragma once
// A study config held as its YAML text and the changes made to it since, by key path, for
// callers that edit configs (the Python package). Every change is validated at once by
// io::loadStudy, the loader of the CLI, so that a bad value gives the CLI's one-line
// ConfigError. The text is parsed again for every load (a few milliseconds): two loads share
// no YAML node, so that loads of copies may run on several threads at once.
//
// Key paths are the ones messages print: keys joined by '.', a sequence element as [index]
// ("emla.actuators.lift.screw.lead_m", "machine.bodies[2].inertials[0].mass_kg"); "" is the root.
// A change below an alias changes its anchor too (in YAML they are one node).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hdmm/io/study_config.hpp"
#include "hdmm/io/study_output.hpp"
#include "hdmm/io/yaml_reader.hpp"

namespace hdmm::io {

// A value put into a config: null, true or false, a number (its text, read by the loader as a
// plain scalar), a string (quoted: never read as a number), a sequence or a mapping.
struct ConfigValue {
  enum class Kind { Null, Bool, Number, String, Sequence, Mapping };
  Kind kind = Kind::Null;
  std::string scalar{};              // Bool: "true" or "false"; Number: its text; String: the text
  std::vector<ConfigValue> items{};  // Sequence
  std::vector<std::pair<std::string, ConfigValue>> entries{};  // Mapping, in order
};

class ConfigDocument {
 public:
  using Change = std::pair<std::string, ConfigValue>;

  // The file's text, validated by loadStudy(file, sections): ConfigError as the CLI's.
  static ConfigDocument fromFile(const std::string& file, const StudySections& sections);
  // A config given as text; `name` stands for its file in messages and summaries; relative file
  // names in it (trajectory.file) are resolved against base_dir (empty: the folder of name).
  static ConfigDocument fromText(std::string text, std::string name, std::string base_dir,
                                 const StudySections& sections);

  const std::string& text() const { return text_; }
  const std::string& name() const { return name_; }
  const std::string& baseDir() const { return base_dir_; }
  const StudySections& sections() const { return sections_; }
  const std::vector<Change>& changes() const { return changes_; }

  // The text parsed (every bound of YamlReader::fromString checked) with the changes applied.
  YamlReader root(const CancellationCheck& check = {}) const;
  // The node at key_path (it keeps its document alive), or nullopt if there is none.
  std::optional<YAML::Node> at(const std::string& key_path) const;
  // Puts value at key_path (a mapping is made for every missing key on the way), then loads
  // the result with sections(): on a ConfigError (the loader's, or one naming a key path that
  // cannot be followed) the document is left unchanged.
  void set(const std::string& key_path, ConfigValue value);
  // io::loadStudy of root(), with the given sections.
  StudyInputs load(const StudySections& sections, const CancellationCheck& check = {}) const;
  // The SHA-256 of the text (under name()), then of every other file `inputs` read.
  std::vector<InputChecksum> inputChecksums(const StudyInputs& inputs) const;

 private:
  ConfigDocument(std::string text, std::string name, std::string base_dir,
                 const StudySections& sections);

  std::string text_, name_, base_dir_;
  StudySections sections_;
  std::vector<Change> changes_;
};

}  // namespace hdmm::io
