// The classical n-pass computation: each column of Φ(t1, t0) integrated separately from a unit
// vector with an adaptive Runge–Kutta–Fehlberg 7(8) pair (Boost.Odeint). With one step over the
// period this is the textbook ode45-per-column method; with several steps it becomes multiple
// shooting, whose factors the periodic Schur form can use.
#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "floquet/errors.hpp"
#include "step_rule_implementations.hpp"

namespace floquet {
namespace {

using State = std::vector<double>;

class NpassStepper final : public Stepper {
 public:
  NpassStepper(const PeriodicMatrix& A, const StepRuleOptions& options)
      : A_(A), options_(options), norm_bound_(A.norm_bound()) {
    if (!(options.relative_tolerance > 0.0) || !(options.absolute_tolerance > 0.0))
      throw InputError("", "tolerance", "npass tolerances must be > 0");
  }

  using Stepper::step;
  double step(double t0, double t1, Eigen::MatrixXd& transition,
              StepWorkspace& workspace) const override {
    (void)workspace;
    namespace odeint = boost::numeric::odeint;
    const Eigen::Index n = A_.rows();
    const double h = t1 - t0;
    Eigen::MatrixXd At;
    auto rhs = [&](const State& x, State& dxdt, double t) {
      // Stages at the step's end see A from the left: a step ends at a breakpoint, where a
      // right-continuous piecewise-constant A already takes the next segment's value.
      A_.evaluate(t < t1 ? t : std::nextafter(t1, t0), At);
      Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
      Eigen::Map<Eigen::VectorXd> dv(dxdt.data(), n);
      dv.noalias() = At * xv;
    };
    transition.resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {
      State x(static_cast<std::size_t>(n), 0.0);
      x[static_cast<std::size_t>(j)] = 1.0;
      auto stepper =
          odeint::make_controlled(options_.absolute_tolerance, options_.relative_tolerance,
                                  odeint::runge_kutta_fehlberg78<State>());
      odeint::integrate_adaptive(stepper, rhs, x, t0, t1, h / 8.0);
      for (Eigen::Index i = 0; i < n; ++i)
        transition(i, j) = x[static_cast<std::size_t>(i)];
    }
    return h * norm_bound_;
  }

 private:
  const PeriodicMatrix& A_;
  StepRuleOptions options_;
  double norm_bound_;
};

}  // namespace

std::unique_ptr<Stepper> make_npass_stepper(const PeriodicMatrix& A,
                                            const StepRuleOptions& options) {
  return std::make_unique<NpassStepper>(A, options);
}

}  // namespace floquet
