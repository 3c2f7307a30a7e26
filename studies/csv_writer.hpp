#pragma once
// A CSV file built as text and written whole (temporary name, renamed when complete).
#include <string>
#include <vector>

namespace gnomon::harness {

class CsvWriter {
 public:
  explicit CsvWriter(const std::vector<std::string>& header);
  // One cell per header name; a cell with a comma, quote or newline is quoted.
  void row(const std::vector<std::string>& cells);
  const std::string& text() const { return text_; }
  // Throws runner::OutputError with a one-line message.
  void write(const std::string& path) const;

 private:
  std::size_t columns_;
  std::string text_;
};

// Writes `text` to `path` through runner::AtomicOutputFile.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace gnomon::harness
