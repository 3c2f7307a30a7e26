#pragma once
// Case files: INI-style text, one per check case.
//
//   # comment            ; comment
//   [section]            [section name]   (a named section, e.g. [event altitude_step])
//   key = value          values are numbers, words or space-separated lists
//
// Every quantity's key carries its unit (altitude_ft, altitude_m, velocity_ned_ft_s); the
// reader converts to SI. Unknown keys, missing required keys, repeated keys and bad values are
// errors naming the file, the line and the key.
//
// Hand-written rather than Boost.Program_options' config parser because that parser does not
// report line numbers, and every error here must name the line.
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace gnomon::runner {

class CaseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Dimension {
  length,
  speed,
  angle,
  angular_rate,
  time,
  mass,
  area,
  inverse_time,
  acceleration,
  gravitational_parameter,
  none
};

// The unit suffixes a key of a dimension may carry ("ft", "m", ...; "" for none) and each
// one's SI factor, in the order help texts list them.
struct UnitSuffix {
  const char* suffix;
  double si;
};
std::vector<UnitSuffix> unit_suffixes(Dimension d);

struct CaseEntry {
  std::string section;       // "vehicle", or "event" for [event NAME]
  std::string section_name;  // NAME of a named section, else empty
  std::string key;
  std::string value;
  int line = 0;  // 0 for a value set from outside the file (CaseFile::set)
  mutable bool used = false;
  std::string origin;  // where a value set from outside came from ("--set initial.altitude_ft")
};

// A section header: [section] or [section name], with its line (0 for a section an override
// added).
struct CaseSection {
  std::string section;
  std::string name;
  int line = 0;
};

class CaseFile {
 public:
  static CaseFile load(const std::string& path);
  static CaseFile parse(const std::string& text, const std::string& path_for_errors);

  const std::string& path() const { return path_; }
  const std::string& directory() const { return directory_; }

  // Named sections of a kind, in file order ([event a], [event b] -> {"a", "b"}).
  std::vector<std::string> section_names(std::string_view section) const;
  bool has_section(std::string_view section, std::string_view name = {}) const;

  // Plain values. `section_name` selects a named section.
  std::optional<std::string> text(std::string_view section, std::string_view key,
                                  std::string_view section_name = {}) const;
  std::string required_text(std::string_view section, std::string_view key,
                            std::string_view section_name = {}) const;
  std::optional<double> number(std::string_view section, std::string_view key,
                               std::string_view section_name = {}) const;

  // A quantity whose key is `base` + "_" + a unit of `dim` (altitude -> altitude_ft or
  // altitude_m); returned in SI. Giving it in two units is an error.
  std::optional<double> quantity(std::string_view section, std::string_view base, Dimension dim,
                                 std::string_view section_name = {}) const;
  double required_quantity(std::string_view section, std::string_view base, Dimension dim,
                           std::string_view section_name = {}) const;
  // The same for a list of n numbers in one unit ("velocity_ned_ft_s = 0 400 0").
  std::optional<std::vector<double>> quantity_list(std::string_view section, std::string_view base,
                                                   Dimension dim, std::size_t n,
                                                   std::string_view section_name = {}) const;

  // Every entry of a key that may repeat (overrides), in file order.
  std::vector<const CaseEntry*> all(std::string_view section, std::string_view key,
                                    std::string_view section_name = {}) const;

  // Every entry of a (named) section, in file order.
  std::vector<const CaseEntry*> entries_in(std::string_view section,
                                           std::string_view section_name = {}) const;

  // Everything in the file, in file order (overrides last), for checks of the whole file
  // (case_schema.hpp). Reading through these marks nothing used.
  const std::vector<CaseEntry>& entries() const { return entries_; }
  const std::vector<CaseSection>& sections() const { return sections_; }

  // Sets the parameter SECTION.KEY (or event.NAME.KEY; docs/architecture.md, "Parameter
  // names") to `value` as if the file said so: the key, and the same quantity in any other unit
  // (altitude_ft replaces altitude_m), are replaced, so the value is read and checked exactly as
  // one in the file. A section the file lacks is added. `origin` names the setting in errors
  // ("--set initial.altitude_ft"). Throws CaseError for a malformed name or an empty value.
  void set(const std::string& parameter, const std::string& value, const std::string& origin);

  // Throws naming the first entry nobody asked for: an unknown key.
  void check_all_used() const;

  // "FILE:LINE: key: message" for an entry.
  [[noreturn]] void fail(const CaseEntry& e, const std::string& message) const;
  // "FILE:LINE: [section name]: message" for a section header.
  [[noreturn]] void fail(const CaseSection& s, const std::string& message) const;

 private:
  const CaseEntry* find(std::string_view section, std::string_view key,
                        std::string_view section_name) const;
  std::string path_;
  std::string directory_;
  std::vector<CaseEntry> entries_;
  std::vector<CaseSection> sections_;  // in file order
};

// Parses a whole-string number (no trailing junk); nullopt if it is not one or not finite.
std::optional<double> parse_number(std::string_view s);

}  // namespace gnomon::runner
