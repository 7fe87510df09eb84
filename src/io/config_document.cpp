#include "hdmm/io/config_document.hpp"

#include <algorithm>
#include <charconv>
#include <utility>

#include "hdmm/support/sha256.hpp"

namespace hdmm::io {
namespace {

// One step of a key path: a mapping key, or a sequence index.
struct KeyPathStep {
  std::string key;
  std::size_t index = 0;
  bool is_index = false;
};

[[noreturn]] void badKeyPath(const std::string& file, const std::string& path) {
  const std::string key = path.empty() ? "(root)" : shownInMessage(path);
  const std::string got = "a malformed key path";
  const std::string expected =
      "keys joined by '.', a sequence element as [index] (e.g. "
      "emla.actuators.lift.screw.lead_m)";
  throw ConfigError(file + ": " + key + ": got " + got + ", expected " + expected,
                    {.file = file, .key = key, .value = got, .expected = expected});
}

// "a.b[2].c" -> a, b, [2], c. Every key is non-empty.
std::vector<KeyPathStep> keyPathSteps(const std::string& file, const std::string& path) {
  std::vector<KeyPathStep> steps;
  if (path.empty()) return steps;
  std::size_t i = 0;
  for (;;) {
    const std::size_t j = std::min(path.find_first_of(".[", i), path.size());
    if (j == i) badKeyPath(file, path);
    steps.push_back({path.substr(i, j - i)});
    i = j;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) badKeyPath(file, path);
      std::size_t index = 0;
      const char* end = path.data() + close;
      const auto [ptr, ec] = std::from_chars(path.data() + i + 1, end, index);
      if (ec != std::errc() || ptr != end) badKeyPath(file, path);
      steps.push_back({"", index, true});
      i = close + 1;
    }
    if (i == path.size()) break;
    if (path[i] != '.' || i + 1 == path.size()) badKeyPath(file, path);
    ++i;
  }
  return steps;
}

YAML::Node yamlOf(const ConfigValue& v) {
  switch (v.kind) {
    case ConfigValue::Kind::Null:
      return YAML::Node(YAML::NodeType::Null);
    case ConfigValue::Kind::Bool:
    case ConfigValue::Kind::Number:
      return YAML::Node(v.scalar);  // a plain scalar, as the number or flag written in a file
    case ConfigValue::Kind::String: {
      YAML::Node n(v.scalar);
      n.SetTag("!");  // as a quoted scalar in a file: text, never a number
      return n;
    }
    case ConfigValue::Kind::Sequence: {
      YAML::Node n(YAML::NodeType::Sequence);
      for (const ConfigValue& item : v.items) n.push_back(yamlOf(item));
      return n;
    }
    case ConfigValue::Kind::Mapping: {
      YAML::Node n(YAML::NodeType::Map);
      for (const auto& [key, item] : v.entries) n[key] = yamlOf(item);
      return n;
    }
  }
  return YAML::Node(YAML::NodeType::Null);
}

// Rebinding goes through Node::reset: assigning a Node to a Node variable would write into the
// node the variable referred to (yaml-cpp's value semantics), i.e. into the document.
std::optional<YAML::Node> nodeAt(const YAML::Node& root, const std::vector<KeyPathStep>& steps) {
  YAML::Node cur = root;
  for (const KeyPathStep& s : steps) {
    const YAML::Node& c = cur;  // const access: a missing key is not inserted
    if (s.is_index) {
      if (!c.IsSequence() || s.index >= c.size()) return std::nullopt;
      const YAML::Node next = c[s.index];
      cur.reset(next);
    } else {
      if (!c.IsMap()) return std::nullopt;
      const YAML::Node next = c[s.key];
      if (!next.IsDefined()) return std::nullopt;
      cur.reset(next);
    }
  }
  return cur;
}

// Puts value at the key path under root, making a mapping for every missing (or empty) key on
// the way; a step that cannot be taken (a key into a scalar, an index past a sequence's end) is
// a ConfigError at that node.
void putAt(const YAML::Node& root, const std::vector<KeyPathStep>& steps, const YAML::Node& value,
           const std::string& file, const std::string& key_path) {
  if (steps.empty()) badKeyPath(file, key_path);
  YAML::Node cur = root;
  std::string path;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const KeyPathStep& s = steps[k];
    const bool last = k + 1 == steps.size();
    const YAML::Node& c = cur;
    if (s.is_index) {
      // Appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "[" + std::string.
      std::string step = "[";
      step += std::to_string(s.index);
      step += ']';
      if (!c.IsSequence())
        YamlReader(cur, file, path)
            .failHere(YamlReader::render(cur),
                      "a sequence (the key path goes on with " + step + ")");
      if (s.index >= c.size())
        YamlReader(cur, file, path)
            .failHere(YamlReader::render(cur), "a sequence of more than " +
                                                   std::to_string(s.index) +
                                                   " (the key path goes on with " + step + ")");
      path += step;
      if (last) {
        cur[s.index] = value;
        return;
      }
      const YAML::Node next = cur[s.index];
      cur.reset(next);
    } else {
      if (!c.IsMap())
        YamlReader(cur, file, path)
            .failHere(YamlReader::render(cur),
                      "a mapping (the key path goes on with '" + shownInMessage(s.key) + "')");
      path = path.empty() ? s.key : path + "." + s.key;
      if (last) {
        cur[s.key] = value;
        return;
      }
      const YAML::Node existing = c[s.key];
      if (!existing.IsDefined() || existing.IsNull()) cur[s.key] = YAML::Node(YAML::NodeType::Map);
      const YAML::Node next = cur[s.key];
      cur.reset(next);
    }
  }
}

}  // namespace

ConfigDocument::ConfigDocument(std::string text, std::string name, std::string base_dir,
                               const StudySections& sections)
    : text_(std::move(text)),
      name_(std::move(name)),
      base_dir_(std::move(base_dir)),
      sections_(sections) {}

ConfigDocument ConfigDocument::fromFile(const std::string& file, const StudySections& sections) {
  ConfigDocument doc(YamlReader::readFile(file), file, "", sections);
  (void)doc.load(sections);
  return doc;
}

ConfigDocument ConfigDocument::fromText(std::string text, std::string name, std::string base_dir,
                                        const StudySections& sections) {
  ConfigDocument doc(std::move(text), std::move(name), std::move(base_dir), sections);
  (void)doc.load(sections);
  return doc;
}

YamlReader ConfigDocument::root(const CancellationCheck& check) const {
  const YamlReader root = YamlReader::fromString(text_, name_, check);
  for (const Change& c : changes_)
    putAt(root.node(), keyPathSteps(name_, c.first), yamlOf(c.second), name_, c.first);
  return root;
}

std::optional<YAML::Node> ConfigDocument::at(const std::string& key_path) const {
  return nodeAt(root().node(), keyPathSteps(name_, key_path));
}

void ConfigDocument::set(const std::string& key_path, ConfigValue value) {
  ConfigDocument next = *this;
  // Setting the same key again replaces the last change instead of adding one.
  if (!next.changes_.empty() && next.changes_.back().first == key_path)
    next.changes_.back().second = std::move(value);
  else
    next.changes_.emplace_back(key_path, std::move(value));
  (void)next.load(sections_);
  *this = std::move(next);
}

StudyInputs ConfigDocument::load(const StudySections& sections,
                                 const CancellationCheck& check) const {
  return loadStudy(root(check), base_dir_, sections, check);
}

std::vector<InputChecksum> ConfigDocument::inputChecksums(const StudyInputs& inputs) const {
  std::vector<InputChecksum> out{{name_, sha256Hex(text_)}};
  for (std::size_t i = 1; i < inputs.input_files.size(); ++i)
    out.push_back({inputs.input_files[i], sha256FileHex(inputs.input_files[i])});
  return out;
}

}  // namespace hdmm::io
