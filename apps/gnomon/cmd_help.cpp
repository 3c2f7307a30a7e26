// gnomon help [TOPIC [--markdown]]: reference texts printed from the tables the code checks
// against, so they cannot drift from it. docs/case-file.md is `gnomon help case-file --markdown`
// (scripts/case_file_doc.sh; the docs.case_file test compares them).
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "apps/gnomon/commands.hpp"
#include "scenario/case_schema.hpp"

namespace gnomon::cli {
namespace {

using runner::KeySchema;
using runner::SectionSchema;
using runner::ValueKind;

constexpr const char* kTopics = R"(usage: gnomon help TOPIC [--markdown]

topics:
  case-file   every section and key of a case file: value, units, default, allowed values,
              the vehicle type or model it belongs to, and what it does

`gnomon --help` lists the commands; `gnomon COMMAND --help` describes a command's options.
)";

constexpr const char* kIntro =
    "A case file is INI-style text: [section] headers, KEY = VALUE lines, and comments from # "
    "or ; to the end of the line. A quantity's key ends in its unit (altitude_ft = 30000 or "
    "altitude_m = 9144); the reader converts to SI, and one quantity given in two units is an "
    "error. Before any section is read, the whole file is checked against the table below "
    "(scenario/case_schema.cpp): an unknown section or key, a quantity without one of its "
    "units, a key of another vehicle type or atmosphere model, a value outside the allowed ones "
    "and a value that is not the number(s) its key takes are one-line errors naming the file, "
    "the line and the key (exit status 2). Whether values fit together (radius only with "
    "shape = sphere, an exponential atmosphere's three parameters) is checked where each section "
    "is read. `--set SECTION.KEY=VALUE` (event.NAME.KEY for an event) sets any key as the file "
    "would and is checked the same way.";

std::string join(std::span<const std::string_view> v, const std::string& separator,
                 const std::string& quote = "") {
  std::string out;
  for (const auto& s : v) {
    if (!out.empty()) out += separator;
    out += quote + std::string(s) + quote;
  }
  return out;
}

// What the value is: "number", "3 numbers", "eci | ecef | ...".
std::string value_text(const KeySchema& k, bool markdown) {
  std::string out;
  switch (k.kind) {
    case ValueKind::number:
      out = "number";
      break;
    case ValueKind::numbers:
      out = k.count > 0 ? std::to_string(k.count) + " numbers" : "numbers";
      break;
    case ValueKind::integer:
      out = "whole number";
      break;
    case ValueKind::choice:
      out = markdown ? join(k.allowed, ", ", "`") : join(k.allowed, " | ");
      break;
    case ValueKind::text:
      out = k.format.empty() ? "text" : std::string(k.format);
      if (markdown && !k.format.empty()) out = "`" + out + "`";
      break;
    case ValueKind::path:
      out = "file";
      break;
  }
  if (k.repeatable) out += ", repeatable";
  return out;
}

std::string applies_text(const runner::Applies& a) {
  if (a.key.empty()) return "";
  return std::string(a.key) + " = " + join(a.values, " or ");
}

std::string section_title(const SectionSchema& s) {
  return "[" + std::string(s.name) + (s.named ? " NAME]" : "]");
}

std::vector<const KeySchema*> keys_of(const SectionSchema& s) {
  std::vector<const KeySchema*> out;
  for (const KeySchema& k : runner::case_keys()) {
    if (k.section == s.name) out.push_back(&k);
  }
  return out;
}

std::string pad(std::string s, std::size_t width) {
  if (s.size() < width) s.append(width - s.size(), ' ');
  return s + " ";
}

// Words of `text` in lines of at most `width` characters, each indented by `indent`.
std::string wrap(std::string_view text, std::size_t indent, std::size_t width = 99) {
  std::string out, line;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find(' ', pos), text.size());
    const std::string_view word = text.substr(pos, end - pos);
    if (!line.empty() && indent + line.size() + 1 + word.size() > width) {
      out += std::string(indent, ' ') + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + std::string(word);
    pos = end + 1;
  }
  if (!line.empty()) out += std::string(indent, ' ') + line + "\n";
  return out;
}

void print_text() {
  std::cout << "Case files (docs/case-file.md has this as a table)\n\n" << wrap(kIntro, 0);
  for (const SectionSchema& s : runner::case_sections()) {
    std::cout << "\n" << section_title(s);
    if (s.required) std::cout << "  (required)";
    if (const std::string a = applies_text(s.applies); !a.empty()) std::cout << "  (" << a << ")";
    std::cout << "\n" << wrap(s.description, 2);
    for (const KeySchema* k : keys_of(s)) {
      std::string units = runner::unit_list(*k);
      std::string value = value_text(*k, false);
      if (units != "-")
        value += k->dimension == runner::Dimension::none ? " (" + units + ")" : "; UNIT " + units;
      std::string line =
          "  " + pad(runner::key_pattern(*k), 24) + pad(value, 34) +
          (k->default_value == runner::kRequired ? std::string("required")
                                                 : "default " + std::string(k->default_value));
      if (const std::string a = applies_text(k->applies); !a.empty()) {
        line += " (only with " + a + ")";
      }
      std::cout << line << "\n" << wrap(k->description, 6);
    }
    if (!s.other_keys.empty()) std::cout << wrap("Other keys: " + std::string(s.other_keys), 2);
  }
}

// A table cell: '|' would end it.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

void print_markdown() {
  std::cout << "# Case files\n\n"
            << "<!-- Generated by scripts/case_file_doc.sh (gnomon help case-file --markdown) "
               "from the table in scenario/case_schema.cpp: edit that table, then regenerate. "
               "The docs.case_file test fails when this file and the table differ. -->\n\n"
            << kIntro << "\n\n"
            << "Units: the key is written KEY_UNIT with one of the units listed (altitude_UNIT: "
               "altitude_ft, altitude_m, ...). A key whose units column is a word or \"-\" is "
               "written as shown.\n";
  for (const SectionSchema& s : runner::case_sections()) {
    std::cout << "\n## " << section_title(s) << "\n\n" << s.description;
    if (s.required) std::cout << " Required.";
    if (const std::string a = applies_text(s.applies); !a.empty()) {
      std::cout << " Only with " << a << ".";
    }
    std::cout << "\n\n";
    std::cout << "| Key | Value | Units | Default | Only with | Description |\n"
              << "|---|---|---|---|---|---|\n";
    for (const KeySchema* k : keys_of(s)) {
      std::cout << "| `" << runner::key_pattern(*k) << "` | " << cell(value_text(*k, true)) << " | "
                << cell(runner::unit_list(*k)) << " | " << cell(std::string(k->default_value))
                << " | " << cell(applies_text(k->applies)) << " | "
                << cell(std::string(k->description)) << " |\n";
    }
    if (!s.other_keys.empty()) std::cout << "\nOther keys: " << s.other_keys << "\n";
  }
}

}  // namespace

int cmd_help(const std::vector<std::string>& args) {
  if (args.empty()) {
    std::cout << kTopics;
    return 0;
  }
  const std::string& topic = args.front();
  bool markdown = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    if (args[i] == "--markdown") {
      markdown = true;
    } else {
      std::cerr << "gnomon help: unknown option \"" << args[i] << "\" (only --markdown)\n";
      return 2;
    }
  }
  if (topic == "case-file") {
    markdown ? print_markdown() : print_text();
    return 0;
  }
  std::cerr << "gnomon help: unknown topic \"" << topic << "\" (topics: case-file)\n";
  return 2;
}

}  // namespace gnomon::cli
