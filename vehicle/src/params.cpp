#include "aqua/params.hpp"

#include <cmath>
#include <string>

#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/internal/yaml_reader.hpp"

namespace aqua {

using floquet::InputError;

VehicleParameters default_parameters() {
  return VehicleParameters{};
}

namespace {

class ParameterReader : public floquet::detail::YamlReader {
 public:
  using YamlReader::YamlReader;

  // Sets `target` from node[key] when present.
  void optional_number(const YAML::Node& node, const std::string& parent, const char* key,
                       double& target) const {
    if (node[key]) target = number(node[key], parent + "." + key);
  }
  void optional_integer(const YAML::Node& node, const std::string& parent, const char* key,
                        int& target) const {
    if (node[key]) target = integer(node[key], parent + "." + key);
  }
  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != 3)
      fail(node, field, "expected a list of three numbers [x, y, z], got " + kind(node));
    return {number(node[0], field + "[0]"), number(node[1], field + "[1]"),
            number(node[2], field + "[2]")};
  }
};

void read_body(const ParameterReader& r, const YAML::Node& node, BodyParameters& b) {
  r.require_keys(node, "body",
                 {"mass",   "dims",   "Ixx",    "Iyy",      "Izz",    "Xu_dot",       "Yv_dot",
                  "Zw_dot", "Lp_dot", "Mq_dot", "Nr_dot",   "Xu2",    "Yv2",          "Zw2",
                  "Lp2",    "Mq2",    "Nr2",    "Yuv_lift", "x_lift", "net_buoyancy", "cb_offset"});
  r.optional_number(node, "body", "mass", b.mass);
  if (node["dims"]) {
    const Eigen::Vector3d d = r.vector3(node["dims"], "body.dims");
    b.length = d[0];
    b.width = d[1];
    b.height = d[2];
    for (int i = 0; i < 3; ++i)
      if (d[i] <= 0.0)
        r.fail(node["dims"][i], "body.dims[" + std::to_string(i) + "]",
               "must be a positive length (m), got " + node["dims"][i].Scalar());
  }
  const std::pair<const char*, double*> numbers[] = {
      {"Ixx", &b.Ixx},           {"Iyy", &b.Iyy},       {"Izz", &b.Izz},
      {"Xu_dot", &b.Xu_dot},     {"Yv_dot", &b.Yv_dot}, {"Zw_dot", &b.Zw_dot},
      {"Lp_dot", &b.Lp_dot},     {"Mq_dot", &b.Mq_dot}, {"Nr_dot", &b.Nr_dot},
      {"Xu2", &b.Xu2},           {"Yv2", &b.Yv2},       {"Zw2", &b.Zw2},
      {"Lp2", &b.Lp2},           {"Mq2", &b.Mq2},       {"Nr2", &b.Nr2},
      {"Yuv_lift", &b.Yuv_lift}, {"x_lift", &b.x_lift}, {"net_buoyancy", &b.net_buoyancy}};
  for (const auto& [key, target] : numbers)
    r.optional_number(node, "body", key, *target);
  if (node["cb_offset"]) b.cb_offset = r.vector3(node["cb_offset"], "body.cb_offset");
}

void read_paddle(const ParameterReader& r, const YAML::Node& node, PaddleParameters& p) {
  r.require_keys(
      node, "paddle",
      {"length", "w1", "w2", "CDmax", "CLmax", "EI", "n_elements", "n_rigid", "thrust_fit",
       "motor_pd", "inflow_factor", "inflow_period_exponent", "wake_fraction"});
  const std::pair<const char*, double*> numbers[] = {
      {"length", &p.length},
      {"w1", &p.w1},
      {"w2", &p.w2},
      {"CDmax", &p.CDmax},
      {"CLmax", &p.CLmax},
      {"EI", &p.EI},
      {"inflow_factor", &p.inflow_factor},
      {"inflow_period_exponent", &p.inflow_period_exponent},
      {"wake_fraction", &p.wake_fraction}};
  for (const auto& [key, target] : numbers)
    r.optional_number(node, "paddle", key, *target);
  r.optional_integer(node, "paddle", "n_elements", p.n_elements);
  r.optional_integer(node, "paddle", "n_rigid", p.n_rigid);
  if (const YAML::Node fit = node["thrust_fit"]) {
    r.require_keys(fit, "paddle.thrust_fit", {"K1", "K2"});
    r.optional_number(fit, "paddle.thrust_fit", "K1", p.K1);
    r.optional_number(fit, "paddle.thrust_fit", "K2", p.K2);
  }
  if (const YAML::Node motor = node["motor_pd"]) {
    r.require_keys(motor, "paddle.motor_pd", {"kd", "kp"});
    r.optional_number(motor, "paddle.motor_pd", "kd", p.motor_kd);
    r.optional_number(motor, "paddle.motor_pd", "kp", p.motor_kp);
  }
}

void read_gait(const ParameterReader& r, const YAML::Node& node, GaitParameters& g) {
  r.require_keys(node, "gait",
                 {"delta", "A0", "P0", "weights", "k_yaw_from_Fy", "min_thrust_share"});
  if (const YAML::Node delta = node["delta"]) {
    r.require_keys(delta, "gait.delta", {"corners", "middle"});
    r.optional_number(delta, "gait.delta", "corners", g.delta_corners);
    r.optional_number(delta, "gait.delta", "middle", g.delta_middle);
  }
  r.optional_number(node, "gait", "A0", g.A0);
  r.optional_number(node, "gait", "P0", g.P0);
  if (const YAML::Node weights = node["weights"]) {
    r.require_keys(weights, "gait.weights", {"amplitude", "period"});
    r.optional_number(weights, "gait.weights", "amplitude", g.weight_amplitude);
    r.optional_number(weights, "gait.weights", "period", g.weight_period);
  }
  r.optional_number(node, "gait", "k_yaw_from_Fy", g.k_yaw_from_Fy);
  r.optional_number(node, "gait", "min_thrust_share", g.min_thrust_share);
}

// Errors found after reading point at the key's line when the file gave it.
class Validator {
 public:
  Validator(const VehicleParameters& p, const ParameterReader* reader, const YAML::Node* root)
      : p_(p), reader_(reader), root_(root) {}

  void require(bool ok, const std::string& field, const std::string& why) const {
    if (ok) return;
    if (reader_ != nullptr) {
      YAML::Node at = *root_;
      std::size_t start = 0;
      while (at.IsDefined() && start <= field.size()) {
        const std::size_t dot = field.find('.', start);
        const std::string key = field.substr(start, dot == std::string::npos ? dot : dot - start);
        const YAML::Node next = at.IsMap() ? at[key] : YAML::Node();
        if (!next.IsDefined()) break;
        at = next;
        if (dot == std::string::npos) break;
        start = dot + 1;
      }
      reader_->fail(at, field, why);
    }
    throw InputError(p_.source, field, why);
  }

 private:
  const VehicleParameters& p_;
  const ParameterReader* reader_;
  const YAML::Node* root_;
};

std::string show(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

void check(const VehicleParameters& p, const Validator& v) {
  const auto positive = [&](double x, const std::string& field, const char* unit) {
    v.require(std::isfinite(x) && x > 0.0, field,
              std::string("must be > 0 (") + unit + "), got " + show(x));
  };
  const auto non_positive = [&](double x, const std::string& field) {
    v.require(
        std::isfinite(x) && x <= 0.0, field,
        "must be <= 0 (Fossen's sign convention: hydrodynamic derivatives are negative), got " +
            show(x));
  };
  positive(p.rho, "rho", "kg/m^3");
  positive(p.gravity, "gravity", "m/s^2");
  const BodyParameters& b = p.body;
  positive(b.mass, "body.mass", "kg");
  positive(b.length, "body.dims", "m");
  positive(b.width, "body.dims", "m");
  positive(b.height, "body.dims", "m");
  positive(b.Ixx, "body.Ixx", "kg m^2");
  positive(b.Iyy, "body.Iyy", "kg m^2");
  positive(b.Izz, "body.Izz", "kg m^2");
  const std::pair<const char*, double> derivatives[] = {
      {"body.Xu_dot", b.Xu_dot},    {"body.Yv_dot", b.Yv_dot}, {"body.Zw_dot", b.Zw_dot},
      {"body.Lp_dot", b.Lp_dot},    {"body.Mq_dot", b.Mq_dot}, {"body.Nr_dot", b.Nr_dot},
      {"body.Xu2", b.Xu2},          {"body.Yv2", b.Yv2},       {"body.Zw2", b.Zw2},
      {"body.Lp2", b.Lp2},          {"body.Mq2", b.Mq2},       {"body.Nr2", b.Nr2},
      {"body.Yuv_lift", b.Yuv_lift}};
  for (const auto& [field, value] : derivatives)
    non_positive(value, field);
  v.require(std::isfinite(b.x_lift) && b.x_lift <= 0.0 && b.x_lift >= -0.5 * b.length,
            "body.x_lift",
            "must be between -L/2 and 0 (the stern half of the hull, m), got " + show(b.x_lift));
  v.require(std::isfinite(b.net_buoyancy), "body.net_buoyancy", "must be finite");
  v.require(b.cb_offset.allFinite() && b.cb_offset.norm() < b.length, "body.cb_offset",
            "must be finite and inside the body");

  const PaddleParameters& d = p.paddle;
  positive(d.length, "paddle.length", "m");
  positive(d.w1, "paddle.w1", "m");
  positive(d.w2, "paddle.w2", "m");
  v.require(std::isfinite(d.CDmax) && d.CDmax >= 0.0, "paddle.CDmax",
            "must be >= 0, got " + show(d.CDmax));
  v.require(std::isfinite(d.CLmax) && d.CLmax >= 0.0, "paddle.CLmax",
            "must be >= 0, got " + show(d.CLmax));
  positive(d.EI, "paddle.EI", "N m^2");
  v.require(d.n_elements >= 1 && d.n_elements <= 100000, "paddle.n_elements",
            "must be between 1 and 100000, got " + std::to_string(d.n_elements));
  v.require(d.n_rigid >= 0 && d.n_rigid <= d.n_elements, "paddle.n_rigid",
            "must be between 0 and n_elements (" + std::to_string(d.n_elements) + "), got " +
                std::to_string(d.n_rigid));
  positive(d.K1, "paddle.thrust_fit.K1", "dimensionless");
  v.require(std::isfinite(d.K2), "paddle.thrust_fit.K2", "must be finite");
  positive(d.motor_kd, "paddle.motor_pd.kd", "N m s");
  v.require(std::isfinite(d.motor_kp) && d.motor_kp >= 0.0, "paddle.motor_pd.kp",
            "must be >= 0 (N m), got " + show(d.motor_kp));
  v.require(std::isfinite(d.inflow_factor) && d.inflow_factor >= 0.0, "paddle.inflow_factor",
            "must be >= 0, got " + show(d.inflow_factor));
  v.require(std::isfinite(d.inflow_period_exponent) && std::abs(d.inflow_period_exponent) <= 4.0,
            "paddle.inflow_period_exponent",
            "must be within [-4, 4], got " + show(d.inflow_period_exponent));
  v.require(std::isfinite(d.wake_fraction) && d.wake_fraction >= 0.0 && d.wake_fraction <= 1.0,
            "paddle.wake_fraction", "must be within [0, 1], got " + show(d.wake_fraction));

  for (int i = 0; i < paddle_count; ++i)
    v.require(p.hips[i].allFinite() && p.hips[i].norm() < 10.0 * b.length,
              std::string("hips.") + paddle_names[i], "must be finite and near the body");

  const PaddleLimits& l = p.limits;
  positive(l.amplitude_max, "limits.amplitude_max", "rad");
  v.require(l.amplitude_max <= floquet::pi, "limits.amplitude_max",
            "must be at most pi rad (180 degrees), got " + show(l.amplitude_max));
  positive(l.period_min, "limits.period_min", "s");
  v.require(
      std::isfinite(l.period_max) && l.period_max > l.period_min, "limits.period_max",
      "must be > limits.period_min (" + show(l.period_min) + " s), got " + show(l.period_max));

  const GaitParameters& g = p.gait;
  v.require(std::isfinite(g.delta_corners), "gait.delta.corners", "must be finite");
  v.require(std::isfinite(g.delta_middle), "gait.delta.middle", "must be finite");
  v.require(std::isfinite(g.A0) && g.A0 > 0.0 && g.A0 <= l.amplitude_max, "gait.A0",
            "must be in (0, limits.amplitude_max] rad, got " + show(g.A0));
  v.require(std::isfinite(g.P0) && g.P0 >= l.period_min && g.P0 <= l.period_max, "gait.P0",
            "must be within [limits.period_min, limits.period_max] s, got " + show(g.P0));
  positive(g.weight_amplitude, "gait.weights.amplitude", "1/rad^2");
  positive(g.weight_period, "gait.weights.period", "1/s^2");
  v.require(std::isfinite(g.k_yaw_from_Fy) && g.k_yaw_from_Fy >= 0.0, "gait.k_yaw_from_Fy",
            "must be >= 0 (m), got " + show(g.k_yaw_from_Fy));
  v.require(
      std::isfinite(g.min_thrust_share) && g.min_thrust_share >= 0.0 && g.min_thrust_share < 1.0,
      "gait.min_thrust_share", "must be in [0, 1), got " + show(g.min_thrust_share));
}

}  // namespace

void validate(const VehicleParameters& parameters) {
  check(parameters, Validator(parameters, nullptr, nullptr));
}

VehicleParameters parse_parameters(const std::string& text, const std::string& source) {
  const YAML::Node root = floquet::detail::parse_yaml(text, source);
  const ParameterReader r(source, ".");
  if (!root.IsMap()) r.fail(root, "", "expected a mapping of parameter sections");
  if (!root["format"]) r.fail(root, "format", "missing (expected 'aqua-vehicle/1')");
  if (r.text(root["format"], "format") != "aqua-vehicle/1")
    r.fail(root["format"], "format",
           "unsupported format '" + root["format"].Scalar() + "' (expected 'aqua-vehicle/1')");
  r.require_keys(root, "",
                 {"format", "rho", "gravity", "body", "paddle", "hips", "gait", "limits"});

  VehicleParameters p;
  p.source = source;
  r.optional_number(root, "", "rho", p.rho);
  r.optional_number(root, "", "gravity", p.gravity);
  if (root["body"]) read_body(r, root["body"], p.body);
  if (root["paddle"]) read_paddle(r, root["paddle"], p.paddle);
  if (const YAML::Node hips = root["hips"]) {
    r.require_keys(hips, "hips",
                   {paddle_names[0], paddle_names[1], paddle_names[2], paddle_names[3],
                    paddle_names[4], paddle_names[5]});
    for (int i = 0; i < paddle_count; ++i)
      if (hips[paddle_names[i]])
        p.hips[i] = r.vector3(hips[paddle_names[i]], std::string("hips.") + paddle_names[i]);
  }
  if (root["gait"]) read_gait(r, root["gait"], p.gait);
  if (const YAML::Node limits = root["limits"]) {
    r.require_keys(limits, "limits", {"amplitude_max", "period_min", "period_max"});
    r.optional_number(limits, "limits", "amplitude_max", p.limits.amplitude_max);
    r.optional_number(limits, "limits", "period_min", p.limits.period_min);
    r.optional_number(limits, "limits", "period_max", p.limits.period_max);
  }
  check(p, Validator(p, &r, &root));
  return p;
}

VehicleParameters load_parameters(const std::filesystem::path& path) {
  return parse_parameters(floquet::detail::read_input_file(path, "vehicle parameter file"),
                          path.string());
}

}  // namespace aqua
