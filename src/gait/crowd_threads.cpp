// The crowd's worker threads: one job per frame, split into fixed parts by index.
#include <algorithm>

#include "fuzzygait/gait/crowd.hpp"

namespace fuzzygait::gait {

CrowdThreads::CrowdThreads(unsigned threads) {
  workers_ = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  threads_.reserve(workers_ - 1);
  for (unsigned part = 1; part < workers_; ++part) threads_.emplace_back([this, part] { work(part); });
}

CrowdThreads::~CrowdThreads() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& thread : threads_) thread.join();
}

void CrowdThreads::work(unsigned part) {
  std::uint64_t seen = 0;
  for (;;) {
    Job job = nullptr;
    void* context = nullptr;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
      context = context_;
    }
    job(context, part, workers_);
    {
      std::lock_guard lock(mutex_);
      if (--running_ == 0) done_.notify_one();
    }
  }
}

void CrowdThreads::run(Job job, void* context) noexcept {
  if (workers_ > 1) {
    std::lock_guard lock(mutex_);
    job_ = job;
    context_ = context;
    running_ = workers_ - 1;
    ++generation_;
  }
  start_.notify_all();
  job(context, 0, workers_);
  if (workers_ > 1) {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return running_ == 0; });
  }
}

}  // namespace fuzzygait::gait
