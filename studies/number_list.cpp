#include "studies/number_list.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace gnomon::harness {

namespace {

std::vector<std::string> split(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    if (item.empty()) {
      throw std::invalid_argument("--" + option + ": \"" + text +
                                  "\" has an empty item (expected a comma-separated list)");
    }
    items.push_back(std::move(item));
    if (comma == std::string::npos) return items;
    start = comma + 1;
  }
}

}  // namespace

std::vector<double> parse_positive_list(const std::string& option, const std::string& text) {
  std::vector<double> out;
  for (const auto& item : split(option, text)) {
    double x = 0.0;
    const auto* end = item.data() + item.size();
    const auto r = std::from_chars(item.data(), end, x);
    if (r.ec != std::errc() || r.ptr != end || !std::isfinite(x) || !(x > 0.0)) {
      throw std::invalid_argument("--" + option + ": \"" + item + "\" in \"" + text +
                                  "\" is not a positive number");
    }
    out.push_back(x);
  }
  return out;
}

std::vector<std::string> parse_name_list(const std::string& option, const std::string& text) {
  std::vector<std::string> out;
  for (auto& item : split(option, text)) {
    if (std::find(out.begin(), out.end(), item) == out.end()) out.push_back(std::move(item));
  }
  return out;
}

}  // namespace gnomon::harness
