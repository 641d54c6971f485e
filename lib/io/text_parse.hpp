#pragma once
#include <string>

namespace activesurf {

// Whole-string, finite parses of command-line and configuration text: "1abc", "1.5" as an
// integer, "1e1" as an integer, "inf" and "nan" are refused (std::stoi and std::stod accept
// a prefix and infinities). Throws std::runtime_error "<what>: expected ..., got '<text>'".
int parse_integer(const std::string& text, const std::string& what);
double parse_number(const std::string& text, const std::string& what);
// A number as messages show it (printf's %g: "1e+12", "0.001", "2.5").
std::string format_number(double v);

}  // namespace activesurf
