// A vehicle file's events as a run sees them: their thresholds, delays and set values read
// from their sources at the vehicle's start, through the run's perturbations of its models.
#include <algorithm>

#include "models/vehicles/composed_vehicle.hpp"

namespace gnomon::models {

std::vector<std::vector<double>> ComposedVehicle::evaluate_at_start(
    const Perturbations& perturbations) const {
  std::vector<std::vector<double>> values(models_.size());
  std::vector<std::size_t> all = static_order_;
  all.insert(all.end(), order_.begin(), order_.end());
  // Static models come first and depend on static models only, so this is a dependency order.
  for (std::size_t m : all) {
    const BoundModel& bm = models_[m];
    std::vector<double>& v = values[m];
    v = bm.start;
    for (const Feed& f : bm.feeds) {
      if (f.source.kind == BoundSource::Kind::signal) continue;
      v[f.index] = start_value(f.source, &values) / f.si_factor;
    }
    evaluate_model(bm.model, v, m < perturbations.size() ? perturbations[m].get() : nullptr);
  }
  return values;
}

double ComposedVehicle::start_value(const BoundSource& s,
                                    const std::vector<std::vector<double>>* values) const {
  switch (s.kind) {
    case BoundSource::Kind::constant:
      return s.value_si;
    case BoundSource::Kind::parameter:
      return parameters_[s.index].initial_si;
    case BoundSource::Kind::state:
      return states_[s.index].initial_si;
    case BoundSource::Kind::model:
      return (values ? (*values)[s.model] : models_[s.model].loaded)[s.index] * s.si_factor;
    default:
      return 0.0;
  }
}

std::vector<VehicleEvent> ComposedVehicle::vehicle_events(
    const Perturbations& perturbations) const {
  // Unperturbed, the models as loaded (which the loader checked the numbers at).
  const bool perturbed = std::any_of(perturbations.begin(), perturbations.end(),
                                     [](const auto& p) { return p != nullptr; });
  std::vector<std::vector<double>> values;
  if (perturbed) values = evaluate_at_start(perturbations);
  const auto number = [&](const BoundSource& s) {
    return start_value(s, perturbed ? &values : nullptr);
  };
  std::vector<VehicleEvent> out;
  for (const Event& e : events_) {
    VehicleEvent ve;
    ve.name = e.name;
    const double threshold = number(e.threshold);
    if (e.has_trigger_g) {
      if (e.on_time) {
        ve.g = [threshold](double t, std::span<const double>) { return t - threshold; };
      } else {
        ve.g = [i = e.state, threshold](double, std::span<const double> x) {
          return x[i] - threshold;
        };
      }
      ve.direction = e.direction;
      ve.values_si.push_back(threshold);
    }
    ve.then = e.then;
    ve.then_delay_s = number(e.then_delay);
    ve.values_si.push_back(ve.then_delay_s);
    std::vector<double> set(e.changes.size());
    for (std::size_t k = 0; k < set.size(); ++k) {
      set[k] = number(e.changes[k].source);
    }
    ve.values_si.insert(ve.values_si.end(), set.begin(), set.end());
    ve.apply = [this, &e, set](double, std::span<double> x, std::span<double> p) {
      const std::vector<double> before(x.begin(), x.end());
      for (std::size_t k = 0; k < set.size(); ++k) {
        const Change& c = e.changes[k];
        (c.state ? x[c.index] : p[c.index]) = set[k];
      }
      return event_note(e, before, x, p);
    };
    out.push_back(std::move(ve));
  }
  return out;
}

}  // namespace gnomon::models
