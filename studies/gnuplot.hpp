#pragma once
// Plots through the gnuplot executable. A missing gnuplot is not an error: every caller still
// writes its tables, and the user gets one line saying that the plots were skipped.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gnomon::harness {

inline constexpr const char* kGnuplotMissing = "gnuplot not found: plots skipped; tables written";

// A gnuplot script that writes one or more PNGs. Each PNG goes to a temporary name first and is
// renamed only when gnuplot has finished without error, like every other output file.
class PlotScript {
 public:
  // Anti-aliased (pngcairo) for figures people look at one by one; compact (libgd, indexed
  // colour, about a fifth of the bytes) for the report, which embeds dozens of them.
  enum class Renderer { smooth, compact };
  // Starts a new PNG of the given size in pixels.
  void begin_png(const std::string& png_path, int width_px, int height_px,
                 Renderer renderer = Renderer::smooth);
  // Appends script text.
  PlotScript& operator<<(const std::string& text);
  // Inline data, so the plot needs no side files: `$name << EOD` ... `EOD`.
  void datablock(const std::string& name, const std::string& rows);

  const std::string& text() const { return text_; }
  const std::vector<std::pair<std::string, std::string>>& outputs() const { return outputs_; }

 private:
  std::string text_;
  std::vector<std::pair<std::string, std::string>> outputs_;  // temporary, final
};

class Gnuplot {
 public:
  // GNOMON_GNUPLOT when set (even if it names nothing executable: that is how a test asks for
  // "no gnuplot"), otherwise the first executable `gnuplot` on PATH.
  Gnuplot();
  bool available() const { return path_.has_value(); }

  // Runs the script and renames its PNGs into place. False with a one-line `error` if gnuplot
  // is missing or fails; no temporary file is left behind either way.
  bool render(const PlotScript& script, std::string* error) const;

 private:
  std::optional<std::string> path_;
};

// "with linespoints ..." for the i-th line of a plot: twelve distinct colours, each with its own
// point type, so a dozen columns stay tellable apart (gnuplot's default cycles eight).
std::string line_style(int i);

// A string as a gnuplot single-quoted literal.
std::string gp_quote(const std::string& s);

}  // namespace gnomon::harness
