#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "aqua/allocation.hpp"
#include "aqua/thrust_law.hpp"
#include "floquet/errors.hpp"

namespace {

using std::numbers::pi;

TEST(AquaReverse, AllocationReproducesFeasibleForcesWithMinimumNorm) {
  aqua::VehicleParameters p;
  p.gait.min_thrust_share = 0.0;  // the thesis's minimum-norm allocation (2.25) alone
  const Eigen::Matrix<double, 6, 12> A = aqua::allocation_matrix(p);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    aqua::Vector6 f;
    for (int k = 0; k < 6; ++k)
      f[k] = uniform(random);
    f[1] = 0.0;  // feasible: no direct sway force
    const aqua::ForceAllocation a = aqua::allocate_forces(p, f);
    EXPECT_LT((A * a.paddle_forces - f).norm(), 1e-12 * std::max(1.0, f.norm()));
    EXPECT_LT(a.residual, 1e-12);
    // Minimum norm: f_p lies in the row space of A (orthogonal to its null space).
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullV);
    const Eigen::MatrixXd null = svd.matrixV().rightCols(12 - 5);
    EXPECT_LT((null.transpose() * a.paddle_forces).norm(), 1e-12);
  }
}

// At 1.09 N of thrust (0.18 N a paddle) the minimum-norm allocation of a yaw moment of
// −0.3 N m asks the left middle paddle for 0.18 − 0.24 · 0.3 / Σy² = −0.10 N (backwards); with the
// floor the yaw part is scaled so that the lowest paddle sits exactly on 0.25 · 1.09 / 6, and
// every other component is kept.
TEST(AquaReverse, AllocationLimitsTheYawMomentToKeepEveryPaddleThrustingForward) {
  aqua::VehicleParameters p;
  const Eigen::Matrix<double, 6, 12> A = aqua::allocation_matrix(p);
  aqua::Vector6 f;
  f << 1.09, 0.0, 0.2, 0.05, -0.08, -0.3;
  const aqua::ForceAllocation limited = aqua::allocate_forces(p, f);
  p.gait.min_thrust_share = 0.0;
  const aqua::ForceAllocation thesis = aqua::allocate_forces(p, f);
  const double floor = 0.25 * 1.09 / 6.0;
  EXPECT_LT(thesis.paddle_forces.head<6>().minCoeff(), 0.0);  // a paddle turned backwards
  EXPECT_EQ(thesis.yaw_scale, 1.0);
  EXPECT_NEAR(limited.paddle_forces.head<6>().minCoeff(), floor, 1e-12);
  EXPECT_GT(limited.yaw_scale, 0.3);
  EXPECT_LT(limited.yaw_scale, 1.0);
  const aqua::Vector6 achieved = A * limited.paddle_forces;
  EXPECT_NEAR(achieved[5], limited.yaw_scale * f[5], 1e-12);
  for (int k : {0, 2, 3, 4})
    EXPECT_NEAR(achieved[k], f[k], 1e-12) << k;
  // The scaled yaw part is the thesis's: f_p = base + s (thesis − base), base = f_p at M_z = 0.
  aqua::Vector6 no_yaw = f;
  no_yaw[5] = 0.0;
  const aqua::PaddleForces base = aqua::allocate_forces(p, no_yaw).paddle_forces;
  EXPECT_LT(
      (limited.paddle_forces - (base + limited.yaw_scale * (thesis.paddle_forces - base))).norm(),
      1e-12);
  // Hips off the x–y plane: a pitch moment then moves f_x too, and a paddle the command without
  // the yaw moment already puts below the floor is not lowered further by the yaw moment.
  aqua::VehicleParameters off_plane;
  off_plane.hips[0][2] = off_plane.hips[1][2] = 0.1;
  off_plane.hips[4][2] = off_plane.hips[5][2] = -0.1;
  aqua::Vector6 pitch_and_yaw;
  pitch_and_yaw << 1.09, 0.0, 0.0, 0.0, 3.0, -0.3;
  aqua::Vector6 pitch_only = pitch_and_yaw;
  pitch_only[5] = 0.0;
  const aqua::PaddleForces base_off = aqua::allocate_forces(off_plane, pitch_only).paddle_forces;
  ASSERT_LT(base_off.head<6>().minCoeff(), floor);  // the case this checks
  const aqua::ForceAllocation off = aqua::allocate_forces(off_plane, pitch_and_yaw);
  EXPECT_LT(off.yaw_scale, 1.0);
  for (int i = 0; i < 6; ++i)
    EXPECT_GE(off.paddle_forces[i], std::min(floor, base_off[i]) - 1e-12) << i;
  EXPECT_NEAR((aqua::allocation_matrix(off_plane) * off.paddle_forces)[4], 3.0, 1e-12);
  // A yaw moment within reach, and a braking command (F_x < 0), are the thesis's allocation.
  p.gait.min_thrust_share = 0.25;
  for (double fx : {1.09, -0.5}) {
    aqua::Vector6 g = f;
    g[0] = fx;
    g[5] = fx > 0.0 ? -0.05 : -0.3;
    aqua::VehicleParameters q = p;
    q.gait.min_thrust_share = 0.0;
    EXPECT_EQ(aqua::allocate_forces(p, g).yaw_scale, 1.0) << fx;
    EXPECT_LT(
        (aqua::allocate_forces(p, g).paddle_forces - aqua::allocate_forces(q, g).paddle_forces)
            .norm(),
        1e-15)
        << fx;
  }
}

TEST(AquaReverse, LateralForceBecomesYawMoment) {
  aqua::VehicleParameters p;
  p.gait.k_yaw_from_Fy = 1.0;
  aqua::Vector6 f;
  f << 0, 2.0, 0, 0, 0, 0.5;
  const aqua::ForceAllocation a = aqua::allocate_forces(p, f);
  EXPECT_EQ(a.command[1], 0.0);
  EXPECT_NEAR(a.command[5], 2.5, 1e-15);
  EXPECT_NEAR(a.achieved[5], 2.5, 1e-12);
}

// Acceptance: the corrected thrust law (2.29) at the solved (A, P) gives the requested thrust.
TEST(AquaReverse, SolvedMotionReproducesRequestedThrust) {
  const aqua::VehicleParameters p;
  int optimal = 0;
  for (double speed : {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6})
    for (double thrust : {0.05, 0.1, 0.2, 0.33, 0.5, 0.8}) {
      const aqua::PaddleMotion m = aqua::solve_paddle_motion(p, thrust, speed);
      ASSERT_NE(m.status, aqua::PaddleMotionStatus::fallback) << thrust << " N at " << speed;
      const double law = aqua::thrust_law_at_speed(p.paddle, p.rho, m.amplitude, m.period, speed);
      EXPECT_NEAR(law / thrust, 1.0, 1e-9) << thrust << " N at " << speed << " m/s";
      EXPECT_GE(m.period, p.limits.period_min);
      EXPECT_LE(m.period, p.limits.period_max);
      EXPECT_GT(m.amplitude, 0.0);
      EXPECT_LE(m.amplitude, p.limits.amplitude_max);
      if (m.status == aqua::PaddleMotionStatus::optimal) {
        ++optimal;
        // Stationary on the constraint: nearby periods (with their constrained A) cost more.
        const auto cost = [&](double P) {
          const double a = p.paddle.K1 * p.rho * p.paddle.length * p.paddle.length *
                           (p.paddle.w1 + 2 * p.paddle.w2) / 3.0;
          const double b =
              p.paddle.K1 * p.rho * p.paddle.length * (p.paddle.w1 + p.paddle.w2) / 4.0;
          const double A = (thrust - p.paddle.K2) * P / (a - b * speed * P);
          return std::pow(A - p.gait.A0, 2) + std::pow(P - p.gait.P0, 2);
        };
        EXPECT_LE(cost(m.period), cost(m.period + 1e-4));
        EXPECT_LE(cost(m.period), cost(m.period - 1e-4));
      }
    }
  EXPECT_GT(optimal, 30);
}

TEST(AquaReverse, OffsetsPointTheThrustAndImpossibleForcesFallBack) {
  const aqua::VehicleParameters p;
  aqua::Vector6 forward;
  forward << 2.0, 0, 0, 0, 0, 0;
  const aqua::ReverseSolution r = aqua::reverse_model(p, forward, 0.3);
  for (const aqua::PaddleMotion& m : r.paddles) {
    EXPECT_NEAR(m.offset, pi / 2, 1e-12);
    EXPECT_NEAR(m.thrust, 2.0 / 6, 1e-12);
    EXPECT_NEAR(m.axial_speed, 0.3, 1e-12);
  }
  EXPECT_TRUE(r.converged());
  aqua::Vector6 up;
  up << 0, 0, -1.2, 0, 0, 0;  // upwards: thrust along −z, λ = ±180°
  for (const aqua::PaddleMotion& m : aqua::reverse_model(p, up, 0.0).paddles)
    EXPECT_NEAR(std::abs(m.offset), pi, 1e-9);

  aqua::Vector6 huge;
  huge << 100.0, 0, 0, 0, 0, 0;
  const aqua::ReverseSolution f = aqua::reverse_model(p, huge, 0.2);
  EXPECT_FALSE(f.converged());
  EXPECT_EQ(f.warnings.size(), 6u);
  for (const aqua::PaddleMotion& m : f.paddles) {
    EXPECT_EQ(m.status, aqua::PaddleMotionStatus::fallback);
    EXPECT_EQ(m.amplitude, p.gait.A0);
    EXPECT_EQ(m.period, p.gait.P0);
    EXPECT_FALSE(m.reason.empty());
  }
  const aqua::PaddleMotion idle = aqua::solve_paddle_motion(p, 0.0, 0.3);
  EXPECT_EQ(idle.status, aqua::PaddleMotionStatus::idle);
  EXPECT_EQ(idle.amplitude, 0.0);
  EXPECT_THROW(aqua::solve_paddle_motion(p, -1.0, 0.0), floquet::InputError);
  aqua::Vector6 nan = aqua::Vector6::Zero();
  nan[3] = std::nan("");
  EXPECT_THROW(aqua::allocate_forces(p, nan), floquet::InputError);
}

}  // namespace
