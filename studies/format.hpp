#pragma once
// Numbers as the harness prints them in tables, CSV and HTML.
#include <string>

namespace gnomon::harness {

// printf-style with one conversion; NaN prints as "-" and infinity as "inf".
std::string fmt(const char* format, double v);
// Shortest text that reads back to the same double; NaN as `nan_text`, infinities as "inf".
std::string exact(double v, const char* nan_text = "");
// Right-aligns s in `width` characters.
std::string pad_left(std::string s, std::size_t width);
std::string pad_right(std::string s, std::size_t width);

}  // namespace gnomon::harness
