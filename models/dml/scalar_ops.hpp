#pragma once
// The few operations the evaluator needs, for double and for gnomon::AD. AD derivatives are
// formed by the chain rule here rather than through Eigen's AutoDiff overloads, which lack
// atan and others; non-smooth operations pass the derivative of the branch the value selects.
#include <cmath>

#include "core/scalar.hpp"

namespace gnomon::dml::detail {

template <class T>
struct ScalarOps;

template <>
struct ScalarOps<double> {
  struct Context {};
  static double constant(double v, const Context&) { return v; }
  // f(x) where f'(x) = slope
  static double chain(const double&, double fx, double) { return fx; }
  static double chain2(const double&, const double&, double f, double, double) { return f; }
};

template <>
struct ScalarOps<AD> {
  struct Context {
    Eigen::Index size = 0;  // derivative length shared by every value of one evaluation
  };
  static AD constant(double v, const Context& c) { return AD(v, Derivatives::Zero(c.size)); }
  static AD chain(const AD& x, double fx, double slope) { return AD(fx, slope * x.derivatives()); }
  // f(x, y) with partials fx, fy
  static AD chain2(const AD& x, const AD& y, double f, double fx, double fy) {
    return AD(f, fx * x.derivatives() + fy * y.derivatives());
  }
};

}  // namespace gnomon::dml::detail
