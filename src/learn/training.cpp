// Hybrid learning (Jang 1993): least squares for the consequents, a normalized gradient step for the
// input terms, Jang's step-size rules, the best snapshot kept.
#include "fuzzygait/learn/training.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "gram.hpp"

namespace fuzzygait::learn {
namespace {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The batch least-squares solve of the consequent parameters, with its buffers sized once. Normal
// equations with an LDLT factorization: the Gram matrix of the 80 columns of Mackey-Glass costs one
// rank update per epoch (gram.cpp), several times cheaper than a QR of the 500 x 80 matrix, and its
// error is far below the fit's (Mackey-Glass ends at the same RMSEs as numpy's SVD-based lstsq, to 6
// digits). A degenerate Gram matrix (a consequent no sample reaches, fewer rows than columns) falls back
// to a rank-revealing QR of the design matrix.
class LeastSquares {
 public:
  LeastSquares(std::size_t rows, std::size_t columns)
      : design_(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(columns)),
        gram_(design_.cols(), design_.cols()),
        rhs_(design_.cols()),
        solution_(design_.cols()),
        ldlt_(design_.cols()),
        fired_(rows) {}

  // Fills the design matrix from the network's regressors at every row of data. With non-empty caches
  // (rows x term_count and rows x premise_parameter_count) it also keeps each row's memberships and
  // their gradients there, for the gradient pass of the same epoch.
  void fill(const Network& network, const Dataset& data, Network::Workspace& ws, std::span<double> membership_cache,
            std::span<double> gradient_cache) {
    const std::size_t terms = network.term_count();
    const std::size_t premise = network.premise_parameter_count();
    for (std::size_t r = 0; r < data.rows(); ++r) {
      auto row = std::span<double>(design_.row(static_cast<Eigen::Index>(r)).data(), static_cast<std::size_t>(design_.cols()));
      const auto x = data.input_row(r);
      if (membership_cache.empty()) {
        fired_[r] = network.regressors(x, row, ws);
        continue;
      }
      const auto mu = membership_cache.subspan(r * terms, terms);
      network.fuzzify(x, mu, gradient_cache.subspan(r * premise, premise));
      fired_[r] = network.regressors_from(x, mu, row, ws);
    }
  }

  std::span<const double> solve(std::span<const double> targets) {
    const Eigen::Map<const Eigen::VectorXd> t(targets.data(), static_cast<Eigen::Index>(targets.size()));
    gram_.setZero();
    // add_gram writes the row-major lower triangle, which is the upper one of column-major storage.
    add_gram(design_.data(), static_cast<std::size_t>(design_.rows()), static_cast<std::size_t>(design_.cols()),
             gram_.data());
    rhs_.noalias() = design_.transpose() * t;
    ldlt_.compute(gram_);
    bool good = ldlt_.info() == Eigen::Success && ldlt_.isPositive();
    if (good) {
      solution_ = ldlt_.solve(rhs_);
      good = solution_.allFinite() && ldlt_.rcond() > 1e-15;
    }
    if (!good) solution_ = design_.colPivHouseholderQr().solve(t);
    return {solution_.data(), static_cast<std::size_t>(solution_.size())};
  }

  // Predictions of the consequents the network took (bounded ones may differ from the solution); rows
  // where no rule fires get the network's default.
  void predict(std::span<const double> consequents, double default_output, std::span<double> out) const {
    Eigen::Map<Eigen::VectorXd> y(out.data(), static_cast<Eigen::Index>(out.size()));
    const Eigen::Map<const Eigen::VectorXd> theta(consequents.data(), static_cast<Eigen::Index>(consequents.size()));
    y.noalias() = design_ * theta;
    for (std::size_t r = 0; r < out.size(); ++r)
      if (!fired_[r]) out[r] = default_output;
  }

 private:
  RowMatrix design_;
  Eigen::MatrixXd gram_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd solution_;
  Eigen::LDLT<Eigen::MatrixXd, Eigen::Upper> ldlt_;
  std::vector<char> fired_;
};

double checking_rmse(const Network& network, const Dataset* data, std::span<double> out, Network::Workspace& ws) {
  if (!data) return kNoCheckingData;
  for (std::size_t r = 0; r < data->rows(); ++r) out[r] = network.evaluate(data->input_row(r), ws);
  return root_mean_square_error(out, data->targets);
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
        least_squares(train.rows(), network.consequent_parameter_count()),
        workspace(network.make_workspace()),
        training_predictions(train.rows()),
        checking_predictions(check ? check->rows() : 0),
        membership_cache(train.rows() * network.term_count()),
        membership_gradient_cache(train.rows() * network.premise_parameter_count()),
        gradient(network.parameters().size()),
        candidate(network.parameters().size()),
        snapshot(network.parameters().begin(), network.parameters().end()) {
    errors.reserve(opts.epochs);
  }

  const Dataset& training;
  const Dataset* checking;
  TrainingOptions options;
  LeastSquares least_squares;
  Network::Workspace workspace;
  std::vector<double> training_predictions, checking_predictions;
  std::vector<double> membership_cache, membership_gradient_cache;
  std::vector<double> gradient, candidate, snapshot;
  std::vector<double> errors;

  EpochReport forward(Network& network, std::size_t epoch, double step_size);
  void premise_step(Network& network, double step_size);
};

// The first half of an epoch: least squares, then the errors of the network it gives.
EpochReport HybridTrainer::State::forward(Network& network, std::size_t epoch, double step_size) {
  least_squares.fill(network, training, workspace, membership_cache, membership_gradient_cache);
  network.set_consequent_parameters(least_squares.solve(training.targets));
  least_squares.predict(network.consequent_parameters(), network.default_output(), training_predictions);
  EpochReport report;
  report.epoch = epoch;
  report.training_rmse = root_mean_square_error(training_predictions, training.targets);
  report.checking_rmse = checking_rmse(network, checking, checking_predictions, workspace);
  report.step_size = step_size;
  return report;
}

// The second half: one step of length k down the gradient of the squared training error, for the
// input-term parameters only (the consequents are re-solved next epoch).
void HybridTrainer::State::premise_step(Network& network, double step_size) {
  std::fill(gradient.begin(), gradient.end(), 0.0);
  const std::size_t terms = network.term_count();
  const std::size_t premise = network.premise_parameter_count();
  const std::span<const double> mu(membership_cache), mu_gradient(membership_gradient_cache);
  for (std::size_t r = 0; r < training.rows(); ++r) {
    const double scale = -2.0 * (training.targets[r] - training_predictions[r]);
    network.add_gradient_from(training.input_row(r), mu.subspan(r * terms, terms),
                              mu_gradient.subspan(r * premise, premise), scale, gradient, workspace);
  }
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
  LeastSquares solver(data.rows(), network.consequent_parameter_count());
  auto ws = network.make_workspace();
  solver.fill(network, data, ws, {}, {});
  network.set_consequent_parameters(solver.solve(data.targets));
  std::vector<double> out(data.rows());
  solver.predict(network.consequent_parameters(), network.default_output(), out);
  return root_mean_square_error(out, data.targets);
}

}  // namespace fuzzygait::learn
