#include "scenario/vehicle_builders.hpp"

#include <filesystem>
#include <sstream>
#include <type_traits>
#include <variant>

#include "models/dml/model.hpp"
#include "models/vehicles/dml_port.hpp"

namespace gnomon::runner {
namespace fs = std::filesystem;

std::string resolve_model_path(const CaseFile& cf, const std::string& name) {
  std::error_code ec;
  const fs::path p(name);
  if (p.is_absolute()) return name;
  const fs::path beside = fs::path(cf.directory()) / p;
  if (!cf.directory().empty() && fs::is_regular_file(beside, ec)) return beside.string();
  return (fs::path(data_dir()) / "models" / "data" / p).string();
}

// "VARIABLE VALUE" entries, checked against the model so a bad one is reported at its line.
std::vector<std::pair<std::string, double>> read_overrides(const CaseFile& cf,
                                                           const std::string& key,
                                                           const std::string& model_path) {
  std::vector<std::pair<std::string, double>> out;
  const auto entries = cf.all("vehicle", key);
  if (entries.empty()) return out;
  const dml::Model model = dml::Model::load(model_path);
  for (const CaseEntry* e : entries) {
    std::istringstream ss(e->value);
    std::string var, num, extra;
    ss >> var >> num;
    if (var.empty() || num.empty() || (ss >> extra)) {
      cf.fail(*e, "expected 'VARIABLE VALUE' (value in the model's own units)");
    }
    auto x = parse_number(num);
    if (!x) cf.fail(*e, "\"" + num + "\" is not a finite number");
    // In the model's own units: no SI conversion is needed (a gain in deg_ft is fine).
    const auto index = models::find_variable(model, var);
    if (!index) cf.fail(*e, model_path + " has no variable \"" + var + "\"");
    if (!model.variables()[*index].is_input) {
      cf.fail(*e, "\"" + var + "\" is computed by " + model_path + ", not a constant");
    }
    out.emplace_back(var, *x);
  }
  return out;
}

models::Perturbations dml_perturbations(const CaseSpec& spec, const models::Vehicle& vehicle) {
  if (spec.dml_settings.empty()) return {};
  try {
    return make_perturbations(vehicle, spec.dml_settings);
  } catch (const std::invalid_argument& e) {
    throw CaseError(spec.path + ": " + e.what());
  }
}

void refuse_removed_vehicle_type(const CaseFile& cf) {
  for (const CaseEntry* e : cf.all("vehicle", "type")) {
    if (e->value == "f16") {
      cf.fail(*e,
              "the compiled F-16 (type = f16) is gone; use file = vehicles/f16.vehicle "
              "(f16_cross_track.vehicle for case 13.4, f16_gnc.vehicle for 15 and 16; "
              "docs/vehicle-file.md)");
    }
  }
}

VehicleSpec read_vehicle(const CaseFile& cf, const std::string& /*id*/,
                         const eom::InitialCondition& /*initial*/) {
  if (cf.text("vehicle", "file")) return read_file_vehicle(cf);
  const auto given = cf.text("vehicle", "type");
  if (!given) {
    for (const CaseSection& s : cf.sections()) {
      if (s.section == "vehicle") cf.fail(s, "needs file = vehicles/NAME.vehicle");
    }
    throw CaseError(cf.path() + ": no [vehicle] section");
  }
  const std::string type = *given;
  for (const CaseEntry* e : cf.all("vehicle", "type")) {
    if (type == "file") cf.fail(*e, "type = file needs file = vehicles/NAME.vehicle");
    cf.fail(*e, "unknown vehicle type \"" + type + "\" (known: file)");
  }
  throw CaseError(cf.path() + ": [vehicle]: no type");
}

void build_vehicle(const CaseSpec& spec, simulator::Scenario& sc, VehicleCache* cache) {
  std::visit([&](const auto& v) { build_file_vehicle(spec, v, sc, cache); }, spec.vehicle);
}

}  // namespace gnomon::runner
