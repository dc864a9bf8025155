#include "sph/runner/thread_governor.hpp"

#include <omp.h>

#include <algorithm>

namespace sph {

ThreadGovernor::ThreadGovernor(int allowed, bool adapt)
    : allowed_(std::max(1, allowed)), current_(allowed_), settled_(allowed_), adapt_(adapt && allowed_ > 1) {
  use(allowed_);
}

void ThreadGovernor::use(int threads) {
  current_ = threads;
  omp_set_num_threads(threads);
}

double ThreadGovernor::window_cost() {
  // The first step on a new count pays for waking its threads and warming their caches.
  double seconds = 0.0, particles = 0.0;
  for (std::size_t k = 1; k < seconds_.size(); ++k) seconds += seconds_[k], particles += particles_[k];
  seconds_.clear();
  particles_.clear();
  return seconds / particles;
}

void ThreadGovernor::after_step(double seconds, std::size_t particles) {
  (current_ == 1 ? steps_on_one_ : steps_on_allowed_) += 1;
  if (!adapt_ || particles == 0) return;
  ++steps_since_trial_;
  // The settled count's steps just before a trial, then the other count's over the trial.
  if (trying_ || steps_since_trial_ + window > interval_) {
    seconds_.push_back(seconds);
    particles_.push_back(static_cast<double>(particles));
  }
  if (seconds_.size() < window) return;
  if (!trying_) {
    settled_cost_ = window_cost();
    trying_ = true;
    use(settled_ == 1 ? allowed_ : 1);
    return;
  }
  const double trial_cost = window_cost();
  trying_ = false;
  steps_since_trial_ = 0;
  const bool change = trial_cost < settled_cost_;
  if (change) {
    settled_ = current_;
    changes_.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(), settled_});
  }
  interval_ = change ? shortest_interval : std::min(2 * interval_, longest_interval);
  use(settled_);
}

}  // namespace sph
