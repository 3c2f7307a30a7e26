#include "scenario/case_file.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include "core/text.hpp"
#include "core/units.hpp"

namespace gnomon::runner {
namespace {

// Sane limit: a case file is a page of text; anything larger is not one.
constexpr std::size_t kMaxCaseFileBytes = 1 << 20;

using text::trim;

bool valid_identifier(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::vector<UnitSuffix> unit_suffixes(Dimension d) {
  switch (d) {
    case Dimension::length:
      return {{"ft", units::ft}, {"m", 1.0}, {"km", 1000.0}, {"nmi", units::nmi}};
    case Dimension::speed:
      return {{"ft_s", units::ft}, {"m_s", 1.0}, {"kt", units::knot}};
    case Dimension::angle:
      return {{"deg", units::deg}, {"rad", 1.0}};
    case Dimension::angular_rate:
      return {{"deg_s", units::deg}, {"rad_s", 1.0}};
    case Dimension::time:
      return {{"s", 1.0}};
    case Dimension::mass:
      return {{"kg", 1.0}, {"slug", units::slug}, {"lbm", units::lbm}};
    case Dimension::area:
      return {{"ft2", units::ft2}, {"m2", 1.0}};
    case Dimension::inverse_time:
      return {{"per_s", 1.0}};
    case Dimension::acceleration:
      return {{"m_s2", 1.0}, {"ft_s2", units::ft}};
    case Dimension::gravitational_parameter:
      return {{"m3_s2", 1.0}, {"km3_s2", 1e9}, {"ft3_s2", units::ft * units::ft * units::ft}};
    case Dimension::none:
      return {{"", 1.0}};
  }
  return {};
}

std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (s.empty()) return std::nullopt;
  if (s.front() == '+') s.remove_prefix(1);
  double x = 0.0;
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(x)) return std::nullopt;
  return x;
}

CaseFile CaseFile::load(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw CaseError(path + ": no such case file");
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw CaseError(path + ": cannot read: " + ec.message());
  if (size > kMaxCaseFileBytes) {
    throw CaseError(path + ": " + std::to_string(size) +
                    " bytes is too large for a case file (limit 1 MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CaseError(path + ": cannot open for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  CaseFile cf = parse(ss.str(), path);
  cf.directory_ = std::filesystem::path(path).parent_path().string();
  return cf;
}

namespace {

// The line without its comment (from '#' or ';' anywhere) and surrounding blanks.
std::string_view content_of(std::string_view line) {
  const auto hash = line.find_first_of("#;");
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  return trim(line);
}

struct Header {
  std::string kind;
  std::string name;
  std::string inner;  // as written between the brackets, for messages
};

// "[kind]" or "[kind name]"; `err` throws.
template <class Fail>
Header read_header(std::string_view line, const Fail& err) {
  if (line.back() != ']') err("section header without a closing ']'");
  const std::string_view inner = trim(line.substr(1, line.size() - 2));
  const auto space = inner.find_first_of(" \t");
  const std::string_view kind = inner.substr(0, space);
  const std::string_view name =
      space == std::string_view::npos ? std::string_view{} : trim(inner.substr(space));
  if (!valid_identifier(kind) || (!name.empty() && !valid_identifier(name))) {
    err("bad section name \"" + std::string(inner) + "\"");
  }
  return Header{std::string(kind), std::string(name), std::string(inner)};
}

// "key = value" inside a section; `err` throws.
template <class Fail>
std::pair<std::string_view, std::string_view> read_key_value(std::string_view line, bool in_section,
                                                             const Fail& err) {
  const auto eq = line.find('=');
  if (eq == std::string_view::npos) {
    err("expected 'key = value', got \"" + std::string(line) + "\"");
  }
  const std::string_view key = trim(line.substr(0, eq));
  const std::string_view value = trim(line.substr(eq + 1));
  if (!valid_identifier(key)) err("bad key \"" + std::string(key) + "\"");
  if (!in_section) err(std::string(key) + ": key outside any [section]");
  if (value.empty()) err(std::string(key) + ": empty value");
  return {key, value};
}

}  // namespace

CaseFile CaseFile::parse(const std::string& text, const std::string& path) {
  CaseFile cf;
  cf.path_ = path;
  std::string section;
  std::string section_name;
  std::set<std::pair<std::string, std::string>> seen_sections;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::string_view raw(text.data() + pos, end - pos);
    pos = end + 1;
    ++line_no;
    const auto err = [&](const std::string& m) {
      throw CaseError(path + ":" + std::to_string(line_no) + ": " + m);
    };
    if (raw.find('\0') != std::string_view::npos) err("binary data in a case file");
    const std::string_view line = content_of(raw);
    if (line.empty()) continue;
    if (line.front() == '[') {
      Header h = read_header(line, err);
      // A set, not a scan of sections_: a 1 MiB file of 115,000 headers took 16 s.
      if (!seen_sections.emplace(h.kind, h.name).second) {
        err("section [" + h.inner + "] appears twice");
      }
      section = std::move(h.kind);
      section_name = std::move(h.name);
      cf.sections_.push_back(CaseSection{section, section_name, line_no});
      continue;
    }
    // Monte Carlo's sections have a syntax of their own ("A B = RHO") and are read by
    // montecarlo/dispersion.cpp; a single run ignores them.
    if (section == "dispersion" || section == "correlation") continue;
    const auto [key, value] = read_key_value(line, !section.empty(), err);
    cf.entries_.push_back(
        CaseEntry{section, section_name, std::string(key), std::string(value), line_no, false, {}});
  }
  return cf;
}

void CaseFile::fail(const CaseEntry& e, const std::string& message) const {
  if (!e.origin.empty()) throw CaseError(path_ + ": " + e.origin + ": " + message);
  throw CaseError(path_ + ":" + std::to_string(e.line) + ": " + e.key + ": " + message);
}

void CaseFile::fail(const CaseSection& s, const std::string& message) const {
  const std::string header = "[" + s.section + (s.name.empty() ? "" : " " + s.name) + "]";
  if (s.line == 0) throw CaseError(path_ + ": " + header + ": " + message);
  throw CaseError(path_ + ":" + std::to_string(s.line) + ": " + header + ": " + message);
}

namespace {

// The key without its unit suffix, if it has one of any dimension ("altitude_ft" -> "altitude").
std::optional<std::string> quantity_base(const std::string& key) {
  std::size_t best = 0;
  for (auto d = static_cast<int>(Dimension::length); d < static_cast<int>(Dimension::none); ++d) {
    for (const auto& u : unit_suffixes(static_cast<Dimension>(d))) {
      const std::string tail = std::string("_") + u.suffix;
      if (key.size() > tail.size() && key.ends_with(tail)) best = std::max(best, tail.size());
    }
  }
  if (best == 0) return std::nullopt;
  return key.substr(0, key.size() - best);
}

}  // namespace

void CaseFile::set(const std::string& parameter, const std::string& value,
                   const std::string& origin) {
  const auto bad = [&](const std::string& why) {
    throw CaseError(path_ + ": " + origin + ": " + why);
  };
  const auto dot = parameter.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == parameter.size()) {
    bad("\"" + parameter + "\" is not SECTION.KEY (for example initial.altitude_ft)");
  }
  const std::string section = parameter.substr(0, dot);
  std::string name, key = parameter.substr(dot + 1);
  if (section == "event") {
    const auto last = key.rfind('.');
    if (last == std::string::npos || last == 0 || last + 1 == key.size()) {
      bad("\"" + parameter + "\" is not event.NAME.KEY");
    }
    name = key.substr(0, last);
    key = key.substr(last + 1);
  }
  if (!valid_identifier(section) || !valid_identifier(key) ||
      (!name.empty() && !valid_identifier(name))) {
    bad("\"" + parameter + "\" is not a valid parameter name");
  }
  const std::string_view v = trim(value);
  if (v.empty()) bad("empty value");
  const auto base = quantity_base(key);
  std::erase_if(entries_, [&](const CaseEntry& e) {
    if (e.section != section || e.section_name != name) return false;
    return e.key == key || (base && quantity_base(e.key) == base);
  });
  if (!has_section(section, name)) sections_.push_back(CaseSection{section, name, 0});
  entries_.push_back(CaseEntry{section, name, key, std::string(v), 0, false, origin});
}

const CaseEntry* CaseFile::find(std::string_view section, std::string_view key,
                                std::string_view section_name) const {
  const CaseEntry* found = nullptr;
  for (const auto& e : entries_) {
    if (e.section == section && e.section_name == section_name && e.key == key) {
      if (found) fail(e, "given twice (first on line " + std::to_string(found->line) + ")");
      found = &e;
    }
  }
  if (found) found->used = true;
  return found;
}

std::vector<std::string> CaseFile::section_names(std::string_view section) const {
  std::vector<std::string> names;
  for (const auto& s : sections_) {
    if (s.section == section) names.push_back(s.name);
  }
  return names;
}

bool CaseFile::has_section(std::string_view section, std::string_view name) const {
  for (const auto& s : sections_) {
    if (s.section == section && s.name == name) return true;
  }
  return false;
}

std::optional<std::string> CaseFile::text(std::string_view section, std::string_view key,
                                          std::string_view section_name) const {
  const CaseEntry* e = find(section, key, section_name);
  if (!e) return std::nullopt;
  return e->value;
}

std::string CaseFile::required_text(std::string_view section, std::string_view key,
                                    std::string_view section_name) const {
  auto v = text(section, key, section_name);
  if (!v) {
    std::string where = std::string(section);
    if (!section_name.empty()) where += " " + std::string(section_name);
    throw CaseError(path_ + ": [" + where + "]: missing required key " + std::string(key));
  }
  return *v;
}

std::optional<double> CaseFile::number(std::string_view section, std::string_view key,
                                       std::string_view section_name) const {
  const CaseEntry* e = find(section, key, section_name);
  if (!e) return std::nullopt;
  auto x = parse_number(e->value);
  if (!x) fail(*e, "\"" + e->value + "\" is not a finite number");
  return x;
}

std::optional<std::vector<double>> CaseFile::quantity_list(std::string_view section,
                                                           std::string_view base, Dimension dim,
                                                           std::size_t n,
                                                           std::string_view section_name) const {
  const CaseEntry* hit = nullptr;
  double factor = 1.0;
  for (const auto& u : unit_suffixes(dim)) {
    std::string key(base);
    if (*u.suffix) key += std::string("_") + u.suffix;
    if (const CaseEntry* e = find(section, key, section_name)) {
      if (hit) fail(*e, "the same quantity is also given on line " + std::to_string(hit->line));
      hit = e;
      factor = u.si;
    }
  }
  if (!hit) return std::nullopt;
  std::vector<double> out;
  std::istringstream ss(hit->value);
  std::string tok;
  while (ss >> tok) {
    auto x = parse_number(tok);
    if (!x) fail(*hit, "\"" + tok + "\" is not a finite number");
    out.push_back(*x * factor);
  }
  if (out.size() != n) {
    fail(*hit, "expected " + std::to_string(n) + (n == 1 ? " number" : " numbers") + ", got " +
                   std::to_string(out.size()));
  }
  return out;
}

std::optional<double> CaseFile::quantity(std::string_view section, std::string_view base,
                                         Dimension dim, std::string_view section_name) const {
  auto v = quantity_list(section, base, dim, 1, section_name);
  if (!v) return std::nullopt;
  return (*v)[0];
}

double CaseFile::required_quantity(std::string_view section, std::string_view base, Dimension dim,
                                   std::string_view section_name) const {
  auto v = quantity(section, base, dim, section_name);
  if (!v) {
    std::string units;
    for (const auto& u : unit_suffixes(dim)) {
      units += (units.empty() ? "" : " or ") + std::string(base) + "_" + u.suffix;
    }
    throw CaseError(path_ + ": [" + std::string(section) + "]: missing required key " + units);
  }
  return *v;
}

std::vector<const CaseEntry*> CaseFile::all(std::string_view section, std::string_view key,
                                            std::string_view section_name) const {
  std::vector<const CaseEntry*> out;
  for (const auto& e : entries_) {
    if (e.section == section && e.section_name == section_name && e.key == key) {
      e.used = true;
      out.push_back(&e);
    }
  }
  return out;
}

std::vector<const CaseEntry*> CaseFile::entries_in(std::string_view section,
                                                   std::string_view section_name) const {
  std::vector<const CaseEntry*> out;
  for (const auto& e : entries_) {
    if (e.section == section && e.section_name == section_name) out.push_back(&e);
  }
  return out;
}

void CaseFile::check_all_used() const {
  for (const auto& e : entries_) {
    if (!e.used) {
      std::string where = e.section;
      if (!e.section_name.empty()) where += " " + e.section_name;
      fail(e, "unknown key in [" + where + "]");
    }
  }
}

}  // namespace gnomon::runner
