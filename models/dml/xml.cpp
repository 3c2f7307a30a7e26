#include "models/dml/xml.hpp"

#include <libxml/parser.h>
#include <libxml/xmlerror.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "models/dml/model.hpp"

namespace gnomon::dml::detail {

void XmlDocDeleter::operator()(xmlDoc* doc) const {
  xmlFreeDoc(doc);
}

namespace {

// NOERROR/NOWARNING keep libxml2 off stderr; the error is reported once, by us.
constexpr int kParseOptions = XML_PARSE_NONET | XML_PARSE_BIG_LINES | XML_PARSE_NOERROR |
                              XML_PARSE_NOWARNING | XML_PARSE_NOCDATA;

using ParserPtr = std::unique_ptr<xmlParserCtxt, decltype(&xmlFreeParserCtxt)>;

ParserPtr new_parser(const std::string& path) {
  ParserPtr ctxt(xmlNewParserCtxt(), &xmlFreeParserCtxt);
  if (!ctxt) throw LoadError(path + ": cannot create an XML parser");
  return ctxt;
}

std::string too_large(const std::string& path, std::uintmax_t bytes) {
  return path + ": " + std::to_string(bytes) +
         " bytes is too large for a DAVE-ML file (limit 64 MiB)";
}

XmlDocPtr checked(XmlDocPtr doc, xmlParserCtxt* ctxt, const std::string& path) {
  const xmlError* err = xmlCtxtGetLastError(ctxt);
  if (!doc || (err && err->level >= XML_ERR_ERROR)) {
    if (!err) throw LoadError(path + ": cannot read the file");
    std::string message = err->message ? trimmed(err->message) : "malformed XML";
    std::replace(message.begin(), message.end(), '\n', ' ');
    if (err->code == XML_IO_LOAD_ERROR || err->domain == XML_FROM_IO) {
      throw LoadError(path + ": cannot open the file");
    }
    const std::string at = err->line > 0 ? path + ":" + std::to_string(err->line) : path;
    throw LoadError(at + ": malformed XML: " + message);
  }
  return doc;
}

}  // namespace

XmlDocPtr parse_xml_file(const std::string& path) {
  // Checked here because libxml2 prints its own I/O warning for a missing file.
  if (std::FILE* f = std::fopen(path.c_str(), "rb")) {
    std::fclose(f);
  } else {
    throw LoadError(path + ": cannot open the file");
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw LoadError(path + ": is a directory");
  if (std::filesystem::is_regular_file(path, ec)) {
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    if (!ec && bytes > kMaxDmlFileBytes) throw LoadError(too_large(path, bytes));
  }
  ParserPtr ctxt = new_parser(path);
  XmlDocPtr doc(xmlCtxtReadFile(ctxt.get(), path.c_str(), nullptr, kParseOptions));
  return checked(std::move(doc), ctxt.get(), path);
}

XmlDocPtr parse_xml_memory(std::string_view text, const std::string& name) {
  if (text.size() > kMaxDmlFileBytes) throw LoadError(too_large(name, text.size()));
  ParserPtr ctxt = new_parser(name);
  // The limit above keeps the size within libxml2's int.
  XmlDocPtr doc(xmlCtxtReadMemory(ctxt.get(), text.data(), static_cast<int>(text.size()),
                                  name.c_str(), nullptr, kParseOptions));
  return checked(std::move(doc), ctxt.get(), name);
}

std::string_view local_name(const xmlNode* node) {
  return node && node->name ? std::string_view(reinterpret_cast<const char*>(node->name))
                            : std::string_view();
}

bool is(const xmlNode* node, std::string_view name) {
  return local_name(node) == name;
}

const xmlNode* first_element(const xmlNode* parent) {
  for (const xmlNode* c = parent ? parent->children : nullptr; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) return c;
  }
  return nullptr;
}

const xmlNode* next_element(const xmlNode* node) {
  for (const xmlNode* c = node->next; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) return c;
  }
  return nullptr;
}

std::vector<const xmlNode*> child_elements(const xmlNode* parent) {
  std::vector<const xmlNode*> out;
  for (const xmlNode* c = first_element(parent); c; c = next_element(c)) out.push_back(c);
  return out;
}

const xmlNode* find_child(const xmlNode* parent, std::string_view name) {
  for (const xmlNode* c = first_element(parent); c; c = next_element(c)) {
    if (is(c, name)) return c;
  }
  return nullptr;
}

std::optional<std::string> attribute(const xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!value) return std::nullopt;
  std::string out(reinterpret_cast<const char*>(value));
  xmlFree(value);
  return out;
}

int line_of(const xmlNode* node) {
  return node ? static_cast<int>(xmlGetLineNo(node)) : 0;
}

std::string own_text(const xmlNode* node) {
  std::string out;
  for (const xmlNode* c = node->children; c; c = c->next) {
    if ((c->type == XML_TEXT_NODE || c->type == XML_CDATA_SECTION_NODE) && c->content) {
      out += reinterpret_cast<const char*>(c->content);
    }
  }
  return out;
}

std::string trimmed(std::string_view text) {
  const auto blank = [](char ch) {
    return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v';
  };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return std::string(text);
}

void Reporter::fail(int line, const std::string& problem) const {
  // Problems quote names and values from the file, which may hold line breaks (written as text
  // or as &#10;); escaped, so the message stays one line.
  std::string one_line;
  one_line.reserve(problem.size());
  for (const char ch : problem) {
    if (ch == '\n') {
      one_line += "\\n";
    } else if (ch == '\r') {
      one_line += "\\r";
    } else {
      one_line += ch;
    }
  }
  // A problem with no line of its own (the file as a whole) names just the file.
  throw LoadError(line > 0 ? path_ + ":" + std::to_string(line) + ": " + one_line
                           : path_ + ": " + one_line);
}

std::string Reporter::required_attribute(const xmlNode* node, const char* name) const {
  auto value = attribute(node, name);
  if (!value || trimmed(*value).empty()) {
    fail(node, "<" + std::string(local_name(node)) + "> needs a '" + name + "' attribute");
  }
  return trimmed(*value);
}

double Reporter::number(std::string_view token, int line, std::string_view where) const {
  std::string_view digits = token;
  // from_chars takes no leading '+', which DAVE-ML files may well write.
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() ||
      !std::isfinite(value)) {
    fail(line, "non-numeric value '" + std::string(token) + "' in " + std::string(where));
  }
  return value;
}

std::optional<double> Reporter::optional_number_attribute(const xmlNode* node,
                                                          const char* name) const {
  auto value = attribute(node, name);
  if (!value) return std::nullopt;
  return number(trimmed(*value), line_of(node),
                "attribute '" + std::string(name) + "' of <" + std::string(local_name(node)) + ">");
}

namespace {

// Recursive descent over: sum := product (('+'|'-') product)*; product := factor (('*'|'/')?
// factor)*; factor := ('+'|'-') factor | number | pi | '(' sum ')'. Returns nullopt when the
// text does not fit.
class ConstantParser {
 public:
  explicit ConstantParser(std::string_view text) : t_(text) {}

  std::optional<double> parse() {
    auto v = sum();
    skip();
    if (!v || i_ != t_.size()) return std::nullopt;
    return v;
  }

 private:
  void skip() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\t')) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < t_.size() && t_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  std::optional<double> sum() {
    auto v = product();
    while (v) {
      if (eat('+')) {
        auto r = product();
        if (!r) return std::nullopt;
        *v += *r;
      } else if (eat('-')) {
        auto r = product();
        if (!r) return std::nullopt;
        *v -= *r;
      } else {
        break;
      }
    }
    return v;
  }
  std::optional<double> product() {
    auto v = factor();
    while (v) {
      skip();
      if (i_ >= t_.size() || t_[i_] == ')' || t_[i_] == '+' || t_[i_] == '-') break;
      const bool divide = eat('/');
      if (!divide) eat('*');
      auto r = factor();
      if (!r) return std::nullopt;
      *v = divide ? *v / *r : *v * *r;
    }
    return v;
  }
  std::optional<double> factor() {
    skip();
    if (eat('-')) {
      auto v = factor();
      return v ? std::optional<double>(-*v) : std::nullopt;
    }
    if (eat('+')) return factor();
    if (eat('(')) {
      auto v = sum();
      if (!v || !eat(')')) return std::nullopt;
      return v;
    }
    static constexpr std::string_view kPiUtf8 = "\xcf\x80";
    if (t_.substr(i_).starts_with(kPiUtf8)) {
      i_ += kPiUtf8.size();
      return std::numbers::pi;
    }
    if (t_.substr(i_).starts_with("pi")) {
      i_ += 2;
      return std::numbers::pi;
    }
    double value = 0.0;
    const auto [end, ec] = std::from_chars(t_.data() + i_, t_.data() + t_.size(), value);
    if (ec != std::errc()) return std::nullopt;
    i_ = static_cast<std::size_t>(end - t_.data());
    return value;
  }

  std::string_view t_;
  std::size_t i_ = 0;
};

bool is_list_separator(char ch) {
  return ch == ',' || ch == ' ' || ch == '\t' || ch == '\r' || ch == '\n';
}

int newlines_in(const xmlChar* text) {
  int n = 0;
  if (text) {
    for (const xmlChar* p = text; *p; ++p) n += (*p == '\n');
  }
  return n;
}

// Appends the numbers of one text chunk of a list, `line` following its newlines.
void append_numbers(const Reporter& report, std::string_view text, const std::string& where,
                    int& line, std::vector<double>& out) {
  std::size_t i = 0;
  while (i < text.size()) {
    const char ch = text[i];
    if (is_list_separator(ch)) {
      line += (ch == '\n');
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && !is_list_separator(text[j])) ++j;
    if (out.size() == kMaxTablePoints) {
      report.fail(line, "more than " + std::to_string(kMaxTablePoints) + " values in " + where);
    }
    out.push_back(report.number(text.substr(i, j - i), line, where));
    i = j;
  }
}

}  // namespace

double Reporter::constant_expression(std::string_view text, int line,
                                     std::string_view where) const {
  const auto value = ConstantParser(text).parse();
  if (!value || !std::isfinite(*value)) {
    fail(line, "non-numeric value '" + std::string(text) + "' in " + std::string(where));
  }
  return *value;
}

std::vector<double> Reporter::number_list(const xmlNode* node) const {
  std::vector<double> out;
  // Appended piecewise: GCC 12 misreports "<" + string + ">" under -Wrestrict (PR 105329).
  std::string where("<");
  where += local_name(node);
  where += '>';
  int line = line_of(node);
  for (const xmlNode* c = node->children; c; c = c->next) {
    if (c->type == XML_ELEMENT_NODE) {
      fail(c, "unexpected element <" + std::string(local_name(c)) + "> inside " + where);
    }
    if (c->type == XML_COMMENT_NODE) {
      // Text after a comment restarts at the comment's line plus its own newlines.
      line += newlines_in(c->content);
      continue;
    }
    if ((c->type != XML_TEXT_NODE && c->type != XML_CDATA_SECTION_NODE) || !c->content) continue;
    append_numbers(*this, reinterpret_cast<const char*>(c->content), where, line, out);
  }
  return out;
}

}  // namespace gnomon::dml::detail
