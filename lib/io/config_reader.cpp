#include "io/config_reader.hpp"

#include "io/text_parse.hpp"

#include <yaml-cpp/depthguard.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace activesurf {
namespace {

template <typename T>
const char* type_name() {
  if constexpr (std::is_same_v<T, bool>) return "a boolean";
  else if constexpr (std::is_integral_v<T>) return "an integer";
  else if constexpr (std::is_floating_point_v<T>) return "a number";
  else if constexpr (std::is_same_v<T, std::string>) return "a string";
  else return "a list";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// A mapping key as text; YAML allows lists and mappings as keys ("? [a, b]"), no setting does.
std::string key_name(const YAML::Node& key, const std::string& file, const std::string& path) {
  if (!key.IsScalar())
    throw ConfigError(file + ": " + (path.empty() ? std::string("top level") : path) + ": a key must be a plain name, not " +
                      (key.IsSequence() ? "a list" : key.IsMap() ? "a mapping" : "empty (null, '~')"));
  return key.Scalar();
}

// YAML requires the keys of a mapping to be unique, but yaml-cpp keeps both entries and
// answers lookups with the first: a key given twice (the second value perhaps invalid) would
// silently lose one. Refused, with both lines, anywhere in the document.
void refuse_duplicate_keys(const YAML::Node& node, const std::string& file, const std::string& path) {
  auto where = [&](const std::string& key) { return path.empty() ? key : path + "." + key; };
  if (node.IsMap()) {
    std::map<std::string, int> line_of;
    for (const auto& kv : node) {
      const std::string key = key_name(kv.first, file, path);
      const int line = kv.first.Mark().line + 1;
      if (const auto [it, fresh] = line_of.emplace(key, line); !fresh)
        throw ConfigError(file + ": " + where(key) + ": given twice (lines " + std::to_string(it->second) + " and " +
                          std::to_string(line) + "); keys must be unique");
      refuse_duplicate_keys(kv.second, file, where(key));
    }
  } else if (node.IsSequence()) {
    for (std::size_t k = 0; k < node.size(); ++k)
      refuse_duplicate_keys(node[k], file, path + "[" + std::to_string(k) + "]");
  }
}

// yaml-cpp's reason, except for its nesting limit, which it reports as "bad file".
std::string parser_reason(const YAML::ParserException& e) {
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e))
    return "nested " + std::to_string(deep->depth()) + " levels deep, beyond what the YAML reader accepts";
  return e.msg;
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

ConfigSection::ConfigSection(YAML::Node node, std::string path, std::string file)
    : node_(std::move(node)), path_(std::move(path)), file_(std::move(file)) {}

void ConfigSection::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(file_ + ": " + key_path(key) + ": " + message);
}

template <typename T>
T ConfigSection::convert(const std::string& key, const YAML::Node& value) const {
  constexpr bool is_list = !std::is_arithmetic_v<T> && !std::is_same_v<T, std::string>;
  if (is_list ? !value.IsSequence() : !value.IsScalar())
    fail(key, std::string("expected ") + type_name<T>());
  try {
    const T out = value.as<T>();
    // yaml-cpp reads .inf and .nan as numbers; no setting of ours means them. Nor does any
    // mean a magnitude beyond kLargestSetting: such values only overflow later, in a solver
    // that cannot say which key caused it.
    auto check = [&](double v, const std::string& shown) {
      if (!std::isfinite(v)) fail(key, "expected a finite number, got '" + shown + "'");
      if (std::abs(v) > kLargestSetting)
        fail(key, "'" + shown + "' is beyond the range of any setting (magnitudes up to 1e12; docs/yaml-reference.md)");
    };
    if constexpr (std::is_floating_point_v<T>) {
      check(out, value.Scalar());
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (std::size_t k = 0; k < out.size(); ++k) check(out[k], value[k].Scalar());
    }
    return out;
  } catch (const YAML::Exception&) {
    fail(key, std::string("expected ") + type_name<T>() + ", got '" +
                  (value.IsScalar() ? value.Scalar() : std::string("a structure")) + "'");
  }
}

template <typename T>
T ConfigSection::require(const std::string& key) {
  read_.insert(key);
  const YAML::Node v = node_[key];
  if (!v) {
    // A misspelt key is the usual cause: name it.
    std::vector<std::string> present;
    for (const auto& kv : node_) present.push_back(key_name(kv.first, file_, path_));
    const std::string near = closest_match(key, present);
    fail(key, "required value is missing" + (near.empty() ? std::string() : " (found '" + key_path(near) + "': misspelt?)"));
  }
  return convert<T>(key, v);
}

template <typename T>
T ConfigSection::get(const std::string& key, const T& fallback) {
  read_.insert(key);
  const YAML::Node v = node_[key];
  return v ? convert<T>(key, v) : fallback;
}

ConfigSection ConfigSection::section(const std::string& key) {
  read_.insert(key);
  const YAML::Node v = node_[key];
  if (!v) fail(key, "required section is missing");
  if (!v.IsMap()) fail(key, "expected a mapping of keys to values");
  return ConfigSection(v, key_path(key), file_);
}

std::vector<ConfigSection> ConfigSection::list(const std::string& key) {
  read_.insert(key);
  const YAML::Node v = node_[key];
  if (!v) fail(key, "required list is missing");
  if (!v.IsSequence()) fail(key, "expected a list");
  std::vector<ConfigSection> out;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string item = key + "[" + std::to_string(k) + "]";
    if (!v[k].IsMap()) fail(item, "expected a mapping of keys to values");
    out.emplace_back(v[k], key_path(item), file_);
  }
  return out;
}

double ConfigSection::require_positive(const std::string& key) {
  const double v = require<double>(key);
  if (!(v > 0)) fail(key, "must be positive, got " + format_number(v));
  if (v < kSmallestPositiveSetting)
    fail(key, format_number(v) + " is below the range of positive settings (down to 1e-12; docs/yaml-reference.md)");
  return v;
}

void ConfigSection::finish() const {
  std::vector<std::string> known(read_.begin(), read_.end());
  known.insert(known.end(), asked_.begin(), asked_.end());
  for (const auto& kv : node_) {
    const std::string key = key_name(kv.first, file_, path_);
    if (read_.count(key)) continue;
    const std::string hint = closest_match(key, known);
    fail(key, "unknown key" + (hint.empty() ? std::string() : " (did you mean '" + key_path(hint) + "'?)"));
  }
}

namespace {

void apply_override(YAML::Node root, const std::string& file, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(file + ": --set " + assignment + ": expected key.path=value");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> keys;
  for (std::size_t start = 0;;) {
    const auto dot = path.find('.', start);
    keys.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  YAML::Node node = root;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const bool last = k + 1 == keys.size();
    YAML::Node next;
    if (node.IsSequence()) {
      int index = -1;
      try {
        index = parse_integer(keys[k], "index");
      } catch (const std::exception&) {
      }
      if (index < 0) throw ConfigError(file + ": --set " + path + ": '" + keys[k] + "' must be a list index");
      if (std::size_t(index) >= node.size())
        throw ConfigError(file + ": --set " + path + ": index " + keys[k] + " is beyond the list");
      next = node[index];
    } else {
      if (!node.IsMap())
        throw ConfigError(file + ": --set " + path + ": '" + keys[k - 1] + "' is a value, not a section");
      // A section the scenario lacks is created (e.g. --set perturbation.amplitude=0.001): the
      // validation that follows refuses a misspelt one as an unknown key, like any other.
      if (!last && !node[keys[k]]) node[keys[k]] = YAML::Node(YAML::NodeType::Map);
      next = node[keys[k]];
    }
    if (last) {
      try {
        next = YAML::Load(value);
      } catch (const YAML::ParserException& e) {
        throw ConfigError(file + ": --set " + assignment + ": malformed value: " + parser_reason(e));
      }
    }
    node.reset(next);
  }
}

}  // namespace

std::string resolved_yaml(const ConfigSection& root) {
  YAML::Emitter out;
  out << root.node();
  return out.c_str();
}

ConfigSection load_config(const std::string& file, const std::vector<std::string>& overrides) {
  std::error_code ignored;
  if (std::filesystem::is_directory(file, ignored)) throw ConfigError(file + ": is a directory, not a scenario file");
  std::ifstream in(file);
  if (!in) throw ConfigError(file + ": cannot open file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(file + ": malformed YAML at line " + std::to_string(e.mark.line + 1) +
                      ", column " + std::to_string(e.mark.column + 1) + ": " + parser_reason(e));
  }
  if (!root.IsMap()) throw ConfigError(file + ": expected a mapping of keys to values at the top level");
  refuse_duplicate_keys(root, file, "");
  for (const auto& o : overrides) apply_override(root, file, o);
  return ConfigSection(root, "", file);
}

template int ConfigSection::require<int>(const std::string&);
template double ConfigSection::require<double>(const std::string&);
template bool ConfigSection::require<bool>(const std::string&);
template std::string ConfigSection::require<std::string>(const std::string&);
template std::vector<int> ConfigSection::require<std::vector<int>>(const std::string&);
template std::vector<double> ConfigSection::require<std::vector<double>>(const std::string&);
template int ConfigSection::get<int>(const std::string&, const int&);
template double ConfigSection::get<double>(const std::string&, const double&);
template bool ConfigSection::get<bool>(const std::string&, const bool&);
template std::string ConfigSection::get<std::string>(const std::string&, const std::string&);
template std::vector<int> ConfigSection::get<std::vector<int>>(const std::string&, const std::vector<int>&);
template std::vector<double> ConfigSection::get<std::vector<double>>(const std::string&, const std::vector<double>&);

}  // namespace activesurf
