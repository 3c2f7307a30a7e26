#include "simulator/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>

namespace gnomon::runner {
namespace fs = std::filesystem;

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  const fs::path target(path_);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    // A missing folder is created, but never through something that is not a folder.
    for (fs::path p = dir; !p.empty() && p != p.parent_path(); p = p.parent_path()) {
      if (fs::exists(p, ec) && !fs::is_directory(p, ec)) {
        throw OutputError(path_ + ": cannot write: " + p.string() + " is not a directory");
      }
    }
    fs::create_directories(dir, ec);
    if (ec)
      throw OutputError(path_ + ": cannot create folder " + dir.string() + ": " + ec.message());
  } else if (!fs::is_directory(dir, ec)) {
    throw OutputError(path_ + ": cannot write: " + dir.string() + " is not a directory");
  }
  if (fs::is_directory(target, ec)) throw OutputError(path_ + ": is a directory");
  // The temporary file is renamed over the target, which would replace a device or a pipe
  // (/dev/null) with a regular file: only regular files, or nothing, may stand there.
  const auto st = fs::symlink_status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    throw OutputError(path_ + ": not a regular file; output is only written to regular files");
  }
  temp_path_ = path_ + ".tmp-" + std::to_string(::getpid());
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (!file_) throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
}

AtomicOutputFile::~AtomicOutputFile() {
  if (file_) std::fclose(file_);
  if (!done_) std::remove(temp_path_.c_str());
}

void AtomicOutputFile::write(std::string_view text) {
  if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
    throw OutputError(path_ + ": write failed: " + std::strerror(errno));
  }
}

void AtomicOutputFile::commit() {
  // The data reach the disk before the rename does, so a crash just after it cannot leave an
  // empty or short file under the target name.
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_) && ::fsync(::fileno(file_)) == 0;
  const int close_rc = std::fclose(file_);
  file_ = nullptr;
  if (!ok || close_rc != 0) throw OutputError(path_ + ": write failed: " + std::strerror(errno));
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw OutputError(path_ + ": cannot replace: " + std::strerror(errno));
  }
  done_ = true;
  // And the rename itself; where a folder cannot be synced (some file systems) the file is
  // complete all the same.
  fs::path dir = fs::path(path_).parent_path();
  if (dir.empty()) dir = ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dir_fd >= 0) {
    (void)::fsync(dir_fd);
    ::close(dir_fd);
  }
}

void AtomicOutputFile::keep_as(const std::string& partial_path) {
  if (file_) {
    std::fflush(file_);
    std::fclose(file_);
    file_ = nullptr;
  }
  if (std::rename(temp_path_.c_str(), partial_path.c_str()) == 0) done_ = true;
}

void append_csv_row(std::string& out, std::span<const double> values) {
  char buf[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) out.push_back(',');
    // -0 prints as 0: the sign of zero means nothing in a trajectory and varies with rounding.
    const double v = values[i] == 0.0 ? 0.0 : values[i];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
  }
  out.push_back('\n');
}

void append_csv_header(std::string& out, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out.push_back(',');
    out += names[i];
  }
  out.push_back('\n');
}

}  // namespace gnomon::runner
