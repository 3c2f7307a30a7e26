#pragma once
// Comma-separated lists from the command line ("0.4,0.2,0.1", "cvode-bdf,radau5").
#include <string>
#include <vector>

namespace gnomon::harness {

// Positive finite numbers. Throws std::invalid_argument naming `option` for an empty item, a
// non-number, zero or a negative value.
std::vector<double> parse_positive_list(const std::string& option, const std::string& text);

// Non-empty names, in order, duplicates removed. Throws std::invalid_argument for an empty item.
std::vector<std::string> parse_name_list(const std::string& option, const std::string& text);

}  // namespace gnomon::harness
