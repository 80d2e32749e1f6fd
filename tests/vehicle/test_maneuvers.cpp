// The maneuvers of thesis §4.2 and §4.3.4 and user references from CSV: kinematic consistency of
// s_d, v_d, v̇_d, closed forms of the integrated positions, and malformed reference files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "aqua/body.hpp"
#include "aqua/maneuvers.hpp"
#include "aqua/vehicle_state.hpp"
#include "floquet/errors.hpp"
#include "floquet/input_limits.hpp"

namespace {

using aqua::Maneuver;
using aqua::Reference;
using aqua::Vector6;

// A fresh folder for reference files, removed at the end of the test.
class ScratchFolder {
 public:
  ScratchFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "aqua-ref-XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

Maneuver named(const std::string& name) {
  return aqua::make_maneuver(name, aqua::default_parameters());
}

// ṡ_d by central differences of the reference's own positions.
Vector6 position_rate(const Maneuver& m, double t, double h = 1e-3) {
  return (m.reference(t + h).position - m.reference(t - h).position) / (2.0 * h);
}

// s_d, v_d and v̇_d agree: ṡ_d = J(η₂d) v_d (2.3) and v̇_d = d v_d / dt.
void expect_kinematically_consistent(const Maneuver& m, double t) {
  const Reference r = m.reference(t);
  const Vector6 rate = aqua::kinematics(r.position, r.velocity);
  const Vector6 fd = position_rate(m, t);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(rate[i], fd[i], 1e-5) << m.name << " t = " << t << " entry " << i;
  const double h = 1e-3;
  const Vector6 dv = (m.reference(t + h).velocity - m.reference(t - h).velocity) / (2.0 * h);
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(r.acceleration[i], dv[i], 1e-5) << m.name << " t = " << t << " entry " << i;
}

TEST(Maneuvers, EveryNamedManeuverIsKinematicallyConsistent) {
  ASSERT_EQ(aqua::maneuver_names().size(), 9u);
  for (const std::string& name : aqua::maneuver_names()) {
    const Maneuver m = named(name);
    EXPECT_EQ(m.name, name);
    EXPECT_GT(m.duration, 10.0);
    EXPECT_FALSE(m.description.empty());
    // Times away from the kinks and jumps of the piecewise maneuvers (at whole seconds).
    for (double t : {0.55, 3.3, 8.45, 13.7, 18.2})
      expect_kinematically_consistent(m, t);
  }
}

TEST(Maneuvers, UnknownNameListsTheKnownOnes) {
  try {
    named("barrel-roll");
    FAIL() << "no exception";
  } catch (const floquet::InputError& e) {
    EXPECT_EQ(e.field(), "--maneuver");
    EXPECT_NE(e.reason().find("surge-step"), std::string::npos);
    EXPECT_NE(e.reason().find("pitch-sine"), std::string::npos);
  }
}

TEST(Maneuvers, SurgeStepStartsAtThreeTenthsAndSwimsAtHalfAMetrePerSecond) {
  const Maneuver m = named("surge-step");
  EXPECT_DOUBLE_EQ(m.initial.nu[0], 0.3);
  EXPECT_EQ(m.tracked, aqua::state_index::u);
  EXPECT_EQ(m.step_from, 0.3);
  EXPECT_EQ(m.step_to, 0.5);
  for (double t : {0.0, 0.0004, 12.3456, 30.0}) {
    const Reference r = m.reference(t);
    EXPECT_DOUBLE_EQ(r.velocity[0], 0.5);
    EXPECT_NEAR(r.position[0], 0.5 * t, 1e-10);  // rounding over 30000 steps
    EXPECT_NEAR(r.position.tail<5>().norm() + r.acceleration.norm(), 0.0, 1e-15);
  }
  // After the end the reference coasts on at the final velocity.
  EXPECT_NEAR(m.reference(40.0).position[0], 20.0, 1e-10);
  EXPECT_DOUBLE_EQ(m.reference(40.0).velocity[0], 0.5);
}

TEST(Maneuvers, ShapesFollowTheirDefinitions) {
  const Maneuver parabolic = named("surge-parabolic");
  EXPECT_NEAR(parabolic.reference(5.0).velocity[0], 0.5 * (1.0 - 0.25), 1e-8);
  EXPECT_NEAR(parabolic.reference(5.0).acceleration[0], 0.05, 1e-8);
  EXPECT_NEAR(parabolic.reference(20.0).velocity[0], 0.5, 1e-12);
  // x_d = ∫u_d = 0.5 (t² / 10 − t³ / 300) for t < 10: 1.25 − 0.2083 at t = 5.
  EXPECT_NEAR(parabolic.reference(5.0).position[0], 0.5 * (2.5 - 125.0 / 300.0), 1e-9);
  const Maneuver sine = named("surge-sine");
  EXPECT_NEAR(sine.reference(0.0).velocity[0], 0.0, 1e-12);
  EXPECT_NEAR(sine.reference(7.5).velocity[0], 0.1 * (std::sqrt(7.75) - 0.5) - 0.1, 1e-8);
  const Maneuver ramps = named("roll-ramps");
  EXPECT_NEAR(ramps.reference(4.5).position[3], 0.25, 1e-9);
  EXPECT_NEAR(ramps.reference(4.5).velocity[3], 0.1, 1e-12);
  EXPECT_NEAR(ramps.reference(14.5).velocity[3], -0.1, 1e-12);
  EXPECT_NEAR(ramps.reference(20.0).position[3], 0.0, 1e-12);
  EXPECT_EQ(ramps.tracked, aqua::state_index::roll);
  const Maneuver step = named("roll-step");
  EXPECT_EQ(step.reference(1.9).position[3], 0.0);
  EXPECT_EQ(step.reference(2.1).position[3], 0.5);
  EXPECT_EQ(step.reference(2.1).velocity[3], 0.0);
  const Maneuver current = named("surge-current");
  EXPECT_DOUBLE_EQ(current.current.speed, 0.2);
  EXPECT_NEAR(current.current.direction, std::atan(1.0), 1e-15);
  EXPECT_EQ(current.current.start, 5.0);
  EXPECT_EQ(current.current.end, 10.0);
  EXPECT_EQ(current.duration, 30.0);
  EXPECT_DOUBLE_EQ(current.initial.nu[0], 0.455);
}

// A pitched reference dives: during a pulse θ_d = −0.5 rad, ż_d = −u sin θ_d and ẋ_d = u cos θ_d.
TEST(Maneuvers, PitchPulseDivesAlongTheClosedForm) {
  const Maneuver m = named("pitch-pulses");
  EXPECT_EQ(m.tracked, aqua::state_index::pitch);
  EXPECT_EQ(m.step_to, -0.5);
  EXPECT_EQ(m.settle_window_end, 7.0);
  for (double t : {2.5, 4.0, 6.9}) {
    const Reference r = m.reference(t);
    EXPECT_NEAR(r.position[4], -0.5, 1e-15);
    // One grid cell (1 ms) straddles the jump at 2 s: an error of at most u h sin 0.5 = 2.4e-4 m.
    EXPECT_NEAR(r.position[0], 1.0 + 0.5 * std::cos(0.5) * (t - 2.0), 1e-4) << t;
    EXPECT_NEAR(r.position[2], 0.5 * std::sin(0.5) * (t - 2.0), 1e-4) << t;
  }
  EXPECT_NEAR(m.reference(9.0).position[2], 0.5 * std::sin(0.5) * 5.0, 2e-4);
}

TEST(ReferenceFile, ConstantPitchIntegratesToTheClosedForm) {
  ScratchFolder folder;
  const Maneuver m =
      aqua::load_reference(folder.write("dive.csv", "t,u_d,theta_d\n0,0.5,-0.3\n10,0.5,-0.3\n"));
  EXPECT_EQ(m.name, "dive.csv");
  EXPECT_EQ(m.duration, 10.0);
  for (double t : {0.0, 1.2345, 7.0, 10.0}) {
    const Reference r = m.reference(t);
    EXPECT_NEAR(r.position[0], 0.5 * std::cos(0.3) * t, 1e-12);
    EXPECT_NEAR(r.position[2], 0.5 * std::sin(0.3) * t, 1e-12);
    EXPECT_NEAR(r.position[4], -0.3, 1e-15);
  }
  EXPECT_DOUBLE_EQ(m.initial.nu[0], 0.5);
  EXPECT_DOUBLE_EQ(m.initial.eta[4], -0.3);
}

// Angles left out are integrated from the body rates through J₂ (2.5): with φ_d = 0 and
// θ_d = 0.1 t given and r constant, ψ̇ = r / cos θ, so ψ = (r / θ̇) ln(sec θ + tan θ).
TEST(ReferenceFile, LeftOutAnglesAreIntegratedThroughTheKinematics) {
  ScratchFolder folder;
  const Maneuver m = aqua::load_reference(
      folder.write("turn.csv",
                   "# a climbing turn\nt, u_d, q_d, r_d, phi_d, theta_d\n0, 0.4, 0.1, 0.2, 0, 0\n"
                   "5, 0.4, 0.1, 0.2, 0, 0.5\n"));
  for (double t : {1.0, 3.3, 5.0}) {
    const Reference r = m.reference(t);
    const double theta = 0.1 * t;
    EXPECT_NEAR(r.position[4], theta, 1e-12);
    EXPECT_NEAR(r.position[5], 2.0 * std::log(1.0 / std::cos(theta) + std::tan(theta)), 1e-10);
  }
  // (Given entries win: this file's φ_d = 0 is not what J₂ν would make of it, φ̇ = r tan θ.)
}

TEST(ReferenceFile, ShippedSurgeRampExample) {
  const Maneuver m = aqua::load_reference(std::filesystem::path(AQUA_EXAMPLES_DIR) /
                                          "../references/surge-ramp.csv");
  EXPECT_EQ(m.duration, 30.0);
  EXPECT_DOUBLE_EQ(m.initial.nu[0], 0.3);
  EXPECT_NEAR(m.reference(7.0).velocity[0], 0.4, 1e-12);
  EXPECT_NEAR(m.reference(7.0).acceleration[0], 0.02, 1e-12);
  EXPECT_EQ(m.reference(20.0).acceleration[0], 0.0);
  // x_d: 0.6 m by 2 s, then 0.3 (t − 2) + 0.01 (t − 2)².
  EXPECT_NEAR(m.reference(7.0).position[0], 0.6 + 1.5 + 0.25, 1e-9);
}

struct BadReference {
  const char* text;
  int line;
  const char* field;
  const char* reason;
};

TEST(ReferenceFile, MalformedFilesNameFileLineAndColumn) {
  ScratchFolder folder;
  const BadReference cases[] = {
      {"u_d,t\n0.5,0\n0.5,1\n", 1, "t", "first column must be t"},
      {"t,u_d\n0,0.5\n1,0.5\n1,0.4\n", 4, "t", "increase"},
      {"t,u_d\n0,0.5\n1,nan\n", 3, "u_d", "not finite"},
      {"t,u_d,speed\n0,0.5,1\n1,0.5,1\n", 1, "speed", "unknown column"},
      {"t,u_d,x_d\n0,0.5,0\n1,0.5\n", 3, "x_d", "expected 3 values, got 2"},
      {"t,u_d\n0,0.5\n1,0.5,7\n", 3, "column 3", "expected 2 values, got 3"},
      {"t,u_d\n0,0.5\n1,fast\n", 3, "u_d", "not a number"},
      {"t,u_d\n0.5,0.5\n1,0.5\n", 2, "t", "t = 0"},
      {"t,u_d,u_d\n0,0.5,0.5\n1,0.5,0.5\n", 1, "u_d", "twice"},
      {"t,theta_d\n0,0\n1,1.5707963\n", 3, "theta_d", "gimbal lock"},
      {"t,u_d\n0,0.5\n", 0, "t", "at least two rows"},
  };
  int index = 0;
  for (const BadReference& c : cases) {
    const std::filesystem::path p = folder.write("bad" + std::to_string(index++) + ".csv", c.text);
    try {
      aqua::load_reference(p);
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const floquet::InputError& e) {
      EXPECT_EQ(e.file(), p.string()) << c.text;
      EXPECT_EQ(e.line(), c.line) << c.text << " -> " << e.what();
      EXPECT_EQ(e.field(), c.field) << c.text << " -> " << e.what();
      EXPECT_NE(e.reason().find(c.reason), std::string::npos) << c.text << " -> " << e.what();
    }
  }
  EXPECT_THROW(aqua::load_reference(folder.path() / "missing.csv"), floquet::InputError);
}

TEST(ReferenceFile, LimitsOnLinesRowsAndTheKindOfFile) {
  ScratchFolder folder;
  const std::string padded = "0" + std::string(floquet::input_limits::line_chars - 5, ' ') + ",0.5";
  EXPECT_NO_THROW(aqua::load_reference(folder.write("edge.csv", "t,u_d\n" + padded + "\n1,0.5\n")));
  const auto reason = [](const std::filesystem::path& p) {
    try {
      aqua::load_reference(p);
    } catch (const floquet::InputError& e) {
      return std::to_string(e.line()) + ": " + e.reason();
    }
    return std::string("accepted");
  };
  EXPECT_EQ(reason(folder.write("long.csv", "t,u_d\n" + padded + " \n1,0.5\n")),
            "2: line length exceeds the limit of 4096 characters");
  std::string rows = "t,u_d\n";
  for (std::size_t k = 0; k <= floquet::input_limits::table_rows; ++k)
    rows += std::to_string(k) + ",0\n";
  EXPECT_EQ(reason(folder.write("rows.csv", rows)), "1000002: rows exceed the limit of 1000000");
  EXPECT_EQ(reason("/dev/zero").find("0: not a regular file"), 0u) << reason("/dev/zero");
}

}  // namespace
