#pragma once
// Hybrid learning after Jang (1993): each epoch, with the input terms fixed, a batch least-squares solve
// of the consequent parameters (the output is linear in them), then one normalized gradient step of the
// input-term shapes, delta = -k g / ||g||, on the squared training error. Jang's step-size rules adapt k;
// the snapshot with the lowest checking error (training error without checking data) is kept.
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/learn/dataset.hpp"
#include "fuzzygait/learn/network.hpp"

namespace fuzzygait::learn {

struct TrainingOptions {
  std::size_t epochs = 10;
  double step_size = 0.01;          // k, the length of the first premise step (MATLAB's default)
  double step_increase_rate = 1.1;  // after 4 consecutive decreases of the training error
  double step_decrease_rate = 0.9;  // after two consecutive up-down alternations
  double error_goal = 0.0;          // stop once the training RMSE is at most this
  TermBounds term_bounds = TermBounds::Range;  // the network keeps it after training
};

constexpr double kNoCheckingData = std::numeric_limits<double>::quiet_NaN();

struct EpochReport {
  std::size_t epoch = 0;             // 1-based
  double training_rmse = 0.0;        // after the least-squares solve of this epoch
  double checking_rmse = kNoCheckingData;
  double step_size = 0.0;            // used for this epoch's premise step
};

struct TrainingSummary {
  std::vector<EpochReport> epochs;
  std::size_t best_epoch = 0;        // the snapshot the network holds after train()
  double best_training_rmse = 0.0;
  double best_checking_rmse = kNoCheckingData;
  bool goal_reached = false;
};

// Jang's step-size rules on the history of training errors. An epoch counts towards a rule only after
// the last time that rule changed k (so a steady descent grows k every 4 epochs, not every epoch).
class StepSizeRule {
 public:
  explicit StepSizeRule(const TrainingOptions& options)
      : step_size_(options.step_size), increase_(options.step_increase_rate), decrease_(options.step_decrease_rate) {}
  // errors: the training error of every epoch so far, the newest last. Returns the new step size.
  double update(std::span<const double> errors);
  double step_size() const { return step_size_; }

 private:
  double step_size_;
  double increase_;
  double decrease_;
  std::size_t last_increase_ = 0;  // the epoch count when k was last changed by each rule
  std::size_t last_decrease_ = 0;
};

using ProgressCallback = std::function<void(const EpochReport&)>;

// Owns every buffer an epoch needs, sized once; run() allocates nothing in its epoch loop.
class HybridTrainer {
 public:
  // checking may be null. Fails when the data's input count differs from the network's, or is empty.
  static Result<HybridTrainer> create(const Network& network, const Dataset& training, const Dataset* checking,
                                      TrainingOptions options);
  HybridTrainer(HybridTrainer&&) noexcept;
  HybridTrainer& operator=(HybridTrainer&&) noexcept;
  ~HybridTrainer();

  // Trains the network in place and leaves it at the kept snapshot.
  TrainingSummary run(Network& network, const ProgressCallback& progress = {});

 private:
  struct State;
  explicit HybridTrainer(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// Convenience: create() then run().
Result<TrainingSummary> train(Network& network, const Dataset& training, const Dataset* checking,
                              TrainingOptions options, const ProgressCallback& progress = {});

// The network's outputs for every row of data.
std::vector<double> predict(const Network& network, const Dataset& data);

// The least-squares solve alone (the first half of an epoch): sets the consequents that minimize the
// squared error on data with the input terms as they are; returns the training RMSE after it.
double solve_consequents(Network& network, const Dataset& data);

}  // namespace fuzzygait::learn
