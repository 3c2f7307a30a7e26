#include "studies/gnuplot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace gnomon::harness {

namespace fs = std::filesystem;

namespace {

bool is_executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

std::optional<std::string> locate_gnuplot() {
  if (const char* forced = std::getenv("GNOMON_GNUPLOT"); forced && *forced) {
    if (is_executable(forced)) return std::string(forced);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::stringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path candidate = fs::path(dir) / "gnuplot";
    if (is_executable(candidate)) return candidate.string();
  }
  return std::nullopt;
}

// For /bin/sh: everything inside single quotes is literal except the quote itself.
std::string sh_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    if (ch == '\'') {
      out += "'\\''";
    } else {
      out += ch;
    }
  }
  return out + "'";
}

// gnuplot echoes the offending command and a caret line first; the message comes last.
std::string last_line_of(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t^") != std::string::npos) last = line;
  }
  return last;
}

// A private scratch file; removed on destruction.
struct TempFile {
  fs::path path;
  explicit TempFile(const char* stem) {
    std::string pattern = (fs::temp_directory_path() / (std::string(stem) + "-XXXXXX")).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd >= 0) ::close(fd);
    path = pattern;
  }
  ~TempFile() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

}  // namespace

void PlotScript::begin_png(const std::string& png_path, int width_px, int height_px,
                           Renderer renderer) {
  const std::string temp = png_path + ".tmp-" + std::to_string(::getpid());
  outputs_.emplace_back(temp, png_path);
  text_ += std::string("set terminal ") + (renderer == Renderer::smooth ? "pngcairo" : "png") +
           " size " + std::to_string(width_px) + "," + std::to_string(height_px) +
           " font ',9' noenhanced\n";
  text_ += "set output " + gp_quote(temp) + "\n";
}

PlotScript& PlotScript::operator<<(const std::string& text) {
  text_ += text;
  return *this;
}

void PlotScript::datablock(const std::string& name, const std::string& rows) {
  text_ += "$" + name + " << EOD\n" + rows + "EOD\n";
}

Gnuplot::Gnuplot() : path_(locate_gnuplot()) {}

bool Gnuplot::render(const PlotScript& script, std::string* error) const {
  auto fail = [&](const std::string& msg) {
    std::error_code ec;
    for (const auto& [temp, final_path] : script.outputs()) fs::remove(temp, ec);
    if (error) *error = msg;
    return false;
  };
  if (!path_) return fail(kGnuplotMissing);
  if (script.outputs().empty()) return true;

  TempFile gp("gnomon-plot");
  TempFile log("gnomon-plot-log");
  {
    std::ofstream out(gp.path);
    out << script.text() << "unset output\n";
    if (!out) return fail("cannot write a gnuplot script to " + gp.path.string());
  }
  // The output folders must exist before gnuplot opens its files.
  for (const auto& [temp, final_path] : script.outputs()) {
    const fs::path dir = fs::path(final_path).parent_path();
    std::error_code ec;
    if (!dir.empty()) fs::create_directories(dir, ec);
  }
  const std::string cmd = sh_quote(*path_) + " " + sh_quote(gp.path.string()) + " >/dev/null 2>" +
                          sh_quote(log.path.string());
  const int status = std::system(cmd.c_str());
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string detail = last_line_of(log.path);
    return fail("gnuplot failed" + (detail.empty() ? std::string() : ": " + detail) +
                "; plots skipped");
  }
  for (const auto& [temp, final_path] : script.outputs()) {
    std::error_code ec;
    if (!fs::is_regular_file(temp, ec) || fs::file_size(temp, ec) == 0) {
      return fail("gnuplot wrote no " + final_path + "; plots skipped");
    }
  }
  for (const auto& [temp, final_path] : script.outputs()) {
    std::error_code ec;
    fs::rename(temp, final_path, ec);
    if (ec) return fail(final_path + ": cannot replace: " + ec.message());
  }
  return true;
}

std::string line_style(int i) {
  static constexpr const char* kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                            "#9467bd", "#8c564b", "#e377c2", "#17becf",
                                            "#7f7f7f", "#bcbd22", "#000000", "#aec7e8"};
  constexpr int n = static_cast<int>(std::size(kColors));
  const int k = ((i % n) + n) % n;
  return std::string("with linespoints lw 2 pt ") + std::to_string(k + 1) + " lc rgb '" +
         kColors[k] + "'" + (i >= n ? " dt 2" : "");
}

std::string gp_quote(const std::string& s) {
  std::string out = "'";
  for (char ch : s) {
    out += ch;
    if (ch == '\'') out += '\'';  // gnuplot doubles a single quote inside '...'
  }
  return out + "'";
}

}  // namespace gnomon::harness
