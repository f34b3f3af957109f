// Hybrid learning (Jang 1993): least squares for the consequents, a normalized gradient step for the
// input terms, Jang's step-size rules, the best snapshot kept.
#include "fuzzygait/learn/training.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "batch.hpp"
#include "least_squares.hpp"

namespace fuzzygait::learn {
namespace {

double rmse_or_none(std::span<const double> predictions, const Dataset* data) {
  return data ? root_mean_square_error(predictions, data->targets) : kNoCheckingData;
}

}  // namespace

double StepSizeRule::update(std::span<const double> e) {
  const std::size_t n = e.size();
  if (n >= 5 + last_increase_ && n >= 5) {
    const double* h = &e[n - 5];
    if (h[0] > h[1] && h[1] > h[2] && h[2] > h[3] && h[3] > h[4]) {
      step_size_ *= increase_;
      last_increase_ = n - 1;
    }
  }
  if (n >= 5 + last_decrease_ && n >= 5) {
    const double* h = &e[n - 5];
    if (h[0] < h[1] && h[1] > h[2] && h[2] < h[3] && h[3] > h[4]) {
      step_size_ *= decrease_;
      last_decrease_ = n - 1;
    }
  }
  return step_size_;
}

struct HybridTrainer::State {
  State(const Network& network, const Dataset& train, const Dataset* check, TrainingOptions opts)
      : training(train),
        checking(check),
        options(opts),
        training_rows(network, train, true),
        least_squares(training_rows, train.targets),
        training_predictions(train.rows()),
        checking_predictions(check ? check->rows() : 0),
        gradient(network.premise_parameter_count()),
        candidate(network.parameters().size()),
        snapshot(network.parameters().begin(), network.parameters().end()) {
    errors.reserve(opts.epochs);
    if (check) checking_rows.emplace(network, *check, false);
  }

  const Dataset& training;
  const Dataset* checking;
  TrainingOptions options;
  BatchEvaluation training_rows;
  std::optional<BatchEvaluation> checking_rows;
  LeastSquares least_squares;
  std::vector<double> training_predictions, checking_predictions;
  std::vector<double> gradient, candidate, snapshot;
  std::vector<double> errors;

  EpochReport forward(Network& network, std::size_t epoch, double step_size);
  void premise_step(Network& network, double step_size);
};

// The first half of an epoch: least squares, then the errors of the network it gives.
EpochReport HybridTrainer::State::forward(Network& network, std::size_t epoch, double step_size) {
  training_rows.fuzzify(network);
  network.set_consequent_parameters(least_squares.solve(training_rows));
  training_rows.evaluate(network, training_predictions);
  if (checking_rows) {
    checking_rows->fuzzify(network);
    checking_rows->evaluate(network, checking_predictions);
  }
  EpochReport report;
  report.epoch = epoch;
  report.training_rmse = root_mean_square_error(training_predictions, training.targets);
  report.checking_rmse = rmse_or_none(checking_predictions, checking);
  report.step_size = step_size;
  return report;
}

// The second half: one step of length k down the gradient of the squared training error, for the
// input-term parameters only (the consequents are re-solved next epoch).
void HybridTrainer::State::premise_step(Network& network, double step_size) {
  std::fill(gradient.begin(), gradient.end(), 0.0);
  training_rows.add_premise_gradient(network, training.targets, training_predictions, gradient);
  const std::size_t premise = network.premise_parameter_count();
  double norm = 0.0;
  for (std::size_t p = 0; p < premise; ++p) norm += gradient[p] * gradient[p];
  norm = std::sqrt(norm);
  if (!(norm > 0.0) || !std::isfinite(norm)) return;
  const auto current = network.parameters();
  std::copy(current.begin(), current.end(), candidate.begin());
  for (std::size_t p = 0; p < premise; ++p) candidate[p] -= step_size * gradient[p] / norm;
  network.set_parameters(candidate);
}

HybridTrainer::HybridTrainer(std::unique_ptr<State> state) : state_(std::move(state)) {}
HybridTrainer::HybridTrainer(HybridTrainer&&) noexcept = default;
HybridTrainer& HybridTrainer::operator=(HybridTrainer&&) noexcept = default;
HybridTrainer::~HybridTrainer() = default;

Result<HybridTrainer> HybridTrainer::create(const Network& network, const Dataset& training, const Dataset* checking,
                                            TrainingOptions options) {
  Diagnostics errors;
  auto check = [&](const Dataset& data, const char* what) {
    if (data.input_count != network.input_count())
      errors.push_back({"", 0, 0, std::string(what) + " data has " + std::to_string(data.input_count) +
                                      " inputs, the controller " + std::to_string(network.input_count())});
    if (data.rows() == 0) errors.push_back({"", 0, 0, std::string(what) + " data has no rows"});
  };
  check(training, "training");
  if (checking) check(*checking, "checking");
  if (!(options.step_size > 0.0)) errors.push_back({"", 0, 0, "the step size must be positive"});
  if (!errors.empty()) return errors;
  return HybridTrainer(std::make_unique<State>(network, training, checking, options));
}

TrainingSummary HybridTrainer::run(Network& network, const ProgressCallback& progress) {
  State& s = *state_;
  TrainingSummary summary;
  summary.epochs.reserve(s.options.epochs);
  s.errors.clear();
  StepSizeRule rule(s.options);
  network.set_term_bounds(s.options.term_bounds);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t epoch = 1; epoch <= s.options.epochs; ++epoch) {
    EpochReport report = s.forward(network, epoch, rule.step_size());
    s.errors.push_back(report.training_rmse);
    const double score = s.checking ? report.checking_rmse : report.training_rmse;
    if (score < best || summary.best_epoch == 0) {
      best = score;
      summary.best_epoch = epoch;
      summary.best_training_rmse = report.training_rmse;
      summary.best_checking_rmse = report.checking_rmse;
      const auto p = network.parameters();
      std::copy(p.begin(), p.end(), s.snapshot.begin());
    }
    summary.goal_reached = report.training_rmse <= s.options.error_goal;
    const bool last = summary.goal_reached || epoch == s.options.epochs;
    if (!last) report.step_size = rule.update(s.errors);
    summary.epochs.push_back(report);
    if (progress) progress(report);
    if (last) break;
    s.premise_step(network, report.step_size);
  }
  network.set_parameters(s.snapshot);
  return summary;
}

Result<TrainingSummary> train(Network& network, const Dataset& training, const Dataset* checking,
                              TrainingOptions options, const ProgressCallback& progress) {
  auto trainer = HybridTrainer::create(network, training, checking, options);
  if (!trainer) return trainer.errors();
  return trainer->run(network, progress);
}

std::vector<double> predict(const Network& network, const Dataset& data) {
  auto ws = network.make_workspace();
  std::vector<double> out(data.rows());
  for (std::size_t r = 0; r < data.rows(); ++r) out[r] = network.evaluate(data.input_row(r), ws);
  return out;
}

double solve_consequents(Network& network, const Dataset& data) {
  BatchEvaluation rows(network, data, false);
  rows.fuzzify(network);
  LeastSquares solver(rows, data.targets);
  network.set_consequent_parameters(solver.solve(rows));
  std::vector<double> out(data.rows());
  rows.evaluate(network, out);
  return root_mean_square_error(out, data.targets);
}

}  // namespace fuzzygait::learn
