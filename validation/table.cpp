#include "validation/table.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <unordered_set>

#include "core/text.hpp"

namespace gnomon::validation {

const std::vector<double>* Table::find(std::string_view name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return &columns[i];
  }
  return nullptr;
}

std::size_t Table::rows() const {
  return columns.empty() ? 0 : columns.front().size();
}

namespace {

// The NESC files are about 1 MiB and 3000 rows. A trajectory file larger than these limits is
// refused before it is read, so a stray file cannot exhaust memory: every value costs at least
// two bytes of text and eight of memory.
constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t{256} << 20;
constexpr std::size_t kMaxCsvRows = 10'000'000;

using text::split_fields;
using text::trim;

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
  throw ValidationError(path + ":" + std::to_string(line) + ": " + what);
}

double parse_number(std::string_view text, const std::string& path, std::size_t line,
                    std::size_t field, const std::string& name) {
  const std::string where = "field " + std::to_string(field + 1) + " (" + name + ")";
  if (text.empty()) fail(path, line, where + " is empty");
  std::string_view digits = text;
  // from_chars rejects a leading '+', which some writers emit before the mantissa.
  if (digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    fail(path, line, where + " is out of double range: '" + std::string(text) + "'");
  }
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    fail(path, line, where + " is not a number: '" + std::string(text) + "'");
  }
  // A NaN or infinity would silently poison the median and the running maximum of the spread.
  if (!std::isfinite(value)) {
    fail(path, line, where + " is not finite: '" + std::string(text) + "'");
  }
  return value;
}

// The table's columns from the header row: a repeated name keeps its first column. Returns,
// per header field, its column index (-1 for a repeat).
std::vector<int> read_header(const std::string& path, const std::vector<std::string>& header,
                             Table& table) {
  std::vector<int> target;
  std::unordered_set<std::string> seen;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i].empty()) fail(path, 1, "header field " + std::to_string(i + 1) + " is empty");
    if (!seen.insert(header[i]).second) {
      target.push_back(-1);
      continue;
    }
    target.push_back(static_cast<int>(table.names.size()));
    table.names.emplace_back(header[i]);
  }
  table.columns.resize(table.names.size());
  return target;
}

}  // namespace

Table read_csv(const std::string& path) {
  // No line to name yet, so these messages have the form "FILE: problem".
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ValidationError(path + ": is a directory");
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxCsvBytes) {
      throw ValidationError(path + ": " + std::to_string(bytes) +
                            " bytes is too large for a trajectory CSV (limit 256 MiB)");
    }
  }
  std::ifstream in(path);
  if (!in) throw ValidationError(path + ": cannot open file for reading");

  Table table;
  table.source = path;
  std::string line;
  std::size_t line_no = 0;
  if (!std::getline(in, line) || trim(line).empty()) fail(path, 1, "empty file: no header row");
  line_no = 1;

  // Copied, because the views into `line` die with the next getline.
  std::vector<std::string> header;
  for (const auto field : split_fields(line)) header.emplace_back(field);
  const std::vector<int> target = read_header(path, header, table);

  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    if (table.rows() == kMaxCsvRows) {
      fail(path, line_no,
           "more than " + std::to_string(kMaxCsvRows) + " data rows, the limit for a trajectory");
    }
    const auto fields = split_fields(line);
    if (fields.size() != header.size()) {
      fail(path, line_no,
           "expected " + std::to_string(header.size()) + " fields (as in the header), found " +
               std::to_string(fields.size()));
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const double v = parse_number(fields[i], path, line_no, i, header[i]);
      if (target[i] >= 0) table.columns[static_cast<std::size_t>(target[i])].push_back(v);
    }
  }
  if (table.rows() == 0) fail(path, line_no + 1, "no data rows after the header");
  return table;
}

}  // namespace gnomon::validation
