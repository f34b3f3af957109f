// The fuzzy neural network: build-time validation, forward evaluation, exact gradients.
#include "fuzzygait/learn/network.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>

namespace fuzzygait::learn {
namespace {

void fail(Diagnostics& errors, std::string message) { errors.push_back({"", 0, 0, std::move(message)}); }

std::string term_label(std::size_t input, std::size_t term) {
  return "input " + std::to_string(input + 1) + " term " + std::to_string(term + 1);
}

// The shape must be one fuzzylite draws as intended: positive widths, ordered vertices, its position
// inside the input's range (so that training starts from, and keeps, a readable controller).
void check_term(const TermDescription& term, const InputDescription& input, const std::string& label,
                Diagnostics& errors) {
  const auto& p = term.parameters;
  if (!is_learnable(term.type)) {
    const auto count = fuzzy::parameter_count(term.type);
    if (!is_fixed_shape(term.type))
      fail(errors, label + ": " + std::string(fuzzy::to_string(term.type)) +
                       " terms depend on more than the input: they cannot be in the network");
    else if (count ? p.size() != *count : (p.size() < 2 || p.size() % 2 != 0))
      fail(errors, label + ": wrong number of parameters for a " + std::string(fuzzy::to_string(term.type)) + " term");
    return;  // a fixed term: kept as it is
  }
  if (!(term.height > 0.0) || !std::isfinite(term.height)) fail(errors, label + ": height must be positive");
  if (p.size() != learnable_parameter_count(term.type)) {
    fail(errors, label + ": " + std::string(fuzzy::to_string(term.type)) + " takes " + std::to_string(learnable_parameter_count(term.type)) +
                     " parameters, found " + std::to_string(p.size()));
    return;
  }
  if (!std::all_of(p.begin(), p.end(), [](double v) { return std::isfinite(v); })) {
    fail(errors, label + ": parameters must be finite numbers");
    return;
  }
  switch (term.type) {
    case TermType::Bell:
      if (p[1] <= 0.0 || p[2] <= 0.0) fail(errors, label + ": Bell width and slope must be positive");
      break;
    case TermType::Gaussian:
      if (p[1] <= 0.0) fail(errors, label + ": Gaussian standard deviation must be positive");
      break;
    case TermType::Triangle:
    case TermType::Trapezoid:
      if (!std::is_sorted(p.begin(), p.end()) || p.back() <= p.front())
        fail(errors, label + ": " + std::string(fuzzy::to_string(term.type)) + " vertices must be increasing with a positive base");
      break;
    default: break;
  }
  const double position = term_position(term.type, p.data());
  if (position < input.minimum || position > input.maximum)
    fail(errors, label + ": its position " + std::to_string(position) + " lies outside the range [" +
                     std::to_string(input.minimum) + ", " + std::to_string(input.maximum) + "]");
}

void check_description(const NetworkDescription& d, Diagnostics& errors) {
  const std::size_t n = d.inputs.size();
  if (n == 0) fail(errors, "the network has no inputs");
  for (std::size_t j = 0; j < n; ++j) {
    const auto& input = d.inputs[j];
    if (!(input.minimum < input.maximum) || !std::isfinite(input.minimum) || !std::isfinite(input.maximum))
      fail(errors, "input " + std::to_string(j + 1) + ": range must be finite with minimum < maximum");
    else if (input.terms.empty())
      fail(errors, "input " + std::to_string(j + 1) + " has no terms");
    for (std::size_t t = 0; t < input.terms.size(); ++t) check_term(input.terms[t], input, term_label(j, t), errors);
  }
  if (d.consequents.empty()) fail(errors, "the network has no consequents");
  for (std::size_t k = 0; k < d.consequents.size(); ++k) {
    const auto& c = d.consequents[k];
    const std::size_t expected = c.kind == ConsequentKind::Linear ? n + 1 : 1;
    if (c.coefficients.size() != expected)
      fail(errors, "consequent " + std::to_string(k + 1) + " needs " + std::to_string(expected) + " coefficients, found " +
                       std::to_string(c.coefficients.size()));
    if (!(c.area > 0.0) || !std::isfinite(c.area))
      fail(errors, "consequent " + std::to_string(k + 1) + ": area must be positive");
    if (!(c.lowest <= c.highest)) fail(errors, "consequent " + std::to_string(k + 1) + ": bounds must be lowest <= highest");
  }
  if (d.rules.empty()) fail(errors, "the network has no rules");
  for (std::size_t i = 0; i < d.rules.size(); ++i) {
    const auto& rule = d.rules[i];
    const std::string label = "rule " + std::to_string(i + 1);
    if (rule.antecedent.size() != n) {
      fail(errors, label + ": names " + std::to_string(rule.antecedent.size()) + " inputs, the network has " +
                       std::to_string(n));
      continue;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const int t = rule.antecedent[j];
      if (t != kAnyTerm && (t < 0 || static_cast<std::size_t>(t) >= d.inputs[j].terms.size()))
        fail(errors, label + ": input " + std::to_string(j + 1) + " has no term " + std::to_string(t + 1));
    }
    if (rule.consequent >= d.consequents.size()) fail(errors, label + ": no consequent " + std::to_string(rule.consequent + 1));
    if (!(rule.weight >= 0.0) || !std::isfinite(rule.weight)) fail(errors, label + ": weight must be finite and >= 0");
  }
  if (!(d.activation_threshold >= 0.0)) fail(errors, "activation threshold must be >= 0");
}

}  // namespace

double term_position(TermType shape, const double* p) {
  switch (shape) {
    case TermType::Bell:
    case TermType::Gaussian: return p[0];
    case TermType::Triangle: return p[1];
    case TermType::Trapezoid: return 0.5 * (p[1] + p[2]);
    default: return 0.0;
  }
}

Result<Network> Network::build(const NetworkDescription& d) {
  Diagnostics errors;
  check_description(d, errors);
  if (!errors.empty()) return errors;

  Network net;
  net.input_count_ = d.inputs.size();
  net.activation_threshold_ = d.activation_threshold;
  net.default_output_ = d.default_output;
  net.input_term_begin_.push_back(0);
  for (std::size_t j = 0; j < d.inputs.size(); ++j) {
    const auto& input = d.inputs[j];
    net.input_minimum_.push_back(input.minimum);
    net.input_maximum_.push_back(input.maximum);
    net.input_lock_range_.push_back(input.lock_range ? 1 : 0);
    const std::size_t first = net.term_shape_.size();
    for (const auto& term : input.terms) {
      net.term_shape_.push_back(term.type);
      net.term_height_.push_back(term.height);
      net.term_parameter_count_.push_back(term.parameters.size());
      net.term_offset_.push_back(net.parameters_.size());
      net.term_input_.push_back(j);
      net.parameters_.insert(net.parameters_.end(), term.parameters.begin(), term.parameters.end());
    }
    net.input_term_begin_.push_back(net.term_shape_.size());
    std::vector<std::size_t> order(input.terms.size());
    std::iota(order.begin(), order.end(), first);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return term_position(net.term_shape_[a], &net.parameters_[net.term_offset_[a]]) <
             term_position(net.term_shape_[b], &net.parameters_[net.term_offset_[b]]);
    });
    net.input_term_order_.insert(net.input_term_order_.end(), order.begin(), order.end());
  }
  net.premise_count_ = net.parameters_.size();
  net.consequent_offset_.push_back(0);
  for (const auto& c : d.consequents) {
    net.consequent_kind_.push_back(c.kind);
    net.consequent_area_.push_back(c.area);
    net.consequent_lowest_.push_back(c.lowest);
    net.consequent_highest_.push_back(c.highest);
    net.parameters_.insert(net.parameters_.end(), c.coefficients.begin(), c.coefficients.end());
    net.consequent_offset_.push_back(net.parameters_.size() - net.premise_count_);
  }
  for (const auto& rule : d.rules) {
    for (std::size_t j = 0; j < rule.antecedent.size(); ++j) {
      const int t = rule.antecedent[j];
      net.rule_antecedent_.push_back(t == kAnyTerm ? kAnyTerm : static_cast<int>(net.input_term_begin_[j]) + t);
    }
    net.rule_weight_.push_back(rule.weight);
    net.rule_consequent_.push_back(rule.consequent);
  }
  return net;
}

NetworkDescription Network::describe() const {
  NetworkDescription d;
  d.activation_threshold = activation_threshold_;
  d.default_output = default_output_;
  for (std::size_t j = 0; j < input_count_; ++j) {
    InputDescription input{input_minimum_[j], input_maximum_[j], {}, input_lock_range_[j] != 0};
    for (std::size_t t = input_term_begin_[j]; t < input_term_begin_[j + 1]; ++t) {
      const double* p = &parameters_[term_offset_[t]];
      input.terms.push_back({term_shape_[t], {p, p + term_parameter_count_[t]}, term_height_[t]});
    }
    d.inputs.push_back(std::move(input));
  }
  for (std::size_t k = 0; k < consequent_count(); ++k) {
    const double* p = &parameters_[premise_count_ + consequent_offset_[k]];
    const double* end = &parameters_[0] + premise_count_ + consequent_offset_[k + 1];
    d.consequents.push_back(
        {consequent_kind_[k], {p, end}, consequent_area_[k], consequent_lowest_[k], consequent_highest_[k]});
  }
  for (std::size_t i = 0; i < rule_count(); ++i) {
    RuleDescription rule{{}, rule_consequent_[i], rule_weight_[i]};
    for (std::size_t j = 0; j < input_count_; ++j) {
      const int t = rule_antecedent_[i * input_count_ + j];
      rule.antecedent.push_back(t == kAnyTerm ? kAnyTerm : t - static_cast<int>(input_term_begin_[j]));
    }
    d.rules.push_back(std::move(rule));
  }
  return d;
}

void Network::set_parameters(std::span<const double> values) {
  assert(values.size() == parameters_.size());
  std::copy(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(premise_count_), parameters_.begin());
  constrain_premise();
  set_consequent_parameters(values.subspan(premise_count_));
}

void Network::set_consequent_parameters(std::span<const double> values) {
  assert(values.size() == consequent_parameter_count());
  std::copy(values.begin(), values.end(), parameters_.begin() + static_cast<std::ptrdiff_t>(premise_count_));
  for (std::size_t k = 0; k < consequent_count(); ++k) {
    if (consequent_kind_[k] != ConsequentKind::Constant) continue;
    double& c = parameters_[premise_count_ + consequent_offset_[k]];
    c = std::clamp(c, consequent_lowest_[k], consequent_highest_[k]);
  }
}

Network::Workspace Network::make_workspace() const {
  Workspace ws;
  ws.membership.resize(term_count());
  ws.membership_gradient.resize(premise_count_);
  ws.strength.resize(rule_count());
  ws.consequent_value.resize(consequent_count());
  ws.output_by_membership.resize(term_count());
  return ws;
}

void Network::fuzzify(std::span<const double> x, std::span<double> mu, std::span<double> mu_gradient) const noexcept {
  const bool with_gradient = !mu_gradient.empty();
  for (std::size_t t = 0; t < term_count(); ++t) {
    const std::size_t offset = term_offset_[t];
    const std::size_t j = term_input_[t];
    // fuzzylite clamps an input with lock-range into its range before fuzzifying it.
    const double value = input_lock_range_[j] ? std::clamp(x[j], input_minimum_[j], input_maximum_[j]) : x[j];
    mu[t] = membership(term_shape_[t], &parameters_[offset], term_parameter_count_[t], term_height_[t], value,
                       with_gradient ? &mu_gradient[offset] : nullptr);
  }
}

// Layers 2 and 3 before normalization: the rule strengths W_i A_k(i); returns their sum.
double Network::strengths(std::span<const double> mu, Workspace& ws) const noexcept {
  double total = 0.0;
  for (std::size_t i = 0; i < rule_count(); ++i) {
    double w = rule_weight_[i];
    const int* antecedent = &rule_antecedent_[i * input_count_];
    for (std::size_t j = 0; j < input_count_; ++j)
      if (antecedent[j] != kAnyTerm) w *= mu[static_cast<std::size_t>(antecedent[j])];
    // fuzzylite 6 ignores a rule whose activation degree is below its epsilon.
    const double strength = w >= activation_threshold_ ? w * consequent_area_[rule_consequent_[i]] : 0.0;
    ws.strength[i] = strength;
    total += strength;
  }
  return total;
}

void Network::consequent_values(std::span<const double> x, Workspace& ws) const noexcept {
  for (std::size_t k = 0; k < consequent_count(); ++k) {
    const double* c = &parameters_[premise_count_ + consequent_offset_[k]];
    double f = 0.0;
    if (consequent_kind_[k] == ConsequentKind::Linear) {
      for (std::size_t j = 0; j < input_count_; ++j) f += c[j] * x[j];
      f += c[input_count_];
    } else {
      f = c[0];
    }
    ws.consequent_value[k] = f;
  }
}

double Network::evaluate(std::span<const double> x, Workspace& ws) const noexcept {
  fuzzify(x, ws.membership, {});
  const double total = strengths(ws.membership, ws);
  if (!(total > 0.0)) return default_output_;
  consequent_values(x, ws);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule_count(); ++i) sum += ws.strength[i] * ws.consequent_value[rule_consequent_[i]];
  return sum / total;
}

bool Network::regressors(std::span<const double> x, std::span<double> row, Workspace& ws) const noexcept {
  fuzzify(x, ws.membership, {});
  return regressors_from(x, ws.membership, row, ws);
}

bool Network::regressors_from(std::span<const double> x, std::span<const double> mu, std::span<double> row,
                              Workspace& ws) const noexcept {
  std::fill(row.begin(), row.end(), 0.0);
  const double total = strengths(mu, ws);
  if (!(total > 0.0)) return false;
  for (std::size_t i = 0; i < rule_count(); ++i) {
    const double share = ws.strength[i] / total;
    const std::size_t k = rule_consequent_[i];
    double* r = &row[consequent_offset_[k]];
    if (consequent_kind_[k] == ConsequentKind::Linear) {
      for (std::size_t j = 0; j < input_count_; ++j) r[j] += share * x[j];
      r[input_count_] += share;
    } else {
      r[0] += share;
    }
  }
  return true;
}

double Network::add_gradient(std::span<const double> x, double scale, std::span<double> gradient,
                             Workspace& ws) const noexcept {
  fuzzify(x, ws.membership, ws.membership_gradient);
  return add_gradient_from(x, ws.membership, ws.membership_gradient, scale, gradient, ws);
}

double Network::add_gradient_from(std::span<const double> x, std::span<const double> mu,
                                  std::span<const double> mu_gradient, double scale, std::span<double> gradient,
                                  Workspace& ws) const noexcept {
  const double total = strengths(mu, ws);
  if (!(total > 0.0)) return default_output_;
  consequent_values(x, ws);
  double sum = 0.0;
  for (std::size_t i = 0; i < rule_count(); ++i) sum += ws.strength[i] * ws.consequent_value[rule_consequent_[i]];
  const double y = sum / total;

  std::fill(ws.output_by_membership.begin(), ws.output_by_membership.end(), 0.0);
  double* consequent_gradient = &gradient[premise_count_];
  for (std::size_t i = 0; i < rule_count(); ++i) {
    if (ws.strength[i] == 0.0) continue;
    const std::size_t k = rule_consequent_[i];
    // y is linear in the consequents: dy/dc = the rule's normalized strength times the regressor.
    const double share = scale * ws.strength[i] / total;
    double* g = consequent_gradient + consequent_offset_[k];
    if (consequent_kind_[k] == ConsequentKind::Linear) {
      for (std::size_t j = 0; j < input_count_; ++j) g[j] += share * x[j];
      g[input_count_] += share;
    } else {
      g[0] += share;
    }
    // dy/dmu_t = dy/dW_i dW_i/dmu_t = A_k (f_k - y) / total * W_i / mu_t: summed here over the rules
    // that read t, divided by mu_t once below. W_i > 0 (the rule fired), so none of its memberships is 0.
    const double dy_dlog_mu = (ws.consequent_value[k] - y) * ws.strength[i] / total;
    const int* antecedent = &rule_antecedent_[i * input_count_];
    for (std::size_t j = 0; j < input_count_; ++j)
      if (antecedent[j] != kAnyTerm) ws.output_by_membership[static_cast<std::size_t>(antecedent[j])] += dy_dlog_mu;
  }
  for (std::size_t t = 0; t < term_count(); ++t) {
    if (ws.output_by_membership[t] == 0.0) continue;  // no fired rule reads t (mu_t may be 0)
    const double d = scale * ws.output_by_membership[t] / mu[t];
    const std::size_t offset = term_offset_[t];
    for (std::size_t p = 0; p < term_parameter_count_[t]; ++p)
      gradient[offset + p] += d * mu_gradient[offset + p];
  }
  return y;
}

}  // namespace fuzzygait::learn
