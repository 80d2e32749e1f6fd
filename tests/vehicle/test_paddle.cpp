#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "aqua/paddle.hpp"
#include "aqua/single_paddle.hpp"
#include "aqua/thrust_law.hpp"
#include "aqua/validation.hpp"

namespace {

using std::numbers::pi;

TEST(AquaPaddle, StripForcesResistTheStrokeAndVanishWithoutFlow) {
  const aqua::VehicleParameters p;
  const aqua::PaddleModel model(p.paddle, p.rho);
  aqua::PaddleFlow still;
  const aqua::PaddleLoad none = model.load(pi / 2, pi / 2 + 0.1, 0.0, still);
  EXPECT_EQ(none.force.norm(), 0.0);
  // Moving paddle: the hydrodynamic moment opposes the rate and its derivative matches a
  // central difference.
  aqua::PaddleFlow flow;
  flow.inflow = 0.8;
  const double rate = 2.0, h = 1e-5;
  const aqua::PaddleLoad load = model.load(pi / 2, pi / 2 + 0.1, rate, flow);
  EXPECT_LT(load.hip_moment * rate, 0.0);
  const double numeric = (model.load(pi / 2, pi / 2 + 0.1, rate + h, flow).hip_moment -
                          model.load(pi / 2, pi / 2 + 0.1, rate - h, flow).hip_moment) /
                         (2 * h);
  EXPECT_NEAR(load.hip_moment_rate_derivative, numeric, 1e-3 * std::abs(numeric));
  // Thrust with inflow and stroke at the thrust line: forward (positive).
  EXPECT_GT(model.load(pi / 2, pi / 2, rate, flow).thrust, 0.0);
}

TEST(AquaPaddle, MotorLoopBalancesTheHydrodynamicMoment) {
  const aqua::VehicleParameters p;
  const aqua::PaddleModel model(p.paddle, p.rho);
  aqua::PaddleFlow flow;
  flow.inflow = model.inflow_velocity(0.4);
  flow.hip_velocity = {0.5, 0.05};
  flow.body_pitch_rate = 0.1;
  for (double t : {0.0, 0.07, 0.13, 0.31}) {
    const double w = 2 * pi / 0.4;
    const aqua::MotorSolution s = model.solve_motor(
        pi / 2, pi / 2 + 0.1, pi / 2 + 0.2 * std::sin(w * t), 0.2 * w * std::cos(w * t), flow);
    const aqua::PaddleLoad check = model.load(pi / 2, pi / 2 + 0.1, s.rate, flow);
    // Torques and forces are O(1) N m, N: balanced to ~1e-8 (the last Newton step is applied to
    // first order with the bending held fixed).
    EXPECT_NEAR(s.torque + check.hip_moment, 0.0, 2e-8);
    EXPECT_NEAR(s.load.force[0], check.force[0], 2e-8);
    EXPECT_LE(s.iterations, 4);
  }
}

// Acceptance: the 100-strip model in stagnant water against eq. (2.22) over Table 2-1.
TEST(AquaPaddle, Table21ThrustMatchesEquation222) {
  const aqua::VehicleParameters p;
  aqua::SinglePaddleOptions elements;
  elements.model.quadrature = aqua::PaddleQuadrature::elements;
  const aqua::ThrustValidation v = aqua::thrust_validation(p, elements);
  std::printf("  P (s)  A (deg)  eq 2.22 (N)  model (N)\n");
  for (const aqua::ThrustCase& c : v.cases)
    std::printf("  %5.2f  %7.1f  %11.4f  %9.4f\n", c.period, c.amplitude * 180 / pi, c.law,
                c.model);
  std::printf("  RMS difference %.4f N, largest %.4f N\n", v.rms_difference, v.max_difference);
  EXPECT_LE(v.rms_difference, 0.08);
  ASSERT_EQ(v.cases.size(), 14u);
  // The PD loop delivers less than the commanded sweep.
  for (const aqua::ThrustCase& c : v.cases)
    EXPECT_LT(c.achieved_amplitude, c.amplitude);
}

// Acceptance: the fast model agrees with the 100-strip model within 0.5 % over Table 2-1.
TEST(AquaPaddle, FastModelAgreesWithHundredStrips) {
  const aqua::VehicleParameters p;
  aqua::SinglePaddleOptions elements, fast;
  elements.model.quadrature = aqua::PaddleQuadrature::elements;
  fast.model.quadrature = aqua::PaddleQuadrature::gauss_legendre;
  const aqua::ThrustValidation a = aqua::thrust_validation(p, elements);
  const aqua::ThrustValidation b = aqua::thrust_validation(p, fast);
  double worst = 0.0;
  for (std::size_t k = 0; k < a.cases.size(); ++k)
    worst = std::max(worst, std::abs(b.cases[k].model / a.cases[k].model - 1.0));
  std::printf("  largest relative difference fast vs 100 strips: %.2e\n", worst);
  EXPECT_LE(worst, 0.005);
}

// The strip model is the midpoint rule on the continuous paddle: second order in the strip
// length. Rigid paddle (no flexible strips) so that only the quadrature changes.
TEST(AquaPaddle, StripModelConvergesAtSecondOrder) {
  aqua::VehicleParameters p;
  aqua::PaddleFlow flow;
  flow.inflow = 0.9;
  const auto thrust_with = [&](int strips) {
    p.paddle.n_elements = strips;
    p.paddle.n_rigid = strips;
    const aqua::PaddleModel m(p.paddle, p.rho, {aqua::PaddleQuadrature::elements, 6, 1});
    return m.load(pi / 2, pi / 2 + 0.15, 3.0, flow).thrust;
  };
  p.paddle.n_rigid = p.paddle.n_elements;
  const aqua::PaddleModel exact(p.paddle, p.rho, {aqua::PaddleQuadrature::gauss_legendre, 40, 1});
  const double reference = exact.load(pi / 2, pi / 2 + 0.15, 3.0, flow).thrust;
  const double e1 = std::abs(thrust_with(25) - reference);
  const double e2 = std::abs(thrust_with(50) - reference);
  const double e3 = std::abs(thrust_with(100) - reference);
  const double order1 = std::log2(e1 / e2), order2 = std::log2(e2 / e3);
  EXPECT_NEAR(order1, 2.0, 0.1);
  EXPECT_NEAR(order2, 2.0, 0.1);
}

TEST(AquaPaddle, FlexibleTipBendsLittleAndRigidLimitIsClose) {
  const aqua::VehicleParameters p;
  const aqua::SinglePaddleThrust flexible =
      aqua::single_paddle_thrust(p, 40.6 * pi / 180, 1.0, 0.0);
  aqua::SinglePaddleOptions rigid;
  rigid.model.flexible_passes = 1;
  const aqua::SinglePaddleThrust stiff =
      aqua::single_paddle_thrust(p, 40.6 * pi / 180, 1.0, 0.0, rigid);
  EXPECT_GT(flexible.max_tip_deflection, 0.0);
  EXPECT_LT(flexible.max_tip_deflection, 0.5 * pi / 180);
  EXPECT_EQ(stiff.max_tip_deflection, 0.0);
  EXPECT_NEAR(flexible.mean_thrust / stiff.mean_thrust, 1.0, 1e-2);
  EXPECT_NEAR(flexible.mean_side_force, 0.0, 1e-9);  // symmetric stroke
}

TEST(AquaPaddle, ThrustLawsFollowTheThesis) {
  // One case worked by hand from the thesis's equations with the default paddle (l = 0.20 m,
  // w1 = 0.04 m, w2 = 0.07 m, K1 = 0.1963, K2 = −0.1554 N), ρ = 1000 kg/m³, A = 0.4 rad, P = 0.5 s:
  //   (2.20) v_in = 4 l (w1 + 2 w2) / (3 P (w1 + w2)) = 0.144 / 0.165      = 0.872727… m/s
  //   (2.19) A_f  = ((w1 + w2) / 2) (l / 2) A          = 0.055 · 0.1 · 0.4  = 0.0022 m²
  //          ρ A_f v_in                                 = 2.2 · 0.144/0.165  = 1.92 kg/s
  //   (2.21) T    = K1 · 1.92 + K2                      = 0.376896 − 0.1554  = 0.221496 N
  //   (2.22) T    = K1 ρ l² (w1 + 2 w2) A / (3 P) + K2  = 0.1963 · 1.92 + K2 (the same)
  //   (2.29, corrected) at u = 0.3 m/s: T = K1 ρ A_f (v_in − u) + K2
  //               = 0.1963 · 2.2 · (0.872727… − 0.3) − 0.1554 = 0.1963 · 1.26 − 0.1554 = 0.091938 N
  const aqua::PaddleParameters p;
  const double rho = 1000.0, A = 0.4, P = 0.5;
  EXPECT_NEAR(aqua::law_inflow_velocity(p, P), 0.144 / 0.165, 1e-15);
  EXPECT_NEAR(aqua::inlet_area(p, A), 0.0022, 1e-17);
  EXPECT_NEAR(aqua::mass_flow_rate(p, rho, A, P), 1.92, 1e-13);
  EXPECT_NEAR(aqua::thrust_law(p, rho, A, P), 0.221496, 1e-13);
  EXPECT_NEAR(aqua::thrust_law_at_speed(p, rho, A, P, 0.3), 0.091938, 1e-13);
  // Properties of the laws, independent of the numbers: (2.22) depends on A/P only; (2.29) is
  // (2.22) at u = 0, falls linearly with u and leaves only K2 when the vehicle moves at v_in.
  EXPECT_NEAR(aqua::thrust_law(p, rho, 2 * A, 2 * P), aqua::thrust_law(p, rho, A, P), 1e-13);
  EXPECT_NEAR(aqua::thrust_law_at_speed(p, rho, A, P, 0.0), aqua::thrust_law(p, rho, A, P), 1e-15);
  EXPECT_NEAR(aqua::thrust_law_at_speed(p, rho, A, P, aqua::law_inflow_velocity(p, P)), p.K2,
              1e-15);
  const double slope =
      aqua::thrust_law_at_speed(p, rho, A, P, 0.2) - aqua::thrust_law_at_speed(p, rho, A, P, 0.1);
  EXPECT_NEAR(
      aqua::thrust_law_at_speed(p, rho, A, P, 0.5) - aqua::thrust_law_at_speed(p, rho, A, P, 0.4),
      slope, 1e-14);
  EXPECT_LT(slope, 0.0);
}

}  // namespace
