#include "montecarlo/journal.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

namespace gnomon::montecarlo {
namespace {

constexpr char kMagic[4] = {'G', 'M', 'C', 'R'};
constexpr char kHeaderTag[] = "gnomon-mc-journal-1\n";
// A record larger than this is corruption, not a run (a trajectory of 1e6 rows x 60 columns).
constexpr std::uint64_t kMaxRecordBytes = std::uint64_t{1} << 32;

static_assert(std::endian::native == std::endian::little, "the journal is little-endian");

std::uint64_t fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

template <class T>
void put(std::string& out, T x) {
  char buf[sizeof(T)];
  std::memcpy(buf, &x, sizeof(T));
  out.append(buf, sizeof(T));
}

void put_string(std::string& out, const std::string& s) {
  put<std::uint64_t>(out, s.size());
  out += s;
}

void put_doubles(std::string& out, const std::vector<double>& v) {
  put<std::uint64_t>(out, v.size());
  for (const double x : v) put(out, x);
}

std::string framed(const std::string& payload) {
  std::string out(kMagic, 4);
  put<std::uint64_t>(out, payload.size());
  out += payload;
  put(out, fnv1a(payload));
  return out;
}

}  // namespace

std::string encode_record(const RunRecord& r) {
  std::string p;
  put(p, r.run);
  put(p, r.seed);
  put_string(p, r.status);
  put_string(p, r.message);
  put_doubles(p, r.inputs);
  put_doubles(p, r.outputs);
  put_doubles(p, r.event_times);
  put(p, r.steps);
  put(p, r.rhs_evals);
  put(p, r.wall_time_s);
  put_doubles(p, r.trajectory);
  return p;
}

namespace {

// Reads the payload fields back; false on any inconsistency.
class Reader {
 public:
  explicit Reader(std::string_view s) : s_(s) {}
  template <class T>
  bool get(T& x) {
    if (s_.size() < sizeof(T)) return false;
    std::memcpy(&x, s_.data(), sizeof(T));
    s_.remove_prefix(sizeof(T));
    return true;
  }
  bool get_string(std::string& out) {
    std::uint64_t n = 0;
    if (!get(n) || n > s_.size()) return false;
    out.assign(s_.data(), n);
    s_.remove_prefix(n);
    return true;
  }
  bool get_doubles(std::vector<double>& out) {
    std::uint64_t n = 0;
    if (!get(n) || n > s_.size() / sizeof(double)) return false;
    out.resize(n);
    for (auto& x : out) get(x);
    return true;
  }
  bool empty() const { return s_.empty(); }

 private:
  std::string_view s_;
};

}  // namespace

bool decode_record(std::string_view payload, RunRecord& r) {
  Reader rd(payload);
  return rd.get(r.run) && rd.get(r.seed) && rd.get_string(r.status) && rd.get_string(r.message) &&
         rd.get_doubles(r.inputs) && rd.get_doubles(r.outputs) && rd.get_doubles(r.event_times) &&
         rd.get(r.steps) && rd.get(r.rhs_evals) && rd.get(r.wall_time_s) &&
         rd.get_doubles(r.trajectory) && rd.empty();
}

namespace {

// The payload of the record at `pos`, advancing pos; false at a torn or corrupt record.
bool next_record(const std::string& data, std::uint64_t& pos, std::string_view& payload) {
  if (data.size() - pos < 4 + 8) return false;
  if (std::memcmp(data.data() + pos, kMagic, 4) != 0) return false;
  std::uint64_t n = 0;
  std::memcpy(&n, data.data() + pos + 4, 8);
  if (n > kMaxRecordBytes || data.size() - pos - 12 < n + 8) return false;
  payload = std::string_view(data.data() + pos + 12, n);
  std::uint64_t sum = 0;
  std::memcpy(&sum, data.data() + pos + 12 + n, 8);
  if (sum != fnv1a(payload)) return false;
  pos += 12 + n + 8;
  return true;
}

[[noreturn]] void io_fail(const std::string& path, const char* what) {
  throw JournalError(path + ": cannot " + what + " the journal: " + std::strerror(errno));
}

}  // namespace

JournalContents read_journal(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw JournalError(path + ": no journal to resume from");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  JournalContents c;
  std::uint64_t pos = 0;
  std::string_view payload;
  if (!next_record(data, pos, payload) || !payload.starts_with(kHeaderTag)) {
    throw JournalError(path + ": not a gnomon mc journal (or its header is damaged)");
  }
  c.settings = std::string(payload.substr(sizeof kHeaderTag - 1));
  c.valid_bytes = pos;
  while (next_record(data, pos, payload)) {
    RunRecord r;
    if (!decode_record(payload, r)) break;
    c.runs.push_back(std::move(r));
    c.valid_bytes = pos;
  }
  return c;
}

Journal Journal::create(const std::string& path, const std::string& settings) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) io_fail(path, "create");
  Journal j(path, fd);
  j.write_all(framed(kHeaderTag + settings));
  if (::fsync(fd) != 0) io_fail(path, "sync");
  return j;
}

Journal Journal::append_to(const std::string& path, std::uint64_t valid_bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) io_fail(path, "open");
  Journal j(path, fd);
  if (::ftruncate(fd, static_cast<off_t>(valid_bytes)) != 0) io_fail(path, "truncate");
  if (::lseek(fd, static_cast<off_t>(valid_bytes), SEEK_SET) < 0) io_fail(path, "seek in");
  if (::fsync(fd) != 0) io_fail(path, "sync");
  return j;
}

Journal::Journal(Journal&& other) noexcept : path_(std::move(other.path_)), fd_(other.fd_) {
  other.fd_ = -1;
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::write_all(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      io_fail(path_, "write");
    }
    done += static_cast<std::size_t>(n);
  }
}

void Journal::append(const std::vector<RunRecord>& runs) {
  std::string bytes;
  for (const auto& r : runs) bytes += framed(encode_record(r));
  write_all(bytes);
  if (::fdatasync(fd_) != 0) io_fail(path_, "sync");
}

}  // namespace gnomon::montecarlo
