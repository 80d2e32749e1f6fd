#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "aqua/allocation.hpp"
#include "commands.hpp"
#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "json_writer.hpp"
#include "reverse_choice.hpp"

namespace aqua::cli {
namespace {

struct ReverseArguments {
  ModelOptions model;
  std::vector<std::string> force;
  double speed = 0.0;
  bool json = false;
  bool allow_fallback = false;
  bool thesis_law = false;                  // --reverse-model thesis-law
  std::string reverse_model = "force-map";  // reverse_choice.hpp
  bool reverse_given = false;
};

int run(const ReverseArguments& a) {
  using floquet::InputError;
  const VehicleParameters parameters = load(a.model);
  const std::vector<double> f = parse_list(a.force, "--force");
  if (f.size() != 6) throw InputError("", "--force", "expected six values Fx,Fy,Fz,Mx,My,Mz");
  if (!std::isfinite(a.speed) || std::abs(a.speed) > 5.0)
    throw InputError("", "--speed", "must be finite and within +-5 m/s");
  const Vector6 force = Eigen::Map<const Vector6>(f.data());
  if (a.thesis_law && a.reverse_given)
    throw InputError("", "--thesis-law/--reverse-model", "give at most one");
  const ReverseModelChoice reverse(parameters, a.thesis_law ? "thesis-law" : a.reverse_model,
                                   motor_model(a.model));
  const ReverseSolution r = reverse.solve(force, a.speed);
  const bool on_law = reverse.name() == "thesis-law";
  const char* range_note =
      on_law ? " (outside the 0.75-2.35 kg/s fit range)" : " (axial speed outside the thrust map)";
  const char* fallback_note = reverse.name() == "force-map"
                                  ? " (--allow-fallback reports the closest force it can give)"
                                  : " (--allow-fallback returns A0, P0 as the thesis does)";
  if (!r.converged() && !a.allow_fallback)
    for (int i = 0; i < paddle_count; ++i)
      if (r.paddles[i].status == PaddleMotionStatus::fallback || !r.paddles[i].reason.empty())
        throw InputError("", "--force",
                         std::string("the paddles cannot produce this force: paddle ") +
                             paddle_names[i] + ": " + r.paddles[i].reason + fallback_note);
  warn_if_yaw_limited(r.allocation);
  if (a.json) {
    floquet::cli::JsonWriter w;
    w.begin_object();
    w.key("speed").value(a.speed);
    w.key("thrust_model").value(reverse.json_name());
    w.key("command").inline_array(r.allocation.command.data(), 6);
    w.key("achieved").inline_array(r.allocation.achieved.data(), 6);
    w.key("allocation_residual").value(r.allocation.residual);
    w.key("yaw_scale").value(r.allocation.yaw_scale);
    w.key("any_fallback").value(!r.converged());
    w.key("paddles").begin_array();
    for (int i = 0; i < paddle_count; ++i) {
      const PaddleMotion& m = r.paddles[i];
      w.begin_object();
      w.key("name").value(paddle_names[i]);
      w.key("fx").value(r.allocation.paddle_forces[i]);
      w.key("fz").value(r.allocation.paddle_forces[6 + i]);
      w.key("thrust").value(m.thrust);
      w.key("offset").value(m.offset);
      w.key("amplitude").value(m.amplitude);
      w.key("period").value(m.period);
      w.key("axial_speed").value(m.axial_speed);
      w.key("mass_flow_rate").value(m.mass_flow_rate);
      w.key("in_fit_range").value(m.in_fit_range);
      w.key("status").value(to_string(m.status));
      w.key("reason").value(m.reason);
      w.end_object();
    }
    w.end_array();
    w.end_object();
    std::cout << w.str() << "\n";
    return 0;
  }
  const Vector6& c = r.allocation.command;
  std::printf(
      "command after (2.26): Fx %.4g  Fz %.4g N;  Mx %.4g  My %.4g  Mz %.4g N m "
      "(allocation residual %.1e)\n",
      c[0], c[2], c[3], c[4], c[5], r.allocation.residual);

  std::printf("%-13s %9s %9s %9s %10s %12s %9s %10s  %s\n", "paddle", "fx (N)", "fz (N)", "T (N)",
              "offset deg", "amplitude deg", "period s", "flow kg/s", "status");
  for (int i = 0; i < paddle_count; ++i) {
    const PaddleMotion& m = r.paddles[i];
    std::printf("%-13s %9.4f %9.4f %9.4f %10.3f %12.3f %9.4f %10.4f  %s%s\n", paddle_names[i],
                r.allocation.paddle_forces[i], r.allocation.paddle_forces[6 + i], m.thrust,
                m.offset / degrees, m.amplitude / degrees, m.period, m.mass_flow_rate,
                to_string(m.status),
                m.status != PaddleMotionStatus::idle && !m.in_fit_range ? range_note : "");
  }
  return 0;
}

}  // namespace

Action add_reverse_command(CLI::App& app) {
  auto arguments = std::make_shared<ReverseArguments>();
  CLI::App* command =
      app.add_subcommand("reverse", "paddle motion (A, P, offset) for a body force command");
  ReverseArguments& a = *arguments;
  add_model_options(*command, a.model);
  command->add_option("--force", a.force, "Fx,Fy,Fz,Mx,My,Mz (N, N m)")
      ->required()
      ->delimiter(',')
      ->allow_extra_args(false);
  command->add_option("--speed", a.speed, "surge speed U (m/s)");
  command->add_flag("--json", a.json, "machine-readable output");
  command->add_flag("--allow-fallback", a.allow_fallback,
                    "report paddles with no solution instead of failing (the closest force "
                    "they give on the force map; A0, P0 on the thrust map and the law)");
  command
      ->add_option("--reverse-model", a.reverse_model,
                   std::string("the reverse model, ") + reverse_model_help +
                       " (the maps are computed at start, ~3 s and ~1 s)")
      ->check(CLI::IsMember({"force-map", "thrust-map", "thesis-law"}));
  command->add_flag("--thesis-law", a.thesis_law,
                    "--reverse-model thesis-law (the thesis's thrust law 2.29)");
  return [arguments, command] {
    arguments->reverse_given = command->count("--reverse-model") > 0;
    return run(*arguments);
  };
}

}  // namespace aqua::cli
