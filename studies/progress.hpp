#pragma once
// The `[12/40] atmos_09 radau5 rtol=1e-10` progress line on stderr: rewritten in place on a
// terminal, one line per step otherwise (so logs stay readable).
#include <cstddef>
#include <string>

namespace gnomon::harness {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled);
  ~ProgressLine();
  void show(std::size_t index, std::size_t total, const std::string& label);
  // Ends an in-place line so the next output starts on a fresh one.
  void finish();

 private:
  bool enabled_;
  bool tty_;
  bool open_ = false;
};

}  // namespace gnomon::harness
