#pragma once
#include <functional>
#include <string>
#include <vector>

#include "assembly/cell_factory.hpp"
#include "io/config_reader.hpp"

namespace activesurf {

// Energy terms of a program's own, by the name a scenario gives them (docs/extending.md):
//   terms:                       # every cell; or under a cell, for that cell only
//     - {type: external_pressure, pressure: 0.1}
// A program registers each type before it reads a scenario. The parser reads the term's own
// keys from its section (require/get, so a misspelt key is refused like any other; `type`
// is already read) and returns how to build the term for a cell's quadrature table.
using TermParser = std::function<ExtraTerm::Maker(ConfigSection& parameters)>;

// Throws std::invalid_argument when the name is empty or already registered.
void register_term(const std::string& type, TermParser parser);
std::vector<std::string> registered_terms();

// The terms listed under `key` of `section` (none when the key is absent); an unknown type is a
// ConfigError naming the key and the registered types.
std::vector<ExtraTerm> read_terms(ConfigSection& section, const std::string& key);

}  // namespace activesurf
