#pragma once
// The Distribution (solver/distribution.hpp) over MPI processes. Each process holds its own
// particles first, then its halo: copies of the other processes' particles within halo_depth
// supports of the largest h of its region. A step is the serial solver's step on that store,
// the redundant work on the halo standing in for one exchange per pass: the halo is sent once a
// step, with every field, instead of the fields of each pass in turn. Its own particles' sums then
// hold the serial run's pairs, in their local order (the same values to round-off).
//
// The halo's last support is a margin for what moves: the copies a process sends are kept, and
// after a step only their values are sent again, in place, until a particle has moved half the
// margin (its h growth counted), the own particles are re-sorted, or a process's set of them
// changed (an outlet took some); with time bins, also between the sub-steps of a coarse step,
// whose evaluations read their neighbours' state of that sub-step. Then the halo is dropped,
// particles that left their region (Zoltan's cuts) move to their new process, the plane is cut
// anew when the heaviest process carries more than `rebalance_threshold` times the mean, and the
// halo is chosen again. Between those the particles stand where the solver's kept neighbour
// lists expect them, so a step searches no more often than a serial one.

#include <mpi.h>

#include <chrono>
#include <memory>
#include <span>
#include <vector>

#include "sph/distributed/zoltan_partition.hpp"
#include "sph/particles/cell_grid.hpp"
#include "sph/solver/distribution.hpp"

namespace sph {

class MpiDistribution final : public Distribution {
 public:
  // A process's load against the mean above which the plane is cut anew.
  static constexpr double rebalance_threshold = 1.1;

  // `margin_used`: the share of the halo's margin (one support) that two particles may close in
  // by before the halo is chosen again; below 1 it is chosen more often (the tests' way to choose
  // it between any two sub-steps).
  explicit MpiDistribution(MPI_Comm comm = MPI_COMM_WORLD, double margin_used = 1.0);
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  void distribute(const ParticleStore& global, ParticleStore& local, const SolverOptions& options, std::size_t halo_depth) override;
  void set_halo_depth(ParticleStore& local, std::size_t supports, std::size_t own) override;
  StepReport step(Solver& solver, ParticleStore& local, double max_dt) override;
  void gather(const ParticleStore& local, ParticleStore& global) override;
  void persist(io::Archive& archive) override;
  void resume(io::Archive& part, const ParticleStore& global, ParticleStore& local, const SolverOptions& options) override;
  double sum(double value) override;
  void sum_each(std::span<double> values) override;
  double largest(double value) override;
  void share_with_halo(std::vector<std::uint8_t>& values) override;
  bool refresh_halo(ParticleStore& local, std::size_t& own) override;
  std::vector<std::uint64_t> concatenate(std::span<const std::uint64_t> values) override;
  void agree_none_failed() override { agree_on_failure(""); }
  bool first_says(bool value) override;
  void summarise(Json::Value& summary) override;
  void prepare_checkpoint(Solver& solver) override;
  io::Archive& resumed_solver_state() override { return resumed_solver_; }
  std::size_t own_particles() const override { return owned_; }

  // This process's own particles: local[0, owned()) (the rest is halo).
  std::size_t owned() const { return owned_; }
  // Particles that came to this process from another since the first distribution.
  std::size_t migrated_in() const { return migrated_in_; }
  // Halos chosen between the sub-steps of time bins (a particle moved too far mid-step).
  std::size_t halos_chosen_between_sub_steps() const { return mid_step_halos_; }

 private:
  // After a step: the halo's values sent again, or the halo chosen again where it expired;
  // `changed`: this process's solver changed its own particles' set.
  void exchange(ParticleStore& local, std::size_t steps, bool changed);
  // The halo dropped, the plane cut anew if uneven, the leavers migrated, the own particles
  // re-sorted (`sort`), the halo made again.
  void choose_halo_again(ParticleStore& local, bool sort);
  void drop_halo(ParticleStore& local);
  void take_options(const SolverOptions& options);
  // `local` becomes global[begin, end), every field, as this process's own particles (no halo).
  void take_range(const ParticleStore& global, std::size_t begin, std::size_t end, ParticleStore& local);
  // Re-sorts the own particles (no halo then) into cell order, where the scene sorts.
  void sort_owned(ParticleStore& local);
  void cut(const ParticleStore& local);
  void migrate(ParticleStore& local);
  void make_halo(ParticleStore& local);
  // The kept copies' values, appended as a new halo or written over the halo in place.
  void send_halo(ParticleStore& local, bool in_place);
  // Whether a particle has moved half the margin since the halo was chosen, or a set changed.
  bool halo_expired(const ParticleStore& local, bool changed);
  // Sends each process its bytes, returns what the others sent, in process order.
  std::vector<std::byte> all_to_all(const std::vector<std::vector<std::byte>>& outgoing);
  // One process's error, said on every process (SimulationError), or nothing.
  void agree_on_failure(const std::string& failure);

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::unique_ptr<ZoltanPartition> partition_;
  SolverOptions options_;
  double support_ = 2.0, margin_used_ = 1.0;
  std::size_t halo_depth_ = 1, owned_ = 0;
  int sort_interval_ = 0;
  CellGrid sort_grid_;
  std::vector<std::uint8_t> flags_;
  std::vector<std::uint64_t> gathered_counts_;  // each process's own particles at the last gather
  // The halo kept: the own particles each process is sent, and where the own particles stood and
  // the largest h when they were chosen.
  std::vector<std::vector<std::uint32_t>> sent_;
  std::vector<double> chosen_x_, chosen_y_;
  double chosen_h_ = 0.0;
  std::vector<std::string> checkpoint_states_;  // the first process's: each process's kept halo and solver
  io::Archive resumed_solver_;
  // What summary.json reports.
  // The exchanges' time, and the time waiting at the end of a step for the slowest process.
  double exchange_seconds_ = 0.0, wait_seconds_ = 0.0, imbalance_ = 1.0;
  std::size_t rebalances_ = 0, exchanges_ = 0, migrated_in_ = 0, refreshes_ = 0, mid_step_halos_ = 0;
  double bytes_sent_ = 0.0;  // by the exchanges' all-to-alls (halo values, migrants), to the other processes
  std::size_t halo_ = 0;  // copies in the halo last chosen
  bool renumbered_ = false;  // a halo was made since the solver's last step: the store is numbered anew
};

}  // namespace sph
