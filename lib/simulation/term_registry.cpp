#include "simulation/term_registry.hpp"

#include <map>
#include <stdexcept>

namespace activesurf {
namespace {

std::map<std::string, TermParser>& registry() {
  static std::map<std::string, TermParser> parsers;
  return parsers;
}

}  // namespace

void register_term(const std::string& type, TermParser parser) {
  if (type.empty()) throw std::invalid_argument("register_term: a term type needs a name");
  if (!parser) throw std::invalid_argument("register_term: term type '" + type + "' has no parser");
  if (!registry().emplace(type, std::move(parser)).second)
    throw std::invalid_argument("register_term: term type '" + type + "' is already registered");
}

std::vector<std::string> registered_terms() {
  std::vector<std::string> names;
  for (const auto& [name, parser] : registry()) names.push_back(name);
  return names;
}

std::vector<ExtraTerm> read_terms(ConfigSection& section, const std::string& key) {
  std::vector<ExtraTerm> terms;
  if (!section.has(key)) return terms;
  for (ConfigSection& t : section.list(key)) {
    const std::string type = t.require<std::string>("type");
    const auto it = registry().find(type);
    if (it == registry().end()) {
      const std::vector<std::string> known = registered_terms();
      std::string message = "unknown term type '" + type + "'";
      if (known.empty()) {
        message += " (this program registers no terms of its own; docs/extending.md)";
      } else {
        const std::string near = closest_match(type, known);
        message += near.empty() ? "" : " (did you mean '" + near + "'?)";
        message += "; registered:";
        for (const auto& k : known) message += " " + k;
      }
      t.fail("type", message);
    }
    ExtraTerm term{type, it->second(t)};
    if (!term.make) t.fail("type", "the parser of term type '" + type + "' returned no term");
    t.finish();
    terms.push_back(std::move(term));
  }
  return terms;
}

}  // namespace activesurf
