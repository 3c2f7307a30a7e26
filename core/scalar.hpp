#pragma once
// The scalar types every model is instantiated for: double for simulation, and a forward-mode
// AutoDiff scalar so the same right-hand side yields exact Jacobians.
// Eigen/Dense must come first: the AutoDiff module does not include the core it depends on.
#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

namespace gnomon {

// At most this many derivative directions, held in place: with Eigen's default VectorXd every
// AutoDiff operation allocates, which made the exact Jacobian 4x slower than finite differences.
// Jacobians wider than this are taken in slices of columns (models/eom/system.cpp).
inline constexpr int kMaxDerivatives = 32;
using Derivatives = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDerivatives, 1>;
using AD = Eigen::AutoDiffScalar<Derivatives>;

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Vec4 = Eigen::Matrix<T, 4, 1>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;

// The plain value of a scalar, whichever type it is.
inline double value_of(double x) {
  return x;
}
inline double value_of(const AD& x) {
  return x.value();
}

// Replaces a scalar's value and keeps its derivatives.
inline void set_value(double& x, double value) {
  x = value;
}
inline void set_value(AD& x, double value) {
  x.value() = value;
}

// A constant with an explicit zero derivative vector of size n. Eigen's AutoDiff asserts when an
// expression built only from derivative-free (size 0) scalars meets a seeded one, so constants
// mixed into seeded computations are safest created this way.
inline AD ad_constant(double value, Eigen::Index n) {
  return AD(value, Derivatives::Zero(n));
}

}  // namespace gnomon
