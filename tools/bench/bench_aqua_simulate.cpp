// Real-time factor of the Aqua simulator: a 30 s straight swim with the default model (built-in
// parameters, middle-off gait at A0 = 0.4 rad, P0 = 0.5 s, fast paddle model, PD motor loop,
// 0.01 s trajectory output turned into CSV text). The baseline is real time itself: the ratio
// printed is simulated seconds per wall-clock second, measured in this run on one thread, and its
// ratio to the 300x target. Usage: bench_aqua_simulate [repeats=7]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "aqua/simulator.hpp"
#include "floquet/constants.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double seconds_for(const aqua::VehicleParameters& p, const aqua::Gait& gait,
                   const aqua::SimulationOptions& o, double& speed, std::size_t& bytes) {
  const auto start = std::chrono::steady_clock::now();
  const aqua::SimulationResult r = aqua::simulate(p, gait, {}, o);
  const std::string csv = aqua::trajectory_csv(r);
  const auto stop = std::chrono::steady_clock::now();
  speed = r.summary.mean_speed;
  bytes = csv.size();
  return std::chrono::duration<double>(stop - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const aqua::VehicleParameters p = aqua::default_parameters();
  std::array<double, aqua::paddle_count> offsets;
  offsets.fill(floquet::pi / 2);
  const aqua::Gait gait = aqua::symmetric_gait(p, p.gait.A0, p.gait.P0, offsets);
  const double target = 300.0;

  std::printf(
      "30 s straight swim, A = %.3f rad, P = %.3f s, output every 0.01 s, %d repeats "
      "(median), one thread\n\n",
      p.gait.A0, p.gait.P0, repeats);
  std::printf("%-34s %12s %14s %12s %14s\n", "paddle model", "wall (ms)", "real-time x", "vs 300x",
              "mean speed");
  for (int mode = 0; mode < 2; ++mode) {
    aqua::SimulationOptions o;
    o.duration = 30.0;
    if (mode == 1) o.paddle.quadrature = aqua::PaddleQuadrature::elements;
    std::vector<double> times;
    double speed = 0.0;
    std::size_t bytes = 0;
    for (int k = 0; k < repeats; ++k)
      times.push_back(seconds_for(p, gait, o, speed, bytes));
    const double t = median(times);
    const double factor = o.duration / t;
    std::printf("%-34s %12.1f %14.0f %11.2fx %14.6f\n",
                mode == 0 ? "fast (default: 6 Gauss + 10 flex)" : "100 strips (90 rigid + 10 flex)",
                1e3 * t, factor, factor / target, speed);
  }
  return 0;
}
