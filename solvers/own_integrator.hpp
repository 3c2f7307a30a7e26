#pragma once
// What Gnomon's own integrators (radau5, erk-compensated) share beyond their steps: the stop
// time, advance() and step() around the method's take_step(), root location on the method's
// continuous extension, output, the quaternion's drift, and the guarded calls into the system
// that turn a model's failure into a one-line SolverError naming the method and the time.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "solvers/integrator.hpp"
#include "solvers/radau5_roots.hpp"

namespace gnomon::solvers {

class OwnIntegrator : public Integrator {
 public:
  std::string name() const override { return name_; }
  void initialize(double t0, std::span<const double> y0) override;
  void reinitialize(double t, std::span<const double> y) override;
  void set_stop_time(double t_stop) override;
  IntegratorStats stats() const override { return stats_; }
  AdvanceResult advance(double t_out, std::span<double> y_out) override;
  AdvanceResult step(std::span<double> y_out) override;
  void dense_output(double t, std::span<double> y_out) override;

 protected:
  // Checks what every method needs of the options and the system.
  OwnIntegrator(std::string name, const IntegratorOptions& options, const OdeSystem& system);

  // The method's state for a (re)start at t with y: calls start(t, y) first. All history is
  // discarded; the stop time has been cleared on a reinitialize.
  virtual void restart(double t, std::span<const double> y) = 0;
  // One accepted step from t_ (never past the stop time, if set): y_ and t_ move to its end.
  virtual void take_step() = 0;
  // The state at t within the last step from the method's continuous extension; y_ at t_ (and
  // before the first step).
  virtual void interpolate(double t, Eigen::VectorXd& y) = 0;

  // Sets t_, the cursor and y_ at a (re)start and the root functions' signs there.
  void start(double t, std::span<const double> y);
  bool has_stop() const { return has_stop_; }
  double stop_time() const { return t_stop_; }

  // Hairer & Wanner's starting step for a method of this order (Solving ODEs I, II.4), from
  // y_ and f0 = f(t_, y_), in the RMS norm weighted by 1 / scale; one right-hand side.
  double starting_step(const Eigen::VectorXd& f0, const Eigen::VectorXd& scale, int order);

  // Guarded calls: a model's exception becomes a SolverError; a status is returned (call_rhs)
  // or, where no step can be retried, any failure is fatal (eval_rhs).
  int call_rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f);
  SolverError rhs_failure(double t, int flag) const;
  void eval_rhs(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f, const char* what);
  SolverError error(const std::string& what) const { return SolverError(name_ + ": " + what); }
  static std::string fmt(double x);

  IntegratorOptions opt_;
  OdeSystem sys_;
  int n_;
  double t_ = 0.0;         // end of the last accepted step
  double t_cursor_ = 0.0;  // last time returned or searched for roots
  Eigen::VectorXd y_;
  IntegratorStats stats_;

 private:
  void check_call(const char* what, std::span<double> y_out) const;
  AdvanceResult finish_step(std::span<double> y_out);
  AdvanceResult finish_at(double t, std::span<double> y_out);
  AdvanceResult finish_at_root(const radau5::RootHit& hit, std::span<double> y_out);
  std::optional<radau5::RootHit> find_root(double b);
  void eval_roots(double t, const Eigen::VectorXd& y, std::span<double> g);
  void track_quaternion(std::span<const double> y);

  std::string name_;
  bool initialized_ = false;
  bool has_stop_ = false;
  double t_stop_ = 0.0;
  Eigen::VectorXd out_, root_state_, start_y_, start_f_;
  std::vector<double> g_cursor_, g_end_;
};

}  // namespace gnomon::solvers
