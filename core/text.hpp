#pragma once
// Text helpers the file readers share (case files, CSV trajectories, profile tables).
#include <string_view>
#include <vector>

namespace gnomon::text {

// s without leading and trailing blanks; '\r' counts as one, so files written on Windows
// read the same.
inline std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

// The comma-separated fields of one line, each trimmed; an empty line is one empty field.
// No quoting: the tables read this way hold numbers and plain names only.
inline std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace gnomon::text
