#pragma once
// Loaded vehicles kept by their configuration, for studies that build many scenarios of one case
// (Monte Carlo): a scenario whose vehicle configuration equals an earlier one shares that loaded,
// const vehicle instead of reading its model files again. Dispersing the initial state or an
// event leaves the configuration alone, so a batch loads the vehicle once, not once per run.
// Safe to share between threads.
#include <memory>
#include <mutex>
#include <utility>
#include <vector>

#include "models/vehicles/composed_vehicle.hpp"

namespace gnomon::runner {

class VehicleCache {
 public:
  // The vehicle for `config`, loaded now (and kept, up to a few configurations) unless an equal
  // configuration was loaded before. Throws what the vehicle's constructor throws.
  template <class Vehicle, class Config>
  std::shared_ptr<const Vehicle> get(const Config& config) {
    auto& list = entries(static_cast<const Config*>(nullptr));
    {
      const std::lock_guard lock(mutex_);
      for (const auto& [c, v] : list) {
        if (c == config) return v;
      }
    }
    auto loaded = std::make_shared<const Vehicle>(config);
    const std::lock_guard lock(mutex_);
    if (list.size() < kMaxEntries) list.emplace_back(config, loaded);
    return loaded;
  }

 private:
  // A dispersed vehicle parameter makes every run's configuration new: keep memory bounded.
  static constexpr std::size_t kMaxEntries = 4;
  template <class C, class V>
  using List = std::vector<std::pair<C, std::shared_ptr<const V>>>;
  List<models::ComposedVehicleSpec, models::ComposedVehicle>& entries(
      const models::ComposedVehicleSpec*) {
    return composed_;
  }
  std::mutex mutex_;
  List<models::ComposedVehicleSpec, models::ComposedVehicle> composed_;
};

}  // namespace gnomon::runner
