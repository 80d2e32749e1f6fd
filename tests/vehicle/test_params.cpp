#include <gtest/gtest.h>

#include <string>

#include "aqua/params.hpp"
#include "floquet/errors.hpp"
#include "input_error_cases.hpp"

namespace {

const std::string example = std::string(AQUA_EXAMPLES_DIR) + "/aqua.yaml";

TEST(AquaParameters, ExampleFileEqualsCompiledDefaults) {
  const aqua::VehicleParameters f = aqua::load_parameters(example);
  const aqua::VehicleParameters d = aqua::default_parameters();
  EXPECT_EQ(f.rho, d.rho);
  EXPECT_EQ(f.gravity, d.gravity);
  const aqua::BodyParameters &a = f.body, &b = d.body;
  const double fa[] = {a.mass,   a.length,       a.width,    a.height, a.Ixx,    a.Iyy,
                       a.Izz,    a.Xu_dot,       a.Yv_dot,   a.Zw_dot, a.Lp_dot, a.Mq_dot,
                       a.Nr_dot, a.Xu2,          a.Yv2,      a.Zw2,    a.Lp2,    a.Mq2,
                       a.Nr2,    a.net_buoyancy, a.Yuv_lift, a.x_lift};
  const double fb[] = {b.mass,   b.length,       b.width,    b.height, b.Ixx,    b.Iyy,
                       b.Izz,    b.Xu_dot,       b.Yv_dot,   b.Zw_dot, b.Lp_dot, b.Mq_dot,
                       b.Nr_dot, b.Xu2,          b.Yv2,      b.Zw2,    b.Lp2,    b.Mq2,
                       b.Nr2,    b.net_buoyancy, b.Yuv_lift, b.x_lift};
  for (std::size_t k = 0; k < std::size(fa); ++k)
    EXPECT_EQ(fa[k], fb[k]) << "body field " << k;
  EXPECT_EQ(a.cb_offset, b.cb_offset);
  const aqua::PaddleParameters &p = f.paddle, &q = d.paddle;
  const double pa[] = {
      p.length,       p.w1, p.w2,       p.CDmax,    p.CLmax,         p.EI,
      p.K1,           p.K2, p.motor_kd, p.motor_kp, p.inflow_factor, p.inflow_period_exponent,
      p.wake_fraction};
  const double pb[] = {
      q.length,       q.w1, q.w2,       q.CDmax,    q.CLmax,         q.EI,
      q.K1,           q.K2, q.motor_kd, q.motor_kp, q.inflow_factor, q.inflow_period_exponent,
      q.wake_fraction};
  for (std::size_t k = 0; k < std::size(pa); ++k)
    EXPECT_EQ(pa[k], pb[k]) << "paddle field " << k;
  EXPECT_EQ(p.n_elements, q.n_elements);
  EXPECT_EQ(p.n_rigid, q.n_rigid);
  for (int i = 0; i < aqua::paddle_count; ++i)
    EXPECT_EQ(f.hips[i], d.hips[i]);
  EXPECT_EQ(f.gait.delta_corners, d.gait.delta_corners);
  EXPECT_EQ(f.gait.delta_middle, d.gait.delta_middle);
  EXPECT_EQ(f.gait.A0, d.gait.A0);
  EXPECT_EQ(f.gait.P0, d.gait.P0);
  EXPECT_EQ(f.gait.weight_amplitude, d.gait.weight_amplitude);
  EXPECT_EQ(f.gait.weight_period, d.gait.weight_period);
  EXPECT_EQ(f.gait.k_yaw_from_Fy, d.gait.k_yaw_from_Fy);
  EXPECT_EQ(f.gait.min_thrust_share, d.gait.min_thrust_share);
  EXPECT_EQ(f.limits.amplitude_max, d.limits.amplitude_max);
  EXPECT_EQ(f.limits.period_min, d.limits.period_min);
  EXPECT_EQ(f.limits.period_max, d.limits.period_max);
  EXPECT_EQ(f.source, example);
}

// Each malformed text must be refused with the field (and the line) named.
TEST(AquaParameters, BadInputNamesFileFieldAndReason) {
  floquet::testing::expect_refused(
      {
          {"format: aqua-vehicle/1\nbody:\n  mass: -2\n", "body.mass", "must be > 0"},
          {"format: aqua-vehicle/1\nbody:\n  dims: [0.66, -0.21, 0.13]\n", "body.dims[1]",
           "positive length"},
          {"format: aqua-vehicle/1\npaddle:\n  length: 0\n", "paddle.length", "must be > 0"},
          {"format: aqua-vehicle/1\nbody:\n  Xu2: 5.8\n", "body.Xu2", "<= 0"},
          {"format: aqua-vehicle/1\nbody:\n  Yuv_lift: 21.8\n", "body.Yuv_lift", "<= 0"},
          {"format: aqua-vehicle/1\nbody:\n  x_lift: 0.2\n", "body.x_lift", "stern half"},
          {"format: aqua-vehicle/1\nbody:\n  x_lift: -0.5\n", "body.x_lift", "stern half"},
          {"format: aqua-vehicle/1\nbody:\n  masss: 12\n", "body.masss", "unknown key"},
          {"format: aqua-vehicle/1\nrotor: {}\n", "rotor", "unknown key"},
          {"format: aqua-vehicle/1\npaddle:\n  n_rigid: 101\n", "paddle.n_rigid", "between 0"},
          {"format: aqua-vehicle/1\npaddle:\n  EI: .nan\n", "paddle.EI", "finite"},
          {"format: aqua-vehicle/1\nhips:\n  front_left: [0.25, 0.1]\n", "hips.front_left",
           "three numbers"},
          {"format: aqua-vehicle/1\nlimits:\n  period_min: 0.8\n  period_max: 0.5\n",
           "limits.period_max", "must be > limits.period_min"},
          {"format: aqua-vehicle/1\ngait:\n  P0: 3\n", "gait.P0", "within"},
          {"format: aqua-vehicle/1\ngait:\n  min_thrust_share: 1\n", "gait.min_thrust_share",
           "must be in [0, 1)"},
          {"format: aqua-vehicle/2\n", "format", "unsupported"},
          {"rho: 1000\n", "format", "missing"},
          {"format: aqua-vehicle/1\nbody: [1, 2\n", "", "not valid YAML"},
      },
      aqua::parse_parameters);
}

TEST(AquaParameters, KeysLeftOutKeepDefaults) {
  const aqua::VehicleParameters p =
      aqua::parse_parameters("format: aqua-vehicle/1\nbody:\n  mass: 14.0\n", "partial.yaml");
  EXPECT_EQ(p.body.mass, 14.0);
  EXPECT_EQ(p.body.Iyy, aqua::default_parameters().body.Iyy);
  EXPECT_THROW(aqua::load_parameters("/nonexistent/aqua.yaml"), floquet::InputError);
}

}  // namespace
