// PID (3.5), MBL (3.9) and MBNL (3.12) on their own and in the closed loop.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aqua/body.hpp"
#include "aqua/closed_loop.hpp"
#include "aqua/controllers/model_based.hpp"
#include "aqua/controllers/pid.hpp"
#include "aqua/maneuvers.hpp"
#include "aqua/tracking_metrics.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"
#include "vehicle_maneuvers.hpp"

namespace {

using aqua::testing::surge_step;

using aqua::Matrix6;
using aqua::Vector6;
using std::numbers::pi;

aqua::ControllerInput input_at(double t) {
  aqua::ControllerInput in;
  in.t = t;
  in.eta << 1.0, -0.5, 0.2, 0.1, -0.05, 0.3;
  in.nu << 0.4, 0.02, -0.01, 0.03, 0.0, -0.02;
  in.reference.position << 1.2, -0.4, 0.1, 0.0, 0.0, 0.0;
  in.reference.velocity << 0.5, 0.0, 0.0, 0.0, 0.0, 0.0;
  return in;
}

// J₁ of (2.4) written out (zyx Euler angles), independently of body.cpp.
Eigen::Matrix3d rotation(double phi, double theta, double psi) {
  return (Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(PidController, ForceIsEquation35WithThePositionErrorsInTheBodyFrame) {
  const aqua::PidGains g = aqua::thesis_simulation_gains();
  const aqua::PidController pid(g);
  aqua::ControllerInput in = input_at(0.0);
  aqua::ControllerState s = pid.initial_state(in);
  const Vector6 f0 = pid.update(in, 0.0, s);

  const Vector6 e_s = in.reference.position - in.eta;
  const Vector6 e_v = in.reference.velocity - in.nu;
  Matrix6 to_body = Matrix6::Identity();
  to_body.topLeftCorner<3, 3>() = rotation(in.eta[3], in.eta[4], in.eta[5]).transpose();
  const Vector6 expected = g.Kd.cwiseProduct(e_v) + to_body * g.Kp.cwiseProduct(e_s);
  EXPECT_LT((f0 - expected).norm(), 1e-12 * expected.norm());
}

TEST(PidController, IntegralIsExactForAnErrorLinearInTime) {
  aqua::PidGains g;
  g.KI << 1, 2, 3, 4, 5, 6;
  const aqua::PidController pid(g);
  // e_s(t) = e0 + k t with the vehicle level and heading north: ∫ e_s = e0 t + k t²/2.
  aqua::ControllerInput in;
  const Vector6 e0 = (Vector6() << 0.1, -0.2, 0.3, 0.01, -0.02, 0.03).finished();
  const Vector6 k = (Vector6() << 0.5, 0.1, -0.2, 0.02, 0.01, -0.01).finished();
  in.reference.position = e0;
  aqua::ControllerState s = pid.initial_state(in);
  Vector6 f = pid.update(in, 0.0, s);
  const double dt = 0.05;
  for (int n = 1; n <= 40; ++n) {
    in.t = n * dt;
    in.reference.position = e0 + k * in.t;
    f = pid.update(in, dt, s);
  }
  const double t = in.t;
  const Vector6 expected = g.KI.cwiseProduct(e0 * t + 0.5 * k * t * t);
  EXPECT_LT((f - expected).norm(), 1e-12 * expected.norm());
}

TEST(PidController, YawErrorIsWrappedTheShortWayRound) {
  Vector6 reference = Vector6::Zero(), eta = Vector6::Zero();
  reference[5] = pi - 0.1;
  eta[5] = -pi + 0.1;
  EXPECT_NEAR(aqua::position_error(reference, eta)[5], -0.2, 1e-12);
  reference[3] = -3.0;
  eta[3] = 3.0;
  EXPECT_NEAR(aqua::position_error(reference, eta)[3], 2.0 * pi - 6.0, 1e-12);
}

TEST(PidController, RejectsNegativeOrNonFiniteGains) {
  aqua::PidGains g = aqua::thesis_simulation_gains();
  g.Kp[4] = -1.0;
  try {
    aqua::PidController pid(g);
    FAIL() << "accepted a negative gain";
  } catch (const floquet::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Kp[4]"), std::string::npos) << e.what();
  }
  g = aqua::thesis_simulation_gains();
  g.KI[0] = std::nan("");
  EXPECT_THROW(aqua::PidController{g}, floquet::InputError);
}

TEST(ModelBasedController, MbnlAndMblAgreeWhenTheVehicleIsOnItsReference) {
  const aqua::VehicleParameters p;
  const aqua::PidGains g = aqua::thesis_simulation_gains();
  const aqua::ModelBasedController mbl(p, g, aqua::ModelBasedForm::linearizing);
  const aqua::ModelBasedController mbnl(p, g, aqua::ModelBasedForm::nonlinear);
  aqua::ControllerInput in = input_at(0.0);
  in.reference.velocity << 0.45, 0.05, -0.02, 0.1, -0.03, 0.02;
  in.reference.acceleration << 0.1, 0.0, 0.02, -0.3, 0.0, 0.05;
  const Vector6 before = mbl.model_force(in) - mbnl.model_force(in);
  EXPECT_GT(before.norm(), 1e-3);  // they differ off the reference …
  in.nu = in.reference.velocity;
  const Vector6 on = mbl.model_force(in) - mbnl.model_force(in);
  EXPECT_LT(on.norm(), 1e-14);  // … and agree on it
  // M v̇_d + C(v)v + D(v)v + g + b, term by term.
  const Vector6& v = in.nu;
  const Vector6 expected = aqua::mass_matrix(p.body) * in.reference.acceleration +
                           aqua::coriolis_matrix(p.body, v) * v +
                           aqua::damping_matrix(p.body, v) * v + aqua::restoring_forces(p, in.eta);
  EXPECT_LT((mbl.model_force(in) - expected).norm(), 1e-14);
  EXPECT_EQ(mbl.name(), "mbl");
  EXPECT_EQ(mbnl.name(), "mbnl");
}

// On the ideal-force vehicle MBL cancels (2.6)'s nonlinear terms exactly, so the surge error
// obeys (3.10): M₁₁ ë + K_d ė + K_p e + K_I ∫e = 0 (a surge-only motion has C(ν)ν = 0). Its
// solution here is integrated independently (RK4 on the 3-state linear system).
TEST(ModelBasedController, MblOnTheIdealForceVehicleFollowsTheLinearErrorDynamics310) {
  const aqua::VehicleParameters p;
  const aqua::PidGains g = aqua::thesis_simulation_gains();
  const aqua::ModelBasedController mbl(p, g, aqua::ModelBasedForm::linearizing);
  aqua::ClosedLoopOptions o;
  o.ideal_force = true;
  o.update_interval = 0.001;  // a near-continuous controller: the zero-order hold error is O(dt)
  o.simulation.output_interval = 0.1;
  const aqua::Maneuver m = surge_step(0.3, 0.5, 6.0);
  const aqua::ClosedLoopResult r = aqua::run_closed_loop(p, mbl, m, o);
  ASSERT_EQ(r.status, floquet::Status::converged);

  const double mass = aqua::mass_matrix(p.body)(0, 0);
  Eigen::Matrix3d A;  // (∫e, e, ė)' = A (∫e, e, ė)
  A << 0, 1, 0, 0, 0, 1, -g.KI[0] / mass, -g.Kp[0] / mass, -g.Kd[0] / mass;
  Eigen::Vector3d z(0.0, 0.0, 0.2);
  double t = 0.0, largest = 0.0;
  const double h = 1e-4;
  for (const aqua::TrajectorySample& s : r.simulation.samples) {
    while (t < s.t - 1e-12) {
      const Eigen::Vector3d k1 = A * z, k2 = A * (z + 0.5 * h * k1), k3 = A * (z + 0.5 * h * k2),
                            k4 = A * (z + h * k3);
      z += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      t += h;
    }
    largest = std::max(largest, std::abs(aqua::surge_speed(s.x) - (0.5 - z[2])));
    EXPECT_LT(std::abs(s.x[aqua::state_index::v]), 1e-12);
  }
  EXPECT_LT(largest, 2e-4);  // of a 0.2 m/s step
}

}  // namespace

namespace {

// The full vehicle (paddles, reverse model on the force map) under PID and MBNL with the gains
// retuned for this model: the surge step settles at 0.5 m/s with the heading held.
TEST(ClosedLoop, SurgeStepThroughThePaddlesSettlesWithTheHeadingHeld) {
  const aqua::VehicleParameters p;
  const aqua::PaddleForceMap map(p);
  const aqua::PidGains g = aqua::aqua_model_gains();
  const aqua::PidController pid(g);
  const aqua::ModelBasedController mbnl(p, g, aqua::ModelBasedForm::nonlinear);
  for (const aqua::Controller* c :
       {static_cast<const aqua::Controller*>(&pid), static_cast<const aqua::Controller*>(&mbnl)}) {
    aqua::ClosedLoopOptions o;
    o.simulation.output_interval = 0.05;
    const aqua::ClosedLoopResult r =
        aqua::run_closed_loop(p, map, *c, surge_step(0.3, 0.5, 30.0), o);
    double mean = 0.0, psi_max = 0.0;
    int n = 0;
    for (const aqua::TrajectorySample& s : r.simulation.samples) {
      psi_max = std::max(psi_max, std::abs(s.x[aqua::state_index::yaw]));
      if (s.t >= 25.0) mean += aqua::surge_speed(s.x), ++n;
    }
    mean /= n;
    std::printf("%s: %s; mean u over [25, 30] s %.4f m/s, max |psi| %.3g rad\n", c->name().c_str(),
                r.brief_report().c_str(), mean, psi_max);
    EXPECT_NEAR(mean, 0.5, 0.01) << c->name();
    EXPECT_LT(psi_max, 0.1) << c->name();
    EXPECT_EQ(r.updates.size(), 600u);  // at 0, 0.05, …, 29.95 s
  }
}

}  // namespace

namespace {

// The sideways current of §4.3.4 under the PID through the paddles. Holding the track asks for a
// yaw moment; the thesis's minimum-norm allocation makes it by lowering one side's thrust until
// a paddle turns backwards, and the flipping paddles roll the vehicle over (heading lost). With
// the thrust floor (gait.min_thrust_share, default 0.25) the yaw moment is limited instead: the
// heading stays within 1 rad and the speed comes back into its band after the current.
TEST(ClosedLoop, SidewaysCurrentUnderPidKeepsTheHeadingWhenThePaddlesKeepThrustingForward) {
  for (const double share : {0.25, 0.0}) {
    aqua::VehicleParameters p;
    p.gait.min_thrust_share = share;
    const aqua::PaddleForceMap map(p);
    const aqua::PidController pid(aqua::aqua_model_gains());
    const aqua::Maneuver m = aqua::make_maneuver("surge-current", p);
    const aqua::ClosedLoopResult r = aqua::run_closed_loop(p, map, pid, m, {});
    const aqua::TrackingMetrics t = aqua::tracking_metrics(r, m);
    std::printf(
        "share %.2f: peak deviation %.4f m/s, recovery %.2f s, max heading error %.3f rad\n", share,
        t.peak_deviation.value_or(-1.0), t.recovery_time.value_or(-1.0), t.max_heading_error);
    if (share > 0.0) {
      EXPECT_LT(t.max_heading_error, 1.0);
      EXPECT_LT(t.peak_deviation.value_or(1.0), 0.15);
      EXPECT_TRUE(t.recovery_time.has_value());
    }
    // share 0 (the thesis's allocation) is printed only: the run diverges (heading lost, 3.05 rad
    // measured), and diverging runs change with rounding-sized differences.
  }
}

// The reason for aqua_model_gains(): from a perturbed start (φ, θ, ψ, Y, Z = 0.05) the surge step
// under Table 4-2's gains loses its attitude through the paddles, under the retuned gains it
// keeps it within the perturbation and settles.
TEST(ClosedLoop, Table42GainsLoseTheAttitudeThroughThePaddlesTheRetunedGainsHoldIt) {
  const aqua::VehicleParameters p;
  const aqua::PaddleForceMap map(p);
  aqua::Maneuver m = surge_step(0.3, 0.5, 30.0);
  m.initial.eta << 0.0, 0.05, 0.05, 0.05, 0.05, 0.05;
  const auto attitude = [&](const aqua::PidGains& g, double* late) {
    const aqua::PidController pid(g);
    const aqua::ClosedLoopResult r = aqua::run_closed_loop(p, map, pid, m, {});
    double all = 0.0;
    *late = 0.0;
    for (const aqua::TrajectorySample& s : r.simulation.samples) {
      const double e = aqua::euler_angles(s.x).cwiseAbs().maxCoeff();
      all = std::max(all, e);
      if (s.t > 20.0) *late = std::max(*late, e);
    }
    return all;
  };
  double late = 0.0;
  EXPECT_GT(attitude(aqua::thesis_simulation_gains(), &late), 0.5);  // measured 12.4 rad
  EXPECT_LT(attitude(aqua::aqua_model_gains(), &late), 0.06);        // measured 0.050
  EXPECT_LT(late, 0.03);                                             // measured 0.024
}

}  // namespace

namespace {

// A current whose edges fall on update instants (5 s and 10 s at 0.05 s updates) does not add
// updates: one every interval from 0 to the end, each at its own time.
TEST(ClosedLoop, CurrentEdgesOnUpdateInstantsDoNotRepeatAnUpdate) {
  const aqua::VehicleParameters p;
  const aqua::PidController pid(aqua::aqua_model_gains());
  aqua::Maneuver m = surge_step(0.5, 0.5, 12.0);
  m.current.speed = 0.2;
  m.current.direction = 0.25 * pi;
  m.current.start = 5.0;
  m.current.end = 10.0;
  aqua::ClosedLoopOptions o;
  o.ideal_force = true;
  o.simulation.output_interval = 0.1;
  const aqua::ClosedLoopResult r = aqua::run_closed_loop(p, pid, m, o);
  ASSERT_EQ(r.updates.size(), 240u);
  for (std::size_t k = 1; k < r.updates.size(); ++k)
    EXPECT_NEAR(r.updates[k].input.t - r.updates[k - 1].input.t, 0.05, 1e-9) << k;
}

}  // namespace

namespace {

// Commands nothing at the first update, then a constant forward force: a controller starting
// from rest on its reference.
class ForwardAfterFirstUpdate final : public aqua::Controller {
 public:
  explicit ForwardAfterFirstUpdate(double force) : force_(force) {}
  std::string name() const override { return "forward"; }
  aqua::ControllerState initial_state(const aqua::ControllerInput&) const override { return {}; }
  Vector6 update(const aqua::ControllerInput& input, double,
                 aqua::ControllerState&) const override {
    Vector6 f = Vector6::Zero();
    if (input.t > 0.0) f[0] = force_;
    return f;
  }

 private:
  double force_;
};

// From rest, a zero command and then 4.5 N forward: the paddles start at the cruise offset, so the
// vehicle moves forward at once. When the zero command chose the offset 166°, the swing back to
// 90° at the second update drove it backwards to −0.16 m/s, and it was still at −0.095 m/s
// after 1 s (now +0.237 m/s; the same force from the first update: +0.33 m/s).
TEST(ClosedLoop, AZeroCommandAtRestLeavesThePaddlesWhereTheyDriveForward) {
  const aqua::VehicleParameters p;
  const aqua::PaddleForceMap map(p);
  const ForwardAfterFirstUpdate forward(4.5);
  aqua::ClosedLoopOptions o;
  o.duration = 1.0;
  o.simulation.output_interval = 0.05;
  const aqua::ClosedLoopResult r =
      aqua::run_closed_loop(p, map, forward, aqua::make_maneuver("surge-sine", p), o);
  EXPECT_NEAR(r.updates.front().gait[0].offset, 0.5 * pi, 1e-3);
  double slowest = 0.0;
  for (const aqua::TrajectorySample& s : r.simulation.samples)
    slowest = std::min(slowest, aqua::surge_speed(s.x));
  EXPECT_GT(slowest, -0.01);
  EXPECT_GT(aqua::surge_speed(r.simulation.samples.back().x), 0.2);  // 0.237 measured
}

}  // namespace
