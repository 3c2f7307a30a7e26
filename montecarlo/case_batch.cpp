#include "montecarlo/case_batch.hpp"

#include <fstream>
#include <memory>
#include <sstream>

#include "scenario/case_file.hpp"
#include "scenario/scenario_builder.hpp"
#include "scenario/vehicle_cache.hpp"

namespace gnomon::montecarlo {

DispersionSpec load_case_dispersions(const std::string& case_path,
                                     const std::vector<runner::Override>& overrides,
                                     const std::optional<std::string>& dispersions_file) {
  DispersionSpec spec;
  if (dispersions_file) {
    spec = load_dispersions(*dispersions_file, false);
  } else {
    std::ifstream in(case_path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    spec = parse_dispersions(text.str(), case_path, true);
  }
  resolve_nominals(spec, case_path, overrides);
  if (has_dml(spec)) {
    // The DAVE-ML parameters are the nominal vehicle's: load it once to check and expand them.
    const simulator::Scenario nominal =
        runner::build_scenario(runner::parse_case(case_path, overrides));
    resolve_dml(spec, *nominal.vehicle);
  }
  return spec;
}

ScenarioFactory case_scenario_factory(const std::string& case_path,
                                      const std::vector<runner::Override>& base,
                                      ScenarioFinish finish) {
  auto cache = std::make_shared<runner::VehicleCache>();
  return [case_path, base, cache,
          finish = std::move(finish)](const std::vector<runner::Override>& dispersed) {
    std::vector<runner::Override> all = base;
    all.insert(all.end(), dispersed.begin(), dispersed.end());
    simulator::Scenario built =
        runner::build_scenario(runner::parse_case(case_path, all), cache.get());
    if (finish) return finish(std::move(built));
    return built;
  };
}

}  // namespace gnomon::montecarlo
