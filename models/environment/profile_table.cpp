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

ProfileTable read_profile_table(const std::string& path, const std::vector<ColumnSpec>& specs) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw TableError(path + ": no such file");
  if (std::filesystem::file_size(path, ec) > kMaxTableBytes) {
    throw TableError(path + ": too large for a profile table (limit 16 MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TableError(path + ": cannot open for reading");

  ProfileTable t;
  t.path = path;
  t.columns.resize(specs.size());
  std::string line;
  int line_no = 0;
  // Comment lines (#) and blank lines before the header are allowed, so a table can say where
  // its numbers come from.
  for (;;) {
    if (!std::getline(in, line)) throw TableError(path + ": empty file: no header row");
    ++line_no;
    const std::string_view s = trim(line);
    if (!s.empty() && s.front() != '#') break;
  }
  std::vector<int> field_spec;  // header field -> spec index
  std::vector<double> factor;   // header field -> SI factor
  for (const std::string_view name : split_fields(line)) {
    int found = -1;
    double f = 1.0;
    for (std::size_t i = 0; i < specs.size() && found < 0; ++i) {
      for (const auto& [u, uf] : specs[i].units) {
        if (name == specs[i].base + "_" + u) {
          found = static_cast<int>(i);
          f = uf;
        }
      }
    }
    if (found < 0) {
      std::string known;
      for (const auto& s : specs) known += (known.empty() ? "" : "; ") + unit_list(s);
      fail_at(path, line_no, "unknown column \"" + std::string(name) + "\" (known: " + known + ")");
    }
    for (int used : field_spec) {
      if (used == found) {
        fail_at(path, line_no,
                "column " + specs[static_cast<std::size_t>(found)].base + " given twice");
      }
    }
    field_spec.push_back(found);
    factor.push_back(f);
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    bool present = false;
    for (int used : field_spec) present = present || used == static_cast<int>(i);
    if (specs[i].required && !present) {
      fail_at(path, line_no,
              "no " + specs[i].base + " column (one of " + unit_list(specs[i]) + ")");
    }
  }

  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view s = trim(line);
    if (s.empty() || s.front() == '#') continue;
    const auto fields = split_fields(s);
    if (fields.size() != field_spec.size()) {
      fail_at(path, line_no,
              "expected " + std::to_string(field_spec.size()) +
                  " fields (as in the header), found " + std::to_string(fields.size()));
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      std::string_view digits = fields[k];
      if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
      double x = 0.0;
      const auto [end, err] = std::from_chars(digits.data(), digits.data() + digits.size(), x);
      const auto& spec = specs[static_cast<std::size_t>(field_spec[k])];
      if (digits.empty() || err != std::errc() || end != digits.data() + digits.size() ||
          !std::isfinite(x)) {
        fail_at(path, line_no,
                spec.base + ": \"" + std::string(fields[k]) + "\" is not a finite number");
      }
      t.columns[static_cast<std::size_t>(field_spec[k])].push_back(x * factor[k]);
    }
    t.row_lines.push_back(line_no);
    const auto& alt = t.columns[0];
    if (alt.size() >= 2 && !(alt[alt.size() - 1] > alt[alt.size() - 2])) {
      fail_at(path, line_no, "altitude does not increase from the row before");
    }
  }
  if (t.rows() < 2) throw TableError(path + ": a profile needs at least two rows");
  return t;
}

}  // namespace gnomon::environment
