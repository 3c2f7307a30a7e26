#include "studies/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace gnomon::harness {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled), tty_(::isatty(2) == 1) {}

ProgressLine::~ProgressLine() {
  finish();
}

void ProgressLine::show(std::size_t index, std::size_t total, const std::string& label) {
  if (!enabled_) return;
  // \033[K clears what a longer previous label left on the line.
  std::fprintf(stderr, "%s[%zu/%zu] %s%s", tty_ ? "\r" : "", index + 1, total, label.c_str(),
               tty_ ? "\033[K" : "\n");
  std::fflush(stderr);
  open_ = tty_;
}

void ProgressLine::finish() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
}

}  // namespace gnomon::harness
