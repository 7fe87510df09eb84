#pragma once
// Bad input is reported by one exception type, raised while loading and building.
// what() is one line: "<file>:<line>:<col>: <key.path>: got <value>, expected <what>".
#include <memory>
#include <stdexcept>
#include <string>

namespace hdmm {

// The pieces of a ConfigError's message, as the message shows them (escaped and shortened),
// for callers that present them apart (the Python package's ConfigError attributes). A piece
// the message does not hold is empty, or 0 for the line and column (1-based).
struct ConfigErrorParts {
  std::string file{};
  int line = 0, column = 0;
  std::string key{}, value{}, expected{};
};

class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
  ConfigError(const std::string& message, ConfigErrorParts parts)
      : std::runtime_error(message),
        parts_(std::make_shared<const ConfigErrorParts>(std::move(parts))) {}
  // Shared, so that copying the exception never throws.
  const ConfigErrorParts& parts() const noexcept { return parts_ ? *parts_ : kNone; }

 private:
  static inline const ConfigErrorParts kNone{};
  std::shared_ptr<const ConfigErrorParts> parts_;
};

// Text from the input as a message shows it: control characters and bytes that are not UTF-8
// escaped, at most 60 characters ("..." where cut), so a message stays one short line whatever
// the input holds (defined with the YAML reader, src/io/yaml_reader.cpp).
std::string shownInMessage(const std::string& text);

// A number as a message shows it: 10 significant digits, as the config would give it.
std::string shownInMessage(double value);

}  // namespace hdmm
