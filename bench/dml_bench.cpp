// One full F16_aero evaluation (every variable, all 18 tables), in double and with AD
// derivatives sized for the 9 aero inputs; and the generated large database
// (models/dml/tools/gen_large_dml.py: ~360 variables, 170 tables, 25 shots with internal
// values): load + compile + check, and one full evaluation.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

#include "models/dml/model.hpp"

namespace {

using gnomon::AD;
using gnomon::dml::Model;

const char* const kInputs[] = {"vt", "alpha", "beta", "p", "q", "r", "el", "ail", "rdr"};
const double kValues[] = {500.0, 7.3, -3.1, 0.1, -0.05, 0.02, -4.2, 3.3, -7.7};

const Model& f16_aero() {
  static const Model model = Model::load(std::string(GNOMON_DML_DATA_DIR) + "/F16_aero.dml");
  return model;
}

void F16AeroDouble(benchmark::State& state) {
  const Model& m = f16_aero();
  std::vector<double> v = m.initial_values<double>();
  std::vector<std::size_t> in;
  for (const char* id : kInputs) in.push_back(m.index(id));
  const std::size_t cz = m.index("cz");
  double alpha = kValues[1];
  for (auto _ : state) {
    for (std::size_t k = 0; k < in.size(); ++k) v[in[k]] = kValues[k];
    // A moving input, so the interval search is not trivially predicted.
    alpha = alpha > 40.0 ? -8.0 : alpha + 0.37;
    v[in[1]] = alpha;
    m.evaluate(v);
    benchmark::DoNotOptimize(v[cz]);
  }
}
BENCHMARK(F16AeroDouble);

void F16AeroAD(benchmark::State& state) {
  const Model& m = f16_aero();
  std::vector<AD> v = m.initial_values<AD>();
  const auto n = static_cast<Eigen::Index>(std::size(kInputs));
  std::vector<std::size_t> in;
  for (const char* id : kInputs) in.push_back(m.index(id));
  const std::size_t cz = m.index("cz");
  for (auto _ : state) {
    for (Eigen::Index k = 0; k < n; ++k) {
      v[in[k]] = AD(kValues[k], static_cast<int>(n), static_cast<int>(k));
    }
    m.evaluate(v);
    benchmark::DoNotOptimize(v[cz].derivatives().data());
  }
}
BENCHMARK(F16AeroAD);

// Generated once per run into the temp folder, under a name of this process's own (two benches
// running at once, a docs check beside a developer's run, must not read each other's half
// file), and removed at exit.
struct GeneratedModel {
  std::string path;
  GeneratedModel()
      : path((std::filesystem::temp_directory_path() /
              ("gnomon_dml_bench_large_" + std::to_string(::getpid()) + ".dml"))
                 .string()) {
    const std::string command =
        std::string("/usr/bin/python3 ") + GNOMON_DML_GENERATOR + " " + path;
    if (std::system(command.c_str()) != 0) std::fprintf(stderr, "%s failed\n", command.c_str());
  }
  ~GeneratedModel() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
  GeneratedModel(const GeneratedModel&) = delete;
  GeneratedModel& operator=(const GeneratedModel&) = delete;
};

const std::string& large_model_path() {
  static const GeneratedModel model;
  return model.path;
}

void LargeLoadCompileCheck(benchmark::State& state) {
  const std::string& path = large_model_path();
  for (auto _ : state) {
    const Model m = Model::load(path);
    const auto shots = m.run_check_cases();
    benchmark::DoNotOptimize(shots.data());
  }
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}
BENCHMARK(LargeLoadCompileCheck)->Unit(benchmark::kMillisecond);

void LargeEvaluate(benchmark::State& state) {
  static const Model m = Model::load(large_model_path());
  std::vector<double> v = m.initial_values<double>();
  const std::size_t ia = m.index("alpha"), im = m.index("mach");
  v[m.index("beta")] = 3.0;
  v[m.index("de")] = -2.0;
  v[m.index("q")] = 0.1;
  double alpha = -10.0;
  for (auto _ : state) {
    alpha = alpha > 40.0 ? -10.0 : alpha + 0.37;
    v[ia] = alpha;
    v[im] = 0.1 + (alpha + 10.0) / 50.0;
    m.evaluate(v);
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(LargeEvaluate);

}  // namespace
