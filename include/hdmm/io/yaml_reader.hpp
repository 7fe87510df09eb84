#pragma once
// Typed access to a YAML mapping that reports bad input as one-line ConfigErrors naming the
// file, line and column, the key path, the value found and what was expected (with the unit
// that the key's name ends in, see unitOf).
//
// Loading rejects, before any section is read: YAML syntax errors, an empty file, a root that
// is not a mapping, more than one document, a key written twice in any mapping, a file of more
// than its byte limit (kMaxFileBytes for a config), and more than maxNodes(limit) nodes or
// kMaxDepth levels once every alias is expanded (checked on the parser's events, before any walk: a
// "billion laughs" is refused at once, naming the alias and its anchor). Every later walk is
// thereby bounded too.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "hdmm/io/config_error.hpp"
#include "hdmm/support/cancellation.hpp"

namespace hdmm::io {

class YamlReader {
 public:
  // Nodes of a config with every alias expanded (an alias counts its anchor's nodes again),
  // and levels of nested mappings and sequences: far above any machine (the reference config
  // has about 900 nodes and 7 levels), low enough that loading takes milliseconds.
  static constexpr std::size_t kMaxNodes = 100000;
  static constexpr int kMaxDepth = 64;
  // Bytes of a config file (the reference config, with its comments, has 15 KiB).
  static constexpr std::size_t kMaxFileBytes = 64 * 1024;
  // The node bound of a file of at most `max_bytes`: kMaxNodes per kMaxFileBytes (the same
  // density as a config), so a larger file (a catalogue) is not refused for its size in nodes.
  static constexpr std::size_t maxNodes(std::size_t max_bytes) {
    return kMaxNodes * (max_bytes > kMaxFileBytes ? max_bytes / kMaxFileBytes : 1);
  }

  YamlReader(YAML::Node node, std::string file, std::string path);

  // Load a whole file; a missing file, a YAML syntax error, an empty file, several documents,
  // a duplicate key, a file of more than `max_bytes` or one past maxNodes(max_bytes) or
  // kMaxDepth becomes a ConfigError. `check` is called every few thousand nodes (and may throw
  // to cancel).
  static YamlReader fromFile(const std::string& file, const CancellationCheck& check = {},
                             std::size_t max_bytes = kMaxFileBytes);
  // The bytes fromFile parses: at most max_bytes + 1 of them (one past the limit is enough to
  // refuse); ConfigError if the file cannot be opened or read.
  static std::string readFile(const std::string& file, std::size_t max_bytes = kMaxFileBytes);
  static YamlReader fromString(const std::string& text, const std::string& name,
                               const CancellationCheck& check = {},
                               std::size_t max_bytes = kMaxFileBytes);

  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  bool has(const std::string& key) const;

  // Child mapping or sequence element, with the key path extended.
  YamlReader child(const std::string& key) const;
  std::optional<YamlReader> optionalChild(const std::string& key) const;
  std::vector<YamlReader> sequence(const std::string& key) const;  // key must be a sequence
  std::vector<YamlReader> elements() const;                        // this node is a sequence

  // Numbers: a plain (unquoted) YAML scalar that is a finite number; a quoted string is rejected.
  // With a fallback the key may be left out, but not written with an empty value.
  double number(const std::string& key) const;  // finite number, required
  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key) const;
  double positive(const std::string& key, double fallback) const;
  double nonNegative(const std::string& key) const;
  double nonNegative(const std::string& key, double fallback) const;
  std::string text(const std::string& key) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::string choice(const std::string& key, std::initializer_list<const char*> allowed,
                     const std::string& fallback) const;
  bool flag(const std::string& key, bool fallback) const;
  Eigen::Vector3d vector3(const std::string& key) const;
  Eigen::Vector3d vector3(const std::string& key, const Eigen::Vector3d& fallback) const;
  Eigen::Vector2d interval(const std::string& key) const;  // [lower, upper], lower < upper
  Eigen::Matrix3d matrix3(const std::string& key) const;   // three rows of three numbers

  // Rejects keys that are not in `known`, suggesting the nearest known key (or listing them).
  void expectKeys(std::initializer_list<const char*> known) const;
  // The same for a mapping keyed by names (of actuators, ...): `what` names the expected kind.
  void expectNames(const std::vector<std::string>& known, const std::string& what) const;

  // The unit of a value under `key` here, from the key's name (mass_kg: "kg", gravity_m_s2:
  // "m/s^2", ...), else from the enclosing key (payload_grid_kg.from: "kg"); "" if none.
  std::string unitOf(const std::string& key) const;
  // " <unit>" for `key`, or "" when it has none: appended to an expected value.
  std::string unitSuffix(const std::string& key) const;

  // The nearest of `known` to `name` (edit distance, case-insensitive, or a prefix), or "".
  static std::string nearest(const std::string& name, const std::vector<std::string>& known);
  // A YAML value as shown in messages: 'text' (escaped, shortened), "a sequence of 3", ...
  static std::string render(const YAML::Node& n);

  // "<file>:<line>:<col>: <path.key>: got <value>, expected <expected>"
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;
  [[noreturn]] void failHere(const std::string& got, const std::string& expected) const;
  // "<file>: got <got>, expected <expected>": a problem with a file or folder as a whole.
  [[noreturn]] static void failFile(const std::string& file, const std::string& got,
                                    const std::string& expected);

 private:
  YAML::Node required(const std::string& key) const;
  void rejectEmpty(const std::string& key, const std::string& expected) const;
  std::string where(const YAML::Node& n) const;
  std::string keyPath(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace hdmm::io
