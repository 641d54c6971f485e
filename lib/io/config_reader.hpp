#pragma once
#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace activesurf {

// The range of every number a configuration may hold (docs/yaml-reference.md, Ranges): the
// scenario's units keep cells of size ~1, where products of lengths, tensions and viscosities
// stay far from overflow; positive physical values (require_positive) are also at least the
// smallest, below which volumes and time scales underflow.
inline constexpr double kLargestSetting = 1e12;
inline constexpr double kSmallestPositiveSetting = 1e-12;

// One-line, user-facing configuration error; the message names the file and the key.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
};

// A validated view of one YAML mapping. Every key must be read (require/get/section)
// before finish(); finish() rejects any key that was not, with a suggestion for typos.
// Values are type-checked: a string where a number is expected is an error, not a zero.
class ConfigSection {
 public:
  ConfigSection(YAML::Node node, std::string path, std::string file);

  template <typename T>
  T require(const std::string& key);
  template <typename T>
  T get(const std::string& key, const T& fallback);
  // Whether an optional key is given; the key counts as known for "did you mean" hints.
  bool has(const std::string& key) const {
    asked_.insert(key);
    return static_cast<bool>(node_[key]);
  }
  ConfigSection section(const std::string& key);
  // A required list of mappings; element k is addressed as key[k] in messages.
  std::vector<ConfigSection> list(const std::string& key);

  // require<double> that also rejects values <= 0 (and NaN) and below kSmallestPositiveSetting.
  double require_positive(const std::string& key);
  void finish() const;

  const YAML::Node& node() const { return node_; }
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  template <typename T>
  T convert(const std::string& key, const YAML::Node& value) const;

  YAML::Node node_;
  std::string path_, file_;
  std::set<std::string> read_;
  mutable std::set<std::string> asked_;  // by has(): known names, for hints only
};

// Parses `file`; throws ConfigError naming the file and line on malformed YAML, and if the
// document is not a mapping. Each override "key.path=value" (list items by index, e.g.
// cells.0.tension=2) replaces or adds that value (and any section on its path) before
// validation, so an override with a misspelt key is reported as an unknown key like any other.
ConfigSection load_config(const std::string& file, const std::vector<std::string>& overrides = {});

// The fully resolved document (after overrides) as YAML text, for run metadata.
std::string resolved_yaml(const ConfigSection& root);

// The closest of `candidates` to `word` by edit distance, or "" when none is close.
std::string closest_match(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace activesurf
