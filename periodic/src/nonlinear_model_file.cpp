#include "floquet/nonlinear_model_file.hpp"

#include <fstream>
#include <functional>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include "compiled_expression.hpp"
#include "floquet/constants.hpp"
#include "floquet/errors.hpp"
#include "floquet/input_limits.hpp"
#include "floquet/internal/yaml_reader.hpp"

namespace floquet {
namespace {

const std::string format_tag = "floquet-nonlinear/1";

// Compiled expressions with the variable storage muParser binds to (never moved once bound).
struct Evaluator {
  std::vector<double> x, u;
  double t = 0.0;
  std::vector<detail::CompiledExpression> equations, nominal;
};

// The evaluators of one model, shared by every copy of its NonlinearSystem: an evaluation takes a
// free one (compiling another when all are busy), so that copies used from several threads never
// write the same variable storage (an Evaluator is not thread-safe: muParser reads x, u, t from
// it).
class EvaluatorPool {
 public:
  EvaluatorPool(std::unique_ptr<Evaluator> first, std::function<std::unique_ptr<Evaluator>()> make)
      : make_(std::move(make)) {
    free_.push_back(std::move(first));
  }
  template <class Use>
  Eigen::VectorXd with_evaluator(Use use) {
    std::unique_ptr<Evaluator> e = take();
    Eigen::VectorXd result = use(*e);
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(e));
    return result;
  }

 private:
  std::unique_ptr<Evaluator> take() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        std::unique_ptr<Evaluator> e = std::move(free_.back());
        free_.pop_back();
        return e;
      }
    }
    return make_();  // outside the lock: compiling takes a while
  }
  std::function<std::unique_ptr<Evaluator>()> make_;
  std::mutex mutex_;
  std::vector<std::unique_ptr<Evaluator>> free_;
};

bool valid_identifier(const std::string& name) {
  static const std::regex identifier("[A-Za-z_][A-Za-z0-9_]*");
  return std::regex_match(name, identifier);
}

class NonlinearReader : public detail::YamlReader {
 public:
  using YamlReader::YamlReader;

  NonlinearModel model(const YAML::Node& root) const {
    check_format(root);
    NonlinearModel m;
    if (root["name"]) m.name = text(root["name"], "name");
    m.period = period(root, m.omega);
    std::set<std::string> used{"t"};
    read_parameters(root, m, used);
    read_states(root, m, used);
    read_inputs(root, m, used);
    const std::vector<YAML::Node> equation_nodes = read_equations(root, m);
    std::unique_ptr<Evaluator> first = compile(m, equation_nodes, inputs_nodes(root));
    // Further evaluators repeat the compilation, which succeeded once (no node is needed).
    auto make = [m, equation_nodes, nodes = inputs_nodes(root), reader = *this] {
      return reader.compile(m, equation_nodes, nodes);
    };
    bind_system(m, std::make_shared<EvaluatorPool>(std::move(first), std::move(make)));
    return m;
  }

 private:
  void check_format(const YAML::Node& root) const {
    if (!root.IsDefined() || root.IsNull()) throw InputError(file_, "", "empty file (no model)");
    if (!root.IsMap()) fail(root, "", "expected a mapping at the top level, got " + kind(root));
    if (!root["format"]) fail(root, "format", "missing (must be '" + format_tag + "')");
    if (text(root["format"], "format") != format_tag)
      fail(root["format"], "format",
           "must be '" + format_tag + "', got '" + root["format"].Scalar() + "'");
    require_keys(
        root, "",
        {"format", "name", "period", "omega", "parameters", "states", "inputs", "equations"});
  }

  // A new name for a parameter, state or input: valid and not used before (t is taken).
  void claim(std::set<std::string>& used, const YAML::Node& at, const std::string& field,
             const std::string& name) const {
    if (!valid_identifier(name))
      fail(at, field, "'" + name + "' is not a valid name (letters, digits, _)");
    if (!used.insert(name).second)
      fail(at, field, "the name '" + name + "' is already used (or is t)");
  }

  void read_parameters(const YAML::Node& root, NonlinearModel& m,
                       std::set<std::string>& used) const {
    if (!root["parameters"]) return;
    const YAML::Node p = root["parameters"];
    if (!p.IsMap()) fail(p, "parameters", "expected a mapping of names to numbers, got " + kind(p));
    for (const auto& entry : p) {
      const std::string name = entry.first.Scalar();
      claim(used, entry.first, "parameters." + name, name);
      m.parameters[name] = number(entry.second, "parameters." + name);
    }
  }

  void read_states(const YAML::Node& root, NonlinearModel& m, std::set<std::string>& used) const {
    if (!root["states"]) fail(root, "states", "missing");
    const YAML::Node states = root["states"];
    if (!states.IsSequence() || states.size() == 0)
      fail(states, "states", "expected a non-empty list of {name, guess}");
    std::vector<double> guess;
    for (std::size_t i = 0; i < states.size(); ++i) {
      const std::string field = "states[" + std::to_string(i) + "]";
      require_keys(states[i], field, {"name", "guess", "drift"});
      if (!states[i]["name"]) fail(states[i], field + ".name", "missing");
      const std::string name = text(states[i]["name"], field + ".name");
      claim(used, states[i]["name"], field + ".name", name);
      m.states.push_back(name);
      guess.push_back(states[i]["guess"] ? number(states[i]["guess"], field + ".guess") : 0.0);
      bool drift = false;
      if (states[i]["drift"]) {
        const std::string flag = text(states[i]["drift"], field + ".drift");
        if (flag != "true" && flag != "false")
          fail(states[i]["drift"], field + ".drift", "must be true or false");
        drift = flag == "true";
      }
      m.system.drift.push_back(drift);
    }
    m.guess = Eigen::Map<Eigen::VectorXd>(guess.data(), static_cast<Eigen::Index>(guess.size()));
  }

  void read_inputs(const YAML::Node& root, NonlinearModel& m, std::set<std::string>& used) const {
    if (!root["inputs"]) return;
    const YAML::Node inputs = root["inputs"];
    if (!inputs.IsSequence()) fail(inputs, "inputs", "expected a list of {name, nominal}");
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const std::string field = "inputs[" + std::to_string(i) + "]";
      require_keys(inputs[i], field, {"name", "nominal"});
      if (!inputs[i]["name"]) fail(inputs[i], field + ".name", "missing");
      const std::string name = text(inputs[i]["name"], field + ".name");
      claim(used, inputs[i]["name"], field + ".name", name);
      m.inputs.push_back(name);
      m.nominal_inputs.push_back(
          inputs[i]["nominal"] ? text(inputs[i]["nominal"], field + ".nominal") : "0");
    }
  }

  // One expression per state, in state order; returns their nodes for the messages.
  std::vector<YAML::Node> read_equations(const YAML::Node& root, NonlinearModel& m) const {
    if (!root["equations"]) fail(root, "equations", "missing");
    const YAML::Node equations = root["equations"];
    if (!equations.IsMap())
      fail(equations, "equations", "expected a mapping of state names to expressions");
    m.equations.assign(m.states.size(), "");
    std::vector<YAML::Node> equation_nodes(m.states.size());
    for (const auto& entry : equations) {
      const std::string name = entry.first.Scalar();
      const auto it = std::find(m.states.begin(), m.states.end(), name);
      if (it == m.states.end())
        fail(entry.first, "equations." + name, "no state is called '" + name + "'");
      const std::size_t k = static_cast<std::size_t>(it - m.states.begin());
      if (!m.equations[k].empty()) fail(entry.first, "equations." + name, "duplicate equation");
      m.equations[k] = text(entry.second, "equations." + name);
      if (m.equations[k].empty()) fail(entry.second, "equations." + name, "empty expression");
      equation_nodes[k] = entry.second;
    }
    for (std::size_t k = 0; k < m.states.size(); ++k)
      if (m.equations[k].empty())
        fail(equations, "equations", "no equation for state '" + m.states[k] + "'");
    return equation_nodes;
  }

  std::vector<YAML::Node> inputs_nodes(const YAML::Node& root) const {
    std::vector<YAML::Node> nodes;
    if (root["inputs"])
      for (std::size_t i = 0; i < root["inputs"].size(); ++i)
        nodes.push_back(root["inputs"][i]);
    return nodes;
  }

  // Defines t, the parameters, pi and (with_states) the state and input variables in p.
  static void prepare(const NonlinearModel& m, Evaluator& e, detail::CompiledExpression& p,
                      bool with_states) {
    p.define_variable("t", &e.t);
    for (const auto& [name, value] : m.parameters)
      p.define_constant(name, value);
    if (!m.parameters.count("pi")) p.define_constant("pi", floquet::pi);
    if (!with_states) return;
    for (std::size_t i = 0; i < m.states.size(); ++i)
      p.define_variable(m.states[i], &e.x[i]);
    for (std::size_t i = 0; i < m.inputs.size(); ++i)
      p.define_variable(m.inputs[i], &e.u[i]);
  }

  // Every expression compiled and evaluated once (the nominal inputs at t = 0, the equations at
  // the guess), so that unknown names and non-finite values are reported with their node.
  std::unique_ptr<Evaluator> compile(const NonlinearModel& m,
                                     const std::vector<YAML::Node>& equation_nodes,
                                     const std::vector<YAML::Node>& input_nodes) const {
    auto e = std::make_unique<Evaluator>();
    e->x.assign(m.states.size(), 0.0);
    e->u.assign(m.inputs.size(), 0.0);
    e->equations.resize(m.states.size());
    e->nominal.resize(m.inputs.size());
    e->t = 0.0;
    for (std::size_t i = 0; i < m.inputs.size(); ++i) {
      const std::string field = "inputs[" + std::to_string(i) + "].nominal";
      input_limits::check_expression(m.nominal_inputs[i], file(), field,
                                     line_of(input_nodes[i]["nominal"]));
      try {
        prepare(m, *e, e->nominal[i], false);
        e->nominal[i].set(m.nominal_inputs[i]);
        e->u[i] = e->nominal[i].evaluate();
      } catch (const detail::ExpressionError& error) {
        fail(input_nodes[i]["nominal"], field,
             "in \"" + m.nominal_inputs[i] + "\": " + error.what());
      }
      if (!std::isfinite(e->u[i]))
        fail(input_nodes[i]["nominal"], field,
             "\"" + m.nominal_inputs[i] + "\" is not finite at t = 0");
    }
    for (std::size_t i = 0; i < m.states.size(); ++i)
      e->x[i] = m.guess[static_cast<Eigen::Index>(i)];
    for (std::size_t k = 0; k < m.states.size(); ++k) {
      const std::string field = "equations." + m.states[k];
      double value = 0.0;
      input_limits::check_expression(m.equations[k], file(), field, line_of(equation_nodes[k]));
      try {
        prepare(m, *e, e->equations[k], true);
        e->equations[k].set(m.equations[k]);
        value = e->equations[k].evaluate();
      } catch (const detail::ExpressionError& error) {
        fail(equation_nodes[k], field, "in \"" + m.equations[k] + "\": " + error.what());
      }
      if (!std::isfinite(value))
        fail(equation_nodes[k], field,
             "\"" + m.equations[k] + "\" is not finite at the guess (t = 0)");
    }
    return e;
  }

  // The NonlinearSystem's callables evaluate the compiled expressions.
  static void bind_system(NonlinearModel& m, const std::shared_ptr<EvaluatorPool>& pool) {
    NonlinearSystem& s = m.system;
    s.period = m.period;
    s.states = static_cast<Eigen::Index>(m.states.size());
    s.inputs = static_cast<Eigen::Index>(m.inputs.size());
    s.rhs = [pool](const Eigen::VectorXd& x, const Eigen::VectorXd& u, double t) {
      return pool->with_evaluator([&](Evaluator& e) {
        std::copy(x.data(), x.data() + x.size(), e.x.begin());
        std::copy(u.data(), u.data() + u.size(), e.u.begin());
        e.t = t;
        Eigen::VectorXd dx(static_cast<Eigen::Index>(e.equations.size()));
        for (std::size_t k = 0; k < e.equations.size(); ++k)
          dx[static_cast<Eigen::Index>(k)] = e.equations[k].evaluate();
        return dx;
      });
    };
    if (!m.inputs.empty())
      s.nominal_input = [pool](double t) {
        return pool->with_evaluator([&](Evaluator& e) {
          e.t = t;
          Eigen::VectorXd u(static_cast<Eigen::Index>(e.nominal.size()));
          for (std::size_t k = 0; k < e.nominal.size(); ++k)
            u[static_cast<Eigen::Index>(k)] = e.nominal[k].evaluate();
          return u;
        });
      };
  }
};

}  // namespace

NonlinearModel parse_nonlinear_model(const std::string& text, const std::string& source) {
  return NonlinearReader(source, ".").model(detail::parse_yaml(text, source));
}

NonlinearModel load_nonlinear_model(const std::filesystem::path& path) {
  return parse_nonlinear_model(detail::read_input_file(path), path.string());
}

}  // namespace floquet
