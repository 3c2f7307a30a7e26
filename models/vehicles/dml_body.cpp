#include "models/vehicles/dml_body.hpp"

#include <optional>

#include "models/vehicles/aero_coefficients.hpp"

namespace gnomon::models {
namespace {

// The aero work vector the double right-hand side reuses; one per run.
struct DmlBodyScratch final : VehicleScratch {
  std::vector<double> aero;
  std::optional<MassProperties<double>> mass;  // with a perturbed inertia model
};

}  // namespace

DmlBody::DmlBody(const DmlBodyConfig& c) : name_(c.name) {
  inertia_.emplace(dml::Model::load(c.inertia_path));
  inertia_ports_.emplace(*inertia_);
  inertia_start_ = inertia_->initial_values<double>();
  for (const auto& [var, value] : c.inertia_overrides) {
    override_constant(*inertia_, inertia_start_, var, value);
  }
  std::vector<double> iv = inertia_start_;
  inertia_->evaluate(iv);
  mass_ = inertia_ports_->read(iv);

  if (!c.aero_path.empty()) {
    aero_.emplace(dml::Model::load(c.aero_path));
    aero_ports_.emplace(*aero_);
    aero_start_ = aero_->initial_values<double>();
    for (const auto& [var, value] : c.aero_overrides) {
      override_constant(*aero_, aero_start_, var, value);
    }
    std::vector<double> v = aero_start_;
    aero_->evaluate(v);
    geometry_ = aero_ports_->geometry(v);
  } else if (!c.aero_overrides.empty()) {
    throw std::runtime_error(c.name + ": aero overrides given but the vehicle has no aero model");
  }
}

template <class T>
void DmlBody::compute(const FlightCondition<T>& fc, VehicleLoads<T>& out) const {
  const MassProperties<double>& mass = mass_of(*fc.run);
  out.mass_kg = T(mass.mass_kg);
  out.inertia_kg_m2 = mass.inertia_kg_m2.cast<T>();
  if (!aero_ || fc.air.vacuum) return;
  AeroCoefficients<T> coeff;
  if constexpr (std::is_same_v<T, double>) {
    auto& work = static_cast<DmlBodyScratch&>(*fc.run->scratch).aero;
    aero_ports_->feed(fc, work);
    evaluate_model(*aero_, work, fc.run->perturbation(0));
    coeff = aero_ports_->read(work);
  } else {
    std::vector<T> v(aero_start_.begin(), aero_start_.end());
    aero_ports_->feed(fc, v);
    evaluate_model(*aero_, v, fc.run->perturbation(0));
    coeff = aero_ports_->read(v);
  }
  aero_loads(fc.air, coeff, geometry_, Vec3<T>(mass.cm_wrt_mrc_m.cast<T>()), out.aero_force_N,
             out.aero_moment_Nm);
}

std::vector<DmlModelRef> DmlBody::dml_models() const {
  std::vector<DmlModelRef> out;
  if (aero_) out.push_back(DmlModelRef{&*aero_, &aero_start_});
  out.push_back(DmlModelRef{&*inertia_, &inertia_start_});
  return out;
}

void DmlBody::prepare_run(VehicleRunState& run) const {
  if (const dml::Perturbation* p = run.perturbation(inertia_slot())) {
    std::vector<double> v = inertia_start_;
    inertia_->evaluate(v, *p);
    static_cast<DmlBodyScratch&>(*run.scratch).mass = inertia_ports_->read(v);
  }
}

const MassProperties<double>& DmlBody::mass_of(const VehicleRunState& run) const {
  if (!run.perturbation(inertia_slot())) return mass_;
  return *static_cast<const DmlBodyScratch&>(*run.scratch).mass;
}

std::unique_ptr<VehicleScratch> DmlBody::make_scratch() const {
  auto s = std::make_unique<DmlBodyScratch>();
  s->aero = aero_start_;
  return s;
}

template void DmlBody::compute(const FlightCondition<double>&, VehicleLoads<double>&) const;
template void DmlBody::compute(const FlightCondition<AD>&, VehicleLoads<AD>&) const;

}  // namespace gnomon::models
