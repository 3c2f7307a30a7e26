#pragma once
// The trim's share of the gradient by DAVE-ML parameters (docs/adjoint.md, "Trimmed cases").
// The trim solves R(z, p) = 0 for its unknowns z: the level trim's (pitch, its two controls),
// or the steady-flight trim's (attitude, controls, a freed airspeed or flight-path angle), with
// as many equations or more (R_z of full column rank at a root). The run starts from the state
// and run parameters z gives, so with dz/dp = -(R_z^T R_z)^-1 R_z^T R_p (-R_z^-1 R_p when
// square)
//   dJ/dp = dJ/dp|_z - (R_z (R_z^T R_z)^-1 dJ/dz)^T R_p,
// one small least-squares solve for every parameter. dJ/dz is the adjoint's own gradient by z,
// taken as case parameters whose perturbed scenarios are the nominal at z +- h (not re-trimmed).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "adjoint/problem.hpp"

namespace gnomon::adjoint {

// The number of the trim's unknowns (the problem must trim: Scenario::trim or steady_trim).
std::size_t trim_unknowns(const GradientProblem& problem);

// A copy of `problem` with the trim's unknowns appended as case parameters after its own names
// ("trim:pitch", "trim:CONTROL", ...): the gradient's last trim_unknowns components are dJ/dz.
GradientProblem with_trim_unknowns(const GradientProblem& problem);

// By name: 1 for the DAVE-ML parameters the residual at the trim's solution can depend on,
// found by a tap on one evaluation there: every variable, and the table points some lookup at
// the trim point touched (a table with no lookup recorded counts whole). Every other point's
// dR/dp is exactly zero: the residual never reads it.
std::vector<std::uint8_t> read_by_trim(const GradientProblem& problem);

// grad[j] -= (R_z (R_z^T R_z)^-1 dj_dz)^T dR/dp_j for every DAVE-ML parameter j of `problem`
// (by name) read_by_trim finds; dj_dz and grad in the objective's unit. R_z is the level trim's
// AD Jacobian or the steady trim's central differences at the solution; R_p central
// differences of the residual with the parameter's offset +-step (the residual is zero for a
// point the trim point does not read).
void add_trim_term(const GradientProblem& problem, std::span<const double> dj_dz,
                   std::span<double> grad);

}  // namespace gnomon::adjoint
