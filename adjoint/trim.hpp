#pragma once
// The level trim's share of the gradient by DAVE-ML parameters (docs/adjoint.md, "Trimmed
// cases"). The trim solves R(z, p) = 0 for z = (pitch, its two controls); the run starts from
// the state and run parameters z gives, so with dz/dp = -R_z^-1 R_p
//   dJ/dp = dJ/dp|_z - (R_z^-T dJ/dz)^T R_p,
// one 3 x 3 solve for every parameter. dJ/dz is the adjoint's own gradient by z, taken as three
// case parameters whose perturbed scenarios are the nominal at z +- h (not re-trimmed).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "adjoint/problem.hpp"

namespace gnomon::adjoint {

inline constexpr std::size_t kTrimUnknowns = 3;

// A copy of `problem` with the trim's unknowns appended as case parameters after its own names
// ("trim:pitch", "trim:CONTROL"): the gradient's last kTrimUnknowns components are dJ/dz. The
// problem must trim (Scenario::trim).
GradientProblem with_trim_unknowns(const GradientProblem& problem);

// By name: 1 for the DAVE-ML parameters the residual at the trim's solution can depend on,
// found by a tap on one evaluation there: every variable, and the table points some lookup at
// the trim point touched (a table with no lookup recorded counts whole). Every other point's
// dR/dp is exactly zero: the residual never reads it.
std::vector<std::uint8_t> read_by_trim(const GradientProblem& problem);

// grad[j] -= (R_z^-T dj_dz)^T dR/dp_j for every DAVE-ML parameter j of `problem` (by name)
// read_by_trim finds;
// dj_dz and grad in the objective's unit. R_z is the trim's AD Jacobian at its solution, R_p
// central differences of the residual with the offset +-h (the residual is linear in a table
// point through the interpolation weights, and zero for a point the trim point does not read).
void add_trim_term(const GradientProblem& problem, std::span<const double> dj_dz,
                   std::span<double> grad);

}  // namespace gnomon::adjoint
