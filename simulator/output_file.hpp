#pragma once
// Output files appear whole or not at all: rows go to a temporary file beside the target,
// which is renamed over the target only when the run has finished. A failed or interrupted run
// leaves any previous file under the target name untouched.
#include <cstdio>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace gnomon::runner {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class AtomicOutputFile {
 public:
  // Throws OutputError (one line naming the path) if the target's folder cannot be written.
  explicit AtomicOutputFile(std::string path);
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;
  ~AtomicOutputFile();

  void write(std::string_view text);
  // Flushes, checks for write errors, and renames the temporary file onto the target.
  void commit();
  // After a failure: keeps what was written under `partial_path` instead of the target.
  void keep_as(const std::string& partial_path);

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool done_ = false;
};

// A CSV row of numbers in the shortest form that reads back to the same double, so output is
// byte-identical run to run and loses nothing.
void append_csv_row(std::string& out, std::span<const double> values);
void append_csv_header(std::string& out, const std::vector<std::string>& names);

}  // namespace gnomon::runner
