#pragma once
// A rigid body whose aerodynamics and mass properties come from DAVE-ML files with no control
// inputs: the cannonball (sphere) and the brick of the NASA cases. Mass properties are constant.
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "models/dml/model.hpp"
#include "models/vehicles/aero_ports.hpp"
#include "models/vehicles/mass_properties.hpp"
#include "models/vehicles/vehicle.hpp"

namespace gnomon::models {

struct DmlBodyConfig {
  std::string name;
  std::string aero_path;  // empty: no aerodynamic forces or moments at all
  std::string inertia_path;
  // Constants set before evaluation, in the model's own units: (variable name or varID, value).
  std::vector<std::pair<std::string, double>> aero_overrides;
  std::vector<std::pair<std::string, double>> inertia_overrides;
  bool operator==(const DmlBodyConfig&) const = default;
};

class DmlBody : public VehicleBase<DmlBody> {
 public:
  explicit DmlBody(const DmlBodyConfig& config);

  std::string name() const override { return name_; }

  template <class T>
  void compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const;

  std::unique_ptr<VehicleScratch> make_scratch() const override;
  // The aero model (slot 0) when there is one, then the inertia model.
  std::vector<DmlModelRef> dml_models() const override;
  void prepare_run(VehicleRunState& run) const override;

 private:
  std::string name_;
  std::optional<dml::Model> aero_;
  std::optional<AeroPorts> aero_ports_;
  std::vector<double> aero_start_;  // initial values with overrides applied
  ReferenceGeometry geometry_;
  std::optional<dml::Model> inertia_;  // optional only to be set in the constructor's body
  std::optional<MassPropertiesPorts> inertia_ports_;
  std::vector<double> inertia_start_;  // initial values with overrides applied
  MassProperties<double> mass_;
  std::size_t inertia_slot() const { return aero_ ? 1 : 0; }
  const MassProperties<double>& mass_of(const VehicleRunState& run) const;
};

}  // namespace gnomon::models
