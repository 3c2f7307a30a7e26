// [vehicle] type = twostage: the NESC two-stage rocket of case 17.
//
//   aero_model / prop_model / inertia_model   DAVE-ML files (bundled names or paths)
//   aero_override = VARIABLE VALUE            constants in the model's own units (repeatable;
//   prop_override, inertia_override           likewise)
//   coast_time_s = 96.79                      stage-1 burnout to staging and stage-2 ignition
#include <sstream>

#include "models/dml/model.hpp"
#include "models/vehicles/dml_port.hpp"
#include "models/vehicles/twostage.hpp"
#include "scenario/vehicle_builders.hpp"

namespace gnomon::runner {
TwoStageSpec read_twostage(const CaseFile& cf, const std::string& id) {
  models::TwoStageConfig cfg;
  cfg.name = cf.text("vehicle", "name").value_or(id);
  cfg.aero_path = resolve_model_path(cf, cf.required_text("vehicle", "aero_model"));
  cfg.prop_path = resolve_model_path(cf, cf.required_text("vehicle", "prop_model"));
  cfg.inertia_path = resolve_model_path(cf, cf.required_text("vehicle", "inertia_model"));
  cfg.coast_s = cf.required_quantity("vehicle", "coast_time", Dimension::time);
  if (!(cfg.coast_s >= 0.0)) {
    throw CaseError(cf.path() + ": [vehicle]: coast_time must not be negative");
  }
  try {
    cfg.aero_overrides = read_overrides(cf, "aero_override", cfg.aero_path);
    cfg.prop_overrides = read_overrides(cf, "prop_override", cfg.prop_path);
    cfg.inertia_overrides = read_overrides(cf, "inertia_override", cfg.inertia_path);
  } catch (const CaseError&) {
    throw;
  } catch (const std::runtime_error& e) {
    // dml::LoadError is a runtime_error and already names the file and line.
    throw CaseError(cf.path() + ": [vehicle]: " + e.what());
  }
  return TwoStageSpec{cfg};
}

void build_twostage(const CaseSpec& spec, const TwoStageSpec& v, simulator::Scenario& sc,
                    VehicleCache* cache) {
  std::shared_ptr<const models::TwoStageRocket> rocket;
  try {
    rocket = cache ? cache->get<models::TwoStageRocket>(v.config)
                   : std::make_shared<const models::TwoStageRocket>(v.config);
  } catch (const std::runtime_error& e) {
    throw CaseError(spec.path + ": [vehicle]: " + e.what());
  }
  sc.vehicle_parameters = rocket->initial_parameters();
  sc.dml_perturbations = dml_perturbations(spec, *rocket);
  sc.vehicle = std::move(rocket);
}

}  // namespace gnomon::runner
