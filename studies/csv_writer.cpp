#include "studies/csv_writer.hpp"

#include <stdexcept>

#include "simulator/output_file.hpp"

namespace gnomon::harness {

namespace {

void append_cell(std::string& out, const std::string& cell) {
  if (cell.find_first_of(",\"\n") == std::string::npos) {
    out += cell;
    return;
  }
  out += '"';
  for (char ch : cell) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

void append_row(std::string& out, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    append_cell(out, cells[i]);
  }
  out += '\n';
}

}  // namespace

CsvWriter::CsvWriter(const std::vector<std::string>& header) : columns_(header.size()) {
  append_row(text_, header);
}

void CsvWriter::row(const std::vector<std::string>& cells) {
  if (cells.size() != columns_) throw std::logic_error("CsvWriter: row width differs from header");
  append_row(text_, cells);
}

void CsvWriter::write(const std::string& path) const {
  write_file_atomically(path, text_);
}

void write_file_atomically(const std::string& path, const std::string& text) {
  runner::AtomicOutputFile out(path);
  out.write(text);
  out.commit();
}

}  // namespace gnomon::harness
