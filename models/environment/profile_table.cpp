#include "models/environment/profile_table.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string_view>

#include "core/text.hpp"
#include "core/units.hpp"

namespace gnomon::environment {
namespace {

// A profile is a few hundred rows; a file this large is not one.
constexpr std::uintmax_t kMaxTableBytes = std::uintmax_t{16} << 20;

using text::split_fields;
using text::trim;

[[noreturn]] void fail_at(const std::string& path, int line, const std::string& what) {
  throw TableError(path + ":" + std::to_string(line) + ": " + what);
}

std::string unit_list(const ColumnSpec& spec) {
  std::string out;
  for (const auto& [u, f] : spec.units) out += (out.empty() ? "" : ", ") + spec.base + "_" + u;
  return out;
}

}  // namespace

void ProfileTable::fail(std::size_t row, const std::string& problem) const {
  fail_at(path, row_lines.at(row), problem);
}

std::vector<std::pair<std::string, double>> altitude_units() {
  return {{"m", 1.0}, {"km", 1000.0}, {"ft", units::ft}};
}

namespace {

void open_table(const std::string& path, std::ifstream& in) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw TableError(path + ": no such file");
  if (std::filesystem::file_size(path, ec) > kMaxTableBytes) {
    throw TableError(path + ": too large for a profile table (limit 16 MiB)");
  }
  in.open(path, std::ios::binary);
  if (!in) throw TableError(path + ": cannot open for reading");
}

// Comment lines (#) and blank lines before the header are allowed, so a table can say where
// its numbers come from.
void read_header_line(const std::string& path, std::ifstream& in, std::string& line, int& line_no) {
  for (;;) {
    if (!std::getline(in, line)) throw TableError(path + ": empty file: no header row");
    ++line_no;
    const std::string_view s = trim(line);
    if (!s.empty() && s.front() != '#') break;
  }
}

struct HeaderMap {
  std::vector<int> field_spec;  // header field -> spec index
  std::vector<double> factor;   // header field -> SI factor
};

void find_column(std::string_view name, const std::vector<ColumnSpec>& specs, int& found,
                 double& f) {
  for (std::size_t i = 0; i < specs.size() && found < 0; ++i) {
    for (const auto& [u, uf] : specs[i].units) {
      if (name == specs[i].base + "_" + u) {
        found = static_cast<int>(i);
        f = uf;
      }
    }
  }
}

void add_header_field(const std::string& path, int line_no, std::string_view name,
                      const std::vector<ColumnSpec>& specs, HeaderMap& h) {
  int found = -1;
  double f = 1.0;
  find_column(name, specs, found, f);
  if (found < 0) {
    std::string known;
    for (const auto& s : specs) known += (known.empty() ? "" : "; ") + unit_list(s);
    fail_at(path, line_no, "unknown column \"" + std::string(name) + "\" (known: " + known + ")");
  }
  for (int used : h.field_spec) {
    if (used == found) {
      fail_at(path, line_no,
              "column " + specs[static_cast<std::size_t>(found)].base + " given twice");
    }
  }
  h.field_spec.push_back(found);
  h.factor.push_back(f);
}

void check_required_columns(const std::string& path, int line_no,
                            const std::vector<ColumnSpec>& specs, const HeaderMap& h) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    bool present = false;
    for (int used : h.field_spec) present = present || used == static_cast<int>(i);
    if (specs[i].required && !present) {
      fail_at(path, line_no,
              "no " + specs[i].base + " column (one of " + unit_list(specs[i]) + ")");
    }
  }
}

HeaderMap parse_header_row(const std::string& path, int line_no, const std::string& line,
                           const std::vector<ColumnSpec>& specs) {
  HeaderMap h;
  for (const std::string_view name : split_fields(line)) {
    add_header_field(path, line_no, name, specs, h);
  }
  check_required_columns(path, line_no, specs, h);
  return h;
}

double parse_cell(const std::string& path, int line_no, std::string_view field,
                  const ColumnSpec& spec) {
  std::string_view digits = field;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double x = 0.0;
  const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
  if (digits.empty() || err != std::errc() || end != digits.data() + digits.size() ||
      !std::isfinite(x)) {
    fail_at(path, line_no, spec.base + ": \"" + std::string(field) + "\" is not a finite number");
  }
  return x;
}

void parse_data_row(const std::string& path, int line_no, std::string_view s,
                    const std::vector<ColumnSpec>& specs, const HeaderMap& h, ProfileTable& t) {
  const auto fields = split_fields(s);
  if (fields.size() != h.field_spec.size()) {
    fail_at(path, line_no,
            "expected " + std::to_string(h.field_spec.size()) +
                " fields (as in the header), found " + std::to_string(fields.size()));
  }
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const auto& spec = specs[static_cast<std::size_t>(h.field_spec[k])];
    const double x = parse_cell(path, line_no, fields[k], spec);
    t.columns[static_cast<std::size_t>(h.field_spec[k])].push_back(x * h.factor[k]);
  }
  t.row_lines.push_back(line_no);
  const auto& alt = t.columns[0];
  if (alt.size() >= 2 && !(alt[alt.size() - 1] > alt[alt.size() - 2])) {
    fail_at(path, line_no, "altitude does not increase from the row before");
  }
}

}  // namespace

ProfileTable read_profile_table(const std::string& path, const std::vector<ColumnSpec>& specs) {
  std::ifstream in;
  open_table(path, in);

  ProfileTable t;
  t.path = path;
  t.columns.resize(specs.size());
  std::string line;
  int line_no = 0;
  read_header_line(path, in, line, line_no);
  const HeaderMap h = parse_header_row(path, line_no, line, specs);

  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view s = trim(line);
    if (s.empty() || s.front() == '#') continue;
    parse_data_row(path, line_no, s, specs, h, t);
  }
  if (t.rows() < 2) throw TableError(path + ": a profile needs at least two rows");
  return t;
}

}  // namespace gnomon::environment
