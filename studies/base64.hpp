#pragma once
// Base64 (RFC 4648) for embedding PNGs in the HTML report as data: URIs.
#include <string>
#include <string_view>

namespace gnomon::harness {

std::string base64_encode(std::string_view bytes);

// The whole file as a string; empty if it cannot be read.
std::string read_binary_file(const std::string& path);

}  // namespace gnomon::harness
