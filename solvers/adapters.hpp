#pragma once
// The family factories the registry (registry.cpp) points at. Everyone else builds an
// integrator through make_integrator, which checks the options against the method's
// capabilities first.
#include <memory>

#include "solvers/integrator.hpp"

namespace gnomon::solvers {

// CVODE, BDF (cvode-bdf) or Adams-Moulton (cvode-adams), Newton on the chosen linear solver.
std::unique_ptr<Integrator> make_cvode_integrator(const IntegratorOptions& options,
                                                  const OdeSystem& system);
// ARKODE: ERKStep (arkode-erk) or ARKStep with an ESDIRK table (arkode-esdirk).
std::unique_ptr<Integrator> make_arkode_integrator(const IntegratorOptions& options,
                                                   const OdeSystem& system);
// IDA on the ODE posed as an index-1 DAE (ida_dae.hpp).
std::unique_ptr<Integrator> make_ida_integrator(const IntegratorOptions& options,
                                                const OdeSystem& system);
// Gnomon's own 3-stage Radau IIA.
std::unique_ptr<Integrator> make_radau5_integrator(const IntegratorOptions& options,
                                                   const OdeSystem& system);
// Gnomon's own explicit Runge-Kutta on an ARKODE ERK table, with compensated summation.
std::unique_ptr<Integrator> make_erk_compensated_integrator(const IntegratorOptions& options,
                                                            const OdeSystem& system);

}  // namespace gnomon::solvers
