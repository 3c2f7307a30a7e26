#pragma once
// A minimal streaming JSON writer. Hand-written on purpose: the harness only emits flat records
// of numbers and strings, and no JSON library is among the project's Debian dependencies.
#include <string>
#include <string_view>
#include <vector>

namespace gnomon::harness {

class JsonWriter {
 public:
  void begin_object();
  void end_object();
  void begin_array();
  void end_array();
  // Inside an object, each value is preceded by key().
  void key(std::string_view k);
  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  // NaN and infinities have no JSON form; they are written as null.
  void value(double x);
  void value(long x);
  void value(int x) { value(static_cast<long>(x)); }
  void value(std::size_t x) { value(static_cast<long>(x)); }
  void value(bool b);
  void null();

  // The document; throws std::logic_error if an object or array is still open.
  const std::string& str() const;

 private:
  void before_value();
  void newline();
  void append_string(std::string_view s);
  void close(char bracket);
  std::string out_;
  // One entry per open container: whether it has an element yet.
  std::vector<bool> has_element_;
  std::vector<char> closers_;  // the bracket that ends each open container
  bool after_key_ = false;
};

}  // namespace gnomon::harness
