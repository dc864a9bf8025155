#pragma once
// A run split over processes. Each process steps its own particles and a halo of copies of its
// neighbours' particles, deep enough that its own particles' step reads only values a serial
// step would (Solver::halo_depth()). distributed/ implements it with MPI and Zoltan; a build
// without MPI has none, and a run without one is the serial run.

#include <json/value.h>

#include <memory>
#include <span>

#include "sph/io/archive.hpp"
#include "sph/particles/particle_store.hpp"
#include "sph/solver/solver.hpp"

namespace sph {

// What a particle costs a step against a fluid particle: what its pairs cost. A wall's pairs are
// its fluid neighbours alone (solver/boundary_lists.hpp): near the water about a quarter of a
// fluid particle's, above it none. At one spacing the fluid particles cost alike. The partition
// balances these weights.
inline double particle_cost(ParticleKind kind) { return kind == ParticleKind::fluid ? 1.0 : 0.25; }

// A process's part of a run over `processes`, as the partition would make it (recursive
// coordinate bisection of the weights): its own particles, and the halo of copies within
// `halo_width` of its region; for sph check's estimate of the memory a process needs.
struct ProcessShare {
  std::size_t own = 0, halo = 0;
};
std::vector<ProcessShare> estimate_shares(const ParticleStore& store, int processes, double halo_width);

class Distribution {
 public:
  virtual ~Distribution() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Keeps in `local` this process's share of `global` (the same particles on every process) and
  // a halo `halo_depth` supports of the largest h deep around it. The distribution re-sorts its
  // own particles every options.sort_interval steps: the solver's sort (give it 0) would mix them
  // with the halo.
  virtual void distribute(const ParticleStore& global, ParticleStore& local, const SolverOptions& options,
                          std::size_t halo_depth) = 0;
  // This process's own particles: the first of `local` (the rest are the halo).
  virtual std::size_t own_particles() const = 0;
  // The halo's depth from now on, in supports (the solver's, once it is built), and the own
  // particles' count (the solver's: its first refinement split some); the halo is made again from
  // the owners' values (the solver's initial evaluation of them).
  virtual void set_halo_depth(ParticleStore& local, std::size_t supports, std::size_t own) = 0;
  // One step of every process's solver with the time step they agree on; then particles that left
  // a process's region move to their new one, the partition is rebalanced when the load is uneven,
  // and the halos are made anew. A SimulationError on any process is thrown on every one.
  virtual StepReport step(Solver& solver, ParticleStore& local, double max_dt) = 0;
  // Every process's own particles into `global`, on every process: the first process's, then the
  // second's..., each in its own order (a checkpoint's particles, which resume() hands back).
  virtual void gather(const ParticleStore& local, ParticleStore& global) = 0;
  // Before a checkpoint, on every process (after a gather): the first process collects what
  // persist() saves of the others, their solvers' states among it (each counts its own particles).
  virtual void prepare_checkpoint(Solver& solver) = 0;
  // A checkpoint's part, on the first process: how many particles each process holds, the
  // regions, each process's halo. Loading it is resume()'s.
  virtual void persist(io::Archive& archive) = 0;
  // From a checkpoint of as many processes: `global` holds its particles (gathered), `part` its
  // persist(); `local` becomes this process's share, in its order then, and its halo. Refuses
  // (io::ArchiveError) a checkpoint of another number of processes.
  virtual void resume(io::Archive& part, const ParticleStore& global, ParticleStore& local, const SolverOptions& options) = 0;
  // After resume(): this process's solver's state in the checkpoint.
  virtual io::Archive& resumed_solver_state() = 0;
  // The sum over processes (counters each process keeps of its own particles), of one value or
  // of each of several in place; the largest.
  virtual double sum(double value) = 0;
  virtual void sum_each(std::span<double> values) = 0;
  virtual double largest(double value) = 0;
  // The halo's entries of a per-particle value (one a particle of `local`) set to their owners'.
  virtual void share_with_halo(std::vector<std::uint8_t>& values) = 0;
  // Between the sub-steps of time bins, on every process: the halo's copies take their owners'
  // values, or, where an own particle has moved too far for the halo, the halo is chosen again
  // (the own particles migrate, `own` becomes their count) and true says the store was renumbered.
  // A SimulationError one process met in the sub-step is thrown on every one.
  virtual bool refresh_halo(ParticleStore& local, std::size_t& own) = 0;
  // Every process's values, in process order, on every process (the sources of new particles,
  // whose ids the processes agree on).
  virtual std::vector<std::uint64_t> concatenate(std::span<const std::uint64_t> values) = 0;
  // Mid-step, before each collective the solver asks for (SolverOptions::own): a SimulationError
  // that another process met since the last collective is thrown here on every process, so that
  // none waits in a collective the failed one never enters (refresh_halo() does it itself).
  virtual void agree_none_failed() = 0;
  // The first process's value, on every process: its decisions (stop here) are every process's.
  virtual bool first_says(bool value) = 0;
  // What summary.json says of the decomposition: processes, particles a process, halo and
  // communication. Every process calls it (each tells its own numbers).
  virtual void summarise(Json::Value& summary) = 0;
};

// This process's solver of its share of `global`: `local` holds the share and a first halo deeper
// than any scheme's for the solver's initial evaluation, then the halo the solver's step needs.
std::unique_ptr<Solver> start_distributed_solver(Distribution& distribution, const ParticleStore& global, ParticleStore& local,
                                                 const SolverOptions& options);
// The same, continued from a checkpoint: `global` holds its gathered particles, `processes` the
// distribution's part (each process's solver state in it).
std::unique_ptr<Solver> resume_distributed_solver(Distribution& distribution, const ParticleStore& global, ParticleStore& local,
                                                  const SolverOptions& options, io::Archive& processes);

}  // namespace sph
