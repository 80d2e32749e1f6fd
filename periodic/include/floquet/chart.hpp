// Stability charts: Poincaré exponents over a grid of one or two parameters of a parametric model
// (Mathieu/Hill tongues, rotor and gait parameter maps). Points run in parallel on threads, and
// a chart can be split across processes (MPI ranks) by segment; the result is identical for every
// thread and rank count.
//
//   floquet::ChartAxis a{"a", -1.0, 10.0, 161}, q{"q", 0.0, 5.0, 81};
//   auto model_at = [](const std::vector<double>& v) { return mathieu(v[0], v[1]); };
//   const floquet::Chart chart = floquet::compute_chart(model_at, {a, q});
//   std::string csv = floquet::chart_csv(chart);
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "floquet/exponents.hpp"
#include "floquet/periodic_matrix.hpp"
#include "floquet/status.hpp"

namespace floquet {

// COUNT points from START to STOP, both ends included (COUNT = 1: START only).
struct ChartAxis {
  std::string name;
  double start = 0.0, stop = 0.0;
  int count = 1;
  double value(int k) const;  // the k-th grid value; exactly stop for k = count − 1
};

struct ChartOptions {
  // Each point's computation (tolerance, rule, caps); its stepping runs on one thread, the points
  // in parallel.
  ExponentOptions exponents;
  int threads = 0;  // points computed at once; 0: all cores
  // Start each point's step doubling at half the step count its predecessor in the segment
  // needed (the points of a segment run in order; segments are fixed, so results do not depend
  // on the thread count).
  bool warm_start = true;
  // Points per segment: the whole last axis for a 2-D chart, this many for a 1-D chart.
  int segment_points = 32;
  // Split across processes: this process computes the segments s with s % part_count == part
  // and leaves the others empty (ChartPoint::computed false); merge_chart_parts() joins them.
  int part = 0, part_count = 1;
  // Called with (points done, points to do) from the calling thread, at least every ~0.2 s.
  std::function<void(std::size_t, std::size_t)> progress;

  bool is_valid(std::string* why) const;  // false with "field: reason" in *why
};

struct ChartPoint {
  std::vector<double> values;  // the parameters of the varied axes, in axis order
  bool computed = false;
  double max_real_exponent = 0.0;  // max Re ω (1/s)
  double spectral_radius = 0.0;    // max |Θ|
  Stability stability = Stability::stable;
  int steps = 0;
  double error_estimate = 0.0;
  Status status = Status::converged;
};

struct Chart : Outcome {
  std::vector<ChartAxis> axes;
  std::vector<ChartPoint> points;  // grid order: the first axis slowest
  // status: not_converged when any point missed the tolerance (one warning counts them).

  // "converged: 13041 points (161 x 81), 5210 unstable, 0 not converged"
  std::string brief_report() const;
};

// The model at the values of the varied parameters (in axis order). Called from several threads
// at once: it must be thread-safe.
using ModelAtParameters = std::function<PeriodicMatrix(const std::vector<double>& values)>;

// The chart over one or two axes. Throws InputError for invalid axes (1 or 2, count ≥ 1, finite,
// distinct names) or options; a point whose model is invalid throws its InputError naming the
// parameter values.
Chart compute_chart(const ModelAtParameters& model_at, const std::vector<ChartAxis>& axes,
                    const ChartOptions& options = {});

// Joins charts computed as parts (same axes) into one: each point from the part that computed it.
Chart merge_chart_parts(const std::vector<Chart>& parts);

// CSV: the axis names, then max_real_exponent,spectral_radius,stability,steps,error_estimate; one
// row per point in grid order; numbers in shortest round-trip form.
std::string chart_csv(const Chart& chart);

}  // namespace floquet
