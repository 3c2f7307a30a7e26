#pragma once
// The batch journal: every finished run is appended as one checksummed record and fsync'd
// before the batch counts it, so a batch killed at any moment loses at most the runs still in
// flight. The HDF5 file is built from the journal at the end; --resume reads it back, checks
// that it was made with the same settings, and computes only the runs it lacks.
//
// Layout: the header record (the batch's settings text), then one record per run, each
//   "GMCR" | u64 payload length | payload | u64 FNV-1a of the payload
// in little-endian order. A torn last record (a kill during the write) fails its length or
// checksum and is dropped on resume.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "montecarlo/run_record.hpp"

namespace gnomon::montecarlo {

class JournalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JournalContents {
  std::string settings;
  std::vector<RunRecord> runs;  // in journal order
  std::uint64_t valid_bytes = 0;
};

// Reads a journal; a torn or corrupt tail is left out (valid_bytes says where it ends). Throws
// JournalError when the file is missing or its header is not a journal's.
JournalContents read_journal(const std::string& path);

// One record's payload, as journalled and as sent between MPI ranks; decode returns false for
// a payload that is not one.
std::string encode_record(const RunRecord& r);
bool decode_record(std::string_view payload, RunRecord& r);

class Journal {
 public:
  // Starts a new journal (replacing any file of that name) with this settings header.
  static Journal create(const std::string& path, const std::string& settings);
  // Continues one: cuts it after its last whole record and appends from there.
  static Journal append_to(const std::string& path, std::uint64_t valid_bytes);
  Journal(Journal&& other) noexcept;
  Journal& operator=(Journal&&) = delete;
  ~Journal();

  // Appends the records and makes them durable (one fdatasync for all of them).
  void append(const std::vector<RunRecord>& runs);

 private:
  Journal(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  void write_all(const std::string& bytes);
  std::string path_;
  int fd_ = -1;
};

}  // namespace gnomon::montecarlo
