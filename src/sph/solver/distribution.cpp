#include "sph/solver/distribution.hpp"

#include <stdexcept>
#include <string>

namespace sph {

namespace {

// The solver of a process: the distribution sorts the process's own particles.
SolverOptions options_of_a_process(const SolverOptions& options) {
  SolverOptions own = options;
  own.sort_interval = 0;  // the solver's sort would mix the own particles with the halo
  return own;
}

}  // namespace

std::unique_ptr<Solver> start_distributed_solver(Distribution& distribution, const ParticleStore& global, ParticleStore& local,
                                                 const SolverOptions& options) {
  distribution.refuse_unsupported(options);
  constexpr std::size_t initial_halo_depth = 12;
  distribution.distribute(global, local, options, initial_halo_depth);
  auto solver = std::make_unique<Solver>(local, options_of_a_process(options));
  if (solver->halo_depth() >= initial_halo_depth)
    throw std::logic_error("a step reaches " + std::to_string(solver->halo_depth()) + " supports, beyond the first halo");
  distribution.set_halo_depth(local, solver->halo_depth());
  return solver;
}

std::unique_ptr<Solver> resume_distributed_solver(Distribution& distribution, const ParticleStore& global, ParticleStore& local,
                                                  const SolverOptions& options, io::Archive& processes, io::Archive& solver) {
  distribution.refuse_unsupported(options);
  distribution.resume(processes, global, local, options);
  return std::make_unique<Solver>(local, options_of_a_process(options), solver);
}

}  // namespace sph
