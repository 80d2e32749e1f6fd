#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aqua/vehicle_linearization.hpp"
#include "commands.hpp"
#include "floquet/atomic_file.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/model_file.hpp"
#include "json_values.hpp"
#include "linear_report.hpp"
#include "output_files.hpp"
#include "vehicle_linear_model.hpp"

namespace aqua::cli {
namespace {

struct LinearizeArguments {
  LinearModelArguments linear;
  std::string speeds;  // START:STOP:COUNT
  std::string out;
  std::string report;
};

// "0.2:0.6:5" → 0.2, 0.3, …, 0.6; every speed > 0.
std::vector<double> parse_speeds(const std::string& text) {
  const std::vector<std::string> parts = [&] {
    std::vector<std::string> p;
    std::size_t start = 0, colon;
    while ((colon = text.find(':', start)) != std::string::npos)
      p.push_back(text.substr(start, colon - start)), start = colon + 1;
    p.push_back(text.substr(start));
    return p;
  }();
  const char* form = "expected START:STOP:COUNT with speeds > 0 (m/s) and a whole COUNT >= 1";
  if (parts.size() != 3) throw floquet::InputError("", "--speeds", form);
  const std::vector<double> v = parse_list({parts[0], parts[1], parts[2]}, "--speeds");
  const double count = v[2];
  if (!(v[0] > 0.0 && v[1] > 0.0 && count >= 1.0 && count == std::floor(count) && count <= 1000))
    throw floquet::InputError("", "--speeds", form);
  if (count == 1.0 && v[0] != v[1])
    throw floquet::InputError("", "--speeds", "COUNT 1 needs START = STOP");
  std::vector<double> speeds;
  for (int i = 0; i < static_cast<int>(count); ++i)
    speeds.push_back(count == 1.0 ? v[0] : v[0] + (v[1] - v[0]) * i / (count - 1.0));
  return speeds;
}

void print_summary(const VehicleLinearization& r, const std::string& file) {
  std::printf(
      "U %.4g m/s: mean u %.7f m/s at A %.4f rad, F_x %.4g N by the thrust map (drag %.4g N, %d "
      "trim "
      "iterations); %ld "
      "states, A fit residual %.2e, aliasing change %.2e; written to %s\n",
      r.swim.speed, r.swim.mean_speed, r.swim.amplitude, r.swim.surge_force, r.swim.drag_force,
      r.swim.trim_iterations, static_cast<long>(r.model.A.rows()), r.linearization.A_fit_residual,
      r.linearization.aliasing_change, file.c_str());
  for (const std::string& warning : r.warnings)
    std::cerr << "aqua: warning: U " << r.swim.speed << ": " << warning << "\n";
}

int run_single(const LinearizeArguments& a) {
  const VehicleLinearization r = linearize_vehicle(a.linear, a.linear.speed, "");
  std::vector<floquet::cli::OutputFile> outputs{{a.out, floquet::format_model(r.model), "--out"}};
  if (!a.report.empty())
    outputs.push_back({a.report, linear_report_json(r, a.linear.method), "--report"});
  floquet::cli::write_outputs(outputs);
  print_summary(r, a.out);
  return 0;
}

// One linearization per speed on up to hardware_concurrency threads; the files are written only
// after every speed succeeded, in speed order (deterministic output).
int run_schedule(const LinearizeArguments& a) {
  const std::vector<double> speeds = parse_speeds(a.speeds);
  check_linear_model_arguments(a.linear);
  std::vector<VehicleLinearization> results(speeds.size());
  std::vector<std::string> failures(speeds.size());
  std::size_t next = 0;
  std::mutex lock;
  auto worker = [&] {
    for (;;) {
      std::size_t i;
      {
        const std::lock_guard<std::mutex> guard(lock);
        if (next == speeds.size()) return;
        i = next++;
      }
      try {
        char tag[32];
        std::snprintf(tag, sizeof tag, "U %.4g: ", speeds[i]);
        results[i] = linearize_vehicle(a.linear, speeds[i], tag);
      } catch (const std::exception& e) {
        failures[i] = e.what();
      }
    }
  };
  const unsigned threads =
      std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), speeds.size()));
  {
    std::vector<std::jthread> pool;  // joined on leaving the scope, also if a start throws
    for (unsigned t = 0; t < threads; ++t)
      pool.emplace_back(worker);
  }
  for (std::size_t i = 0; i < speeds.size(); ++i)
    if (!failures[i].empty())
      throw floquet::NumericalError("U " + floquet::format_number(speeds[i], 6) +
                                    " m/s: " + failures[i]);
  write_schedule(a.out, speeds, results);
  for (std::size_t i = 0; i < speeds.size(); ++i)
    print_summary(results[i],
                  (std::filesystem::path(a.out) / schedule_file_name(speeds[i])).string());
  std::printf("index: %s\n", (std::filesystem::path(a.out) / "index.csv").c_str());
  return 0;
}

}  // namespace

Action add_linearize_command(CLI::App& app) {
  auto arguments = std::make_shared<LinearizeArguments>();
  LinearizeArguments& a = *arguments;
  CLI::App* command = app.add_subcommand(
      "linearize",
      "linear time-periodic model x' = A(t) x + B(t) f about the trimmed straight swim (thesis "
      "2.32-2.36)");
  add_linear_model_options(*command, a.linear);
  CLI::Option* speed = command->add_option("--speed", a.linear.speed, "surge speed U (m/s), > 0");
  CLI::Option* speeds = command->add_option(
      "--speeds", a.speeds,
      "START:STOP:COUNT: one model per speed for gain scheduling (in parallel); --out is then a "
      "folder that receives speed_<U>.yaml files and index.csv");
  speed->excludes(speeds);
  command
      ->add_option("--out", a.out, "output model file (floquet-model/1), or folder with --speeds")
      ->required();
  command
      ->add_option("--report", a.report,
                   "JSON report: trim, fit residual, aliasing, the thesis's numbers side by side")
      ->excludes(speeds);
  return [arguments, speed, speeds] {
    if (speed->count() + speeds->count() != 1)
      throw floquet::InputError("", "--speed", "give --speed U or --speeds START:STOP:COUNT");
    return arguments->speeds.empty() ? run_single(*arguments) : run_schedule(*arguments);
  };
}

}  // namespace aqua::cli
