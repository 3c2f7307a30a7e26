// libFuzzer target for the case-file reader: CaseFile::parse, the schema check every case goes
// through before its sections are read, then every typed accessor a case builder would use,
// driven by the keys the input itself contains. The accessors run whether or not the schema
// accepts the input, so that they stay robust on their own. Building the whole case
// (load_case) is left out: it loads DAVE-ML models and vehicles, which would cut the rate
// tenfold and is covered by fuzz_dml and the CLI tests.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz/fuzz_check.hpp"
#include "scenario/case_file.hpp"
#include "scenario/case_schema.hpp"

namespace {

using gnomon::runner::CaseError;
using gnomon::runner::CaseFile;
using gnomon::runner::Dimension;

const std::string kName = "fuzz.case";

struct Unit {
  std::string_view suffix;
  Dimension dim;
};

// Every unit suffix the reader knows, so keys in the input reach quantity_list's conversions.
constexpr Unit kUnits[] = {
    {"_ft", Dimension::length},
    {"_m", Dimension::length},
    {"_km", Dimension::length},
    {"_nmi", Dimension::length},
    {"_ft_s", Dimension::speed},
    {"_m_s", Dimension::speed},
    {"_kt", Dimension::speed},
    {"_deg", Dimension::angle},
    {"_rad", Dimension::angle},
    {"_deg_s", Dimension::angular_rate},
    {"_rad_s", Dimension::angular_rate},
    {"_s", Dimension::time},
    {"_kg", Dimension::mass},
    {"_slug", Dimension::mass},
    {"_lbm", Dimension::mass},
    {"_ft2", Dimension::area},
    {"_m2", Dimension::area},
    {"_per_s", Dimension::inverse_time},
};

template <class F>
void expect_case_error_or_success(F&& f) {
  try {
    f();
  } catch (const CaseError& e) {
    gnomon::fuzz::check_one_line(e.what(), kName + ":");
  }
}

std::size_t count_tokens(const std::string& value) {
  std::istringstream ss(value);
  std::string tok;
  std::size_t n = 0;
  while (ss >> tok) ++n;
  return n;
}

void exercise(const CaseFile& cf) {
  expect_case_error_or_success([&] { gnomon::runner::check_case_schema(cf); });
  for (const std::string section :
       {"case", "initial", "environment", "vehicle", "solver", "event"}) {
    for (const std::string& name : cf.section_names(section)) {
      if (!cf.has_section(section, name)) gnomon::fuzz::fail("listed section is not found");
      for (const auto* e : cf.entries_in(section, name)) {
        const std::string key = e->key;
        const std::string value = e->value;
        expect_case_error_or_success([&] { cf.text(section, key, name); });
        expect_case_error_or_success([&] { cf.number(section, key, name); });
        expect_case_error_or_success([&] { cf.all(section, key, name); });
        for (const Unit& u : kUnits) {
          if (!key.ends_with(u.suffix) || key.size() == u.suffix.size()) continue;
          const std::string base = key.substr(0, key.size() - u.suffix.size());
          expect_case_error_or_success([&] {
            const auto n = count_tokens(value);
            const auto q = cf.quantity_list(section, base, u.dim, n, name);
            if (!q || q->size() != n) gnomon::fuzz::fail("quantity_list lost values: " + key);
          });
          expect_case_error_or_success([&] { cf.quantity(section, base, u.dim, name); });
        }
      }
      expect_case_error_or_success([&] { cf.required_text(section, "type", name); });
      expect_case_error_or_success(
          [&] { cf.required_quantity(section, "end_time", Dimension::time, name); });
    }
  }
  expect_case_error_or_success([&] { cf.check_all_used(); });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    exercise(CaseFile::parse(text, kName));
  } catch (const CaseError& e) {
    gnomon::fuzz::check_one_line(e.what(), kName + ":");
  }
  return 0;
}
