#include "studies/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "studies/format.hpp"

namespace gnomon::harness {

void JsonWriter::newline() {
  out_ += '\n';
  out_.append(2 * has_element_.size(), ' ');
}

void JsonWriter::before_value() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (has_element_.empty()) return;
  if (has_element_.back()) out_ += ',';
  has_element_.back() = true;
  newline();
}

void JsonWriter::begin_object() {
  before_value();
  out_ += '{';
  has_element_.push_back(false);
  closers_.push_back('}');
}

void JsonWriter::close(char bracket) {
  if (closers_.empty() || closers_.back() != bracket) {
    throw std::logic_error(std::string("JsonWriter: unexpected '") + bracket + "'");
  }
  closers_.pop_back();
  const bool any = has_element_.back();
  has_element_.pop_back();
  if (any) newline();
  out_ += bracket;
}

void JsonWriter::end_object() {
  close('}');
}

void JsonWriter::begin_array() {
  before_value();
  out_ += '[';
  has_element_.push_back(false);
  closers_.push_back(']');
}

void JsonWriter::end_array() {
  close(']');
}

void JsonWriter::key(std::string_view k) {
  before_value();
  append_string(k);
  out_ += ": ";
  after_key_ = true;
}

void JsonWriter::value(std::string_view s) {
  before_value();
  append_string(s);
}

void JsonWriter::append_string(std::string_view s) {
  out_ += '"';
  for (const char ch : s) {
    switch (ch) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(ch) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", ch);
          out_ += buf;
        } else {
          out_ += ch;
        }
    }
  }
  out_ += '"';
}

void JsonWriter::value(double x) {
  if (!std::isfinite(x)) return null();
  before_value();
  out_ += exact(x);
}

void JsonWriter::value(long x) {
  before_value();
  out_ += std::to_string(x);
}

void JsonWriter::value(bool b) {
  before_value();
  out_ += b ? "true" : "false";
}

void JsonWriter::null() {
  before_value();
  out_ += "null";
}

const std::string& JsonWriter::str() const {
  if (!has_element_.empty()) throw std::logic_error("JsonWriter: unclosed object or array");
  return out_;
}

}  // namespace gnomon::harness
