#include "aqua/controllers/pid_gains_file.hpp"

#include <array>

#include "floquet/errors.hpp"
#include "floquet/format.hpp"
#include "floquet/internal/yaml_reader.hpp"

namespace aqua {
namespace {

constexpr std::array<const char*, 6> dof_names = {"x", "y", "z", "roll", "pitch", "yaw"};

// One of Kd, Kp, KI: a list of six replaces `gains`, a mapping by degree of freedom overrides
// the entries it names.
void read_gain_vector(const floquet::detail::YamlReader& r, const YAML::Node& node,
                      const std::string& field, Vector6& gains) {
  const auto checked = [&](const YAML::Node& at, const std::string& where) {
    const double value = r.number(at, where);
    if (value < 0.0)
      r.fail(at, where, "must be a finite number >= 0, got " + floquet::format_number(value, 6));
    return value;
  };
  if (node.IsSequence()) {
    if (node.size() != 6)
      r.fail(node, field,
             "expected six gains [x, y, z, roll, pitch, yaw], got " + std::to_string(node.size()));
    for (int i = 0; i < 6; ++i)
      gains[i] = checked(node[i], field + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap())
    r.fail(
        node, field,
        "expected six gains [x, y, z, roll, pitch, yaw] or a mapping by degree of freedom, got " +
            r.kind(node));
  r.require_keys(node, field, {dof_names.begin(), dof_names.end()});
  for (int i = 0; i < 6; ++i)
    if (const YAML::Node value = node[dof_names[i]])
      gains[i] = checked(value, field + "." + dof_names[i]);
}

}  // namespace

PidGains parse_pid_gains(const std::string& text, const std::string& source) {
  const YAML::Node root = floquet::detail::parse_yaml(text, source);
  const floquet::detail::YamlReader r(source, ".");
  if (!root.IsMap()) r.fail(root, "", "expected a mapping with format, base, Kd, Kp and KI");
  r.require_keys(root, "", {"format", "base", "Kd", "Kp", "KI"});
  if (!root["format"]) r.fail(root, "format", "missing (expected 'aqua-pid-gains/1')");
  if (r.text(root["format"], "format") != "aqua-pid-gains/1")
    r.fail(root["format"], "format",
           "unsupported format '" + root["format"].Scalar() + "' (expected 'aqua-pid-gains/1')");
  PidGains gains = aqua_model_gains();
  if (const YAML::Node base = root["base"]) {
    const std::string name = r.text(base, "base");
    const std::optional<PidGains> preset = pid_gains_preset(name);
    if (!preset)
      r.fail(base, "base",
             "unknown preset '" + name + "' (known: " + pid_gains_preset_names() + ")");
    gains = *preset;
  }
  if (root["Kd"]) read_gain_vector(r, root["Kd"], "Kd", gains.Kd);
  if (root["Kp"]) read_gain_vector(r, root["Kp"], "Kp", gains.Kp);
  if (root["KI"]) read_gain_vector(r, root["KI"], "KI", gains.KI);
  return gains;
}

PidGains load_pid_gains(const std::filesystem::path& path) {
  return parse_pid_gains(floquet::detail::read_input_file(path, "PID gains file"), path.string());
}

}  // namespace aqua
