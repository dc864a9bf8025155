#pragma once
// Chooses how many of the threads a run may use it does use, by measuring: on a busy machine a
// team of two loses to one thread, because every parallel region's barrier waits for the thread
// that lost its core to the other process (the default dam break with one CPU-bound process
// beside it: 6.3 s on two threads, 3.3 s on one). The governor runs the steps on the allowed
// count, and every so often a short window on one thread (or, once it has fallen back, on the
// allowed count), and keeps whichever took less time per particle-step over its window: the
// mean, not the median, since a busy machine costs in the few steps that wait a whole time slice. Results do not depend on
// it: the solver is bitwise the same on any thread count.

#include <chrono>
#include <cstddef>
#include <vector>

namespace sph {

class ThreadGovernor {
 public:
  // `allowed`: the most threads to use; with `adapt` false (or one allowed) it always uses them.
  ThreadGovernor(int allowed, bool adapt);
  // The step just taken: its wall time and particle count. Sets the OpenMP thread count for the
  // next step.
  void after_step(double seconds, std::size_t particles);
  int threads() const { return current_; }
  // Steps run on one thread and on the allowed count.
  std::size_t steps_on_one() const { return steps_on_one_; }
  std::size_t steps_on_allowed() const { return steps_on_allowed_; }
  // Each change of the settled count: when (seconds since the governor was made) and to what.
  struct Change {
    double seconds;
    int threads;
  };
  const std::vector<Change>& changes() const { return changes_; }

 private:
  static constexpr std::size_t window = 24;          // steps measured on each count (the first dropped)
  // Steps between trials of the other count: doubled each time a trial confirms the choice (up to
  // the longest), back to the shortest when it changes, so a steady machine pays little for them.
  static constexpr std::size_t shortest_interval = 500, longest_interval = 16000;

  void use(int threads);
  double window_cost();  // of the window just measured [s per particle-step]; clears it

  int allowed_, current_, settled_;
  bool adapt_;
  std::size_t interval_ = shortest_interval;
  std::size_t steps_since_trial_ = shortest_interval - window;  // the first trial early: short runs matter too
  bool trying_ = false;
  double settled_cost_ = 0.0;
  std::vector<double> seconds_, particles_;  // of the window's steps
  std::size_t steps_on_one_ = 0, steps_on_allowed_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::vector<Change> changes_;
};

}  // namespace sph
