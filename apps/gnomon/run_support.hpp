#pragma once
// Pieces `run` and `validate` share: interruption by SIGINT, the summary, statistics as JSON.
#include <boost/program_options.hpp>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scenario/scenario_builder.hpp"
#include "simulator/output_file.hpp"
#include "simulator/run.hpp"
#include "views/export_format.hpp"
#include "views/flightgear_stream.hpp"

namespace gnomon::cli {

// Installs a SIGINT handler that makes the next output row throw Interrupted, so the run
// unwinds and its temporary output is removed.
void install_interrupt_handler();
bool interrupted();
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted (SIGINT)") {}
};

void print_summary(std::ostream& os, const simulator::Scenario& c, const simulator::RunSummary& s,
                   std::span<const double> last_row_si);
void print_stats_json(std::ostream& os, const simulator::Scenario& c,
                      const simulator::RunSummary& s);
// One line when the solver library raised warnings during the run (nothing otherwise): their
// count and the first one's text. The warnings themselves are never printed.
void print_solver_warnings(std::ostream& os, const simulator::Scenario& c,
                           const simulator::RunSummary& s);
// The trim a scenario was built with, as the summary prints it ("trim: pitch ... deg ...").
std::vector<std::string> trim_notes(const simulator::TrimResult& t);
// One line per event: time, name, what changed; committed into place with the trajectory.
void write_event_log(runner::AtomicOutputFile& f, const simulator::RunSummary& s);

// The ways to look at a run besides the CSV: --export FORMAT FILE (repeatable), --flightgear
// HOST:PORT, --realtime FACTOR, --epoch UTC.
struct ViewOptions {
  std::vector<std::pair<views::ExportFormat, std::string>> exports;
  std::optional<views::HostPort> flightgear;
  std::optional<double> realtime_factor;
  std::int64_t epoch_unix_s = 0;
};
void add_view_options(boost::program_options::options_description& desc);
// Throws views::ExportError naming the option and what is wrong.
ViewOptions read_view_options(const boost::program_options::variables_map& vm);

// The body the case flies over, from its [planet]: KML is refused unless it is the WGS-84 Earth.
views::CentralBody central_body(const simulator::Scenario& c);

// One run's views. The export files are opened at construction (so an unwritable path or a
// format the body cannot have is found before the run), rows are kept as they come, and the
// files are written and committed by finish(); a run that fails leaves none of them.
class RunViews {
 public:
  RunViews(const ViewOptions& options, const simulator::Scenario& c,
           std::vector<std::string> si_columns, std::ostream& warn);
  void add_row(std::span<const double> row_si);
  void finish(const simulator::RunSummary& summary);

 private:
  views::RunRecord record_;
  std::vector<std::pair<views::ExportFormat, std::unique_ptr<runner::AtomicOutputFile>>> files_;
  std::unique_ptr<views::FlightGearStream> stream_;
};

}  // namespace gnomon::cli
