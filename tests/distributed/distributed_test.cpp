// The run over MPI processes against the serial run (mpirun -np N distributed_test, N = 1 to 4):
// the same particles after a few hundred steps, to round-off (the halo's sums run in each
// process's own order), on the dam break, a periodic vortex and particles of mixed h; particles
// migrate between processes; a halo one support shallower than the solver's is not enough; and
// sph's run of a scene gives the serial run's numbers (at one process bitwise: it is the serial run).
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <numeric>

#include "sph/distributed/mpi_distribution.hpp"
#include "sph/runner/run.hpp"
#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/scene.hpp"
#include "sph/scene/scene_reader.hpp"

namespace sph {
namespace {

int processes() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

// Round-off of a few hundred steps, the sums in another order: at most 4e-13 here (1 to 4
// processes); a missing pair or a stale neighbour is 1e-4 and more.
constexpr double round_off = 1e-11;

void order_by_id(ParticleStore& s) {
  std::vector<std::uint32_t> order(s.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return s.id[a] < s.id[b]; });
  s.reorder(order);
}

// How far apart two runs' particles are: positions in dp, velocities against the largest speed,
// densities relative.
struct Difference {
  double position = 0.0, velocity = 0.0, density = 0.0;
  bool same_particles = true;
  std::size_t serial = 0, distributed = 0, ids_apart = 0;  // the particles of each, and the ids one has and the other not
};

Difference difference(ParticleStore a, ParticleStore b, double dp) {
  order_by_id(a);
  order_by_id(b);
  Difference d;
  d.same_particles = a.id == b.id;
  d.serial = a.size();
  d.distributed = b.size();
  if (!d.same_particles) {
    std::vector<std::uint64_t> apart;
    std::set_symmetric_difference(a.id.begin(), a.id.end(), b.id.begin(), b.id.end(), std::back_inserter(apart));
    d.ids_apart = apart.size();
    return d;
  }
  double speed = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) speed = std::max(speed, std::hypot(a.vx[i], a.vy[i]));
  for (std::size_t i = 0; i < a.size(); ++i) {
    d.position = std::max(d.position, std::hypot(a.x[i] - b.x[i], a.y[i] - b.y[i]) / dp);
    d.velocity = std::max(d.velocity, std::hypot(a.vx[i] - b.vx[i], a.vy[i] - b.vy[i]) / speed);
    d.density = std::max(d.density, std::abs(a.rho[i] - b.rho[i]) / a.rho[i]);
  }
  return d;
}

struct Case {
  std::string_view yaml;
  std::vector<std::string> sets;
  int steps;
  std::function<void(ParticleStore&)> adjust = {};  // of the built particles, before either run
  std::size_t halo_depth = 0;                         // in supports; 0: the solver's
  double margin_used = 1.0;                           // MpiDistribution's
};

// The serial run and the distributed one, gathered, and their difference.
// `serial_ended` sees the serial solver at the end.
Difference serial_against_distributed(const Case& c, const std::function<void(MpiDistribution&)>& distributed_ended = {},
                                      const std::function<void(const Solver&)>& serial_ended = {}) {
  const Scene scene = parse_scene(std::string(c.yaml), "scene", c.sets);
  BuiltScene built = build_scene(scene);
  if (c.adjust) c.adjust(built.particles);
  const ParticleStore initial = built.particles;
  Solver serial(built.particles, built.solver);
  for (int k = 0; k < c.steps; ++k) serial.step();
  if (serial_ended) serial_ended(serial);

  MpiDistribution distribution(MPI_COMM_WORLD, c.margin_used);
  ParticleStore local;
  const auto solver = start_distributed_solver(distribution, initial, local, built.solver);
  if (c.halo_depth > 0) distribution.set_halo_depth(local, c.halo_depth, solver->own_particles());
  for (int k = 0; k < c.steps; ++k) distribution.step(*solver, local, std::numeric_limits<double>::infinity());
  if (c.halo_depth == 0) {
    EXPECT_NEAR(solver->time(), serial.time(), round_off * serial.time());  // the agreed steps
  }
  ParticleStore gathered;
  distribution.gather(local, gathered);
  if (distributed_ended) distributed_ended(distribution);
  const Difference d = difference(built.particles, gathered, scene.dp);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("[ %d processes ] %s %s: positions %.3g dp, velocities %.3g of the largest, densities %.3g\n", processes(),
                c.sets.empty() ? "" : c.sets.front().c_str(), c.halo_depth > 0 ? "(a shallower halo)" : "",
                d.position, d.velocity, d.density);
  return d;
}

std::string_view dam_break() { return find_builtin_scene("dam_break")->yaml; }

// (At one process the distribution sorts at other moments than the solver: round-off too. A run
// of one process is the serial run itself: RunOfASceneGivesTheSerialNumbers.)
void expect_round_off(const Difference& d) {
  EXPECT_TRUE(d.same_particles) << d.serial << " particles serially, " << d.distributed << " over the processes, " << d.ids_apart
                                << " ids in one of them only";
  EXPECT_LT(d.position, round_off);
  EXPECT_LT(d.velocity, round_off);
  EXPECT_LT(d.density, round_off);
}

TEST(Distributed, DamBreakIsTheSerialRunToRoundOff) {
  expect_round_off(serial_against_distributed({dam_break(), {"parameters.resolution=20"}, 300}));
}

TEST(Distributed, EveryMethodIsTheSerialRunToRoundOff) {
  for (const char* method : {"shifting=on", "density_diffusion=on", "artificial_pressure=on", "repulsion.beta=1",
                             "shepard_filter.interval=10", "wall_model=adami", "integrator=leapfrog"})
    expect_round_off(serial_against_distributed({dam_break(), {method, "parameters.resolution=20", "viscosity=1e-3"}, 200}));
}

// The vortex carries particles across every cut and, periodic, across the box's edges.
TEST(Distributed, PeriodicVortexIsTheSerialRunToRoundOffAsParticlesMigrate) {
  std::size_t migrated = 0;
  expect_round_off(serial_against_distributed({find_builtin_scene("taylor_green")->yaml, {"parameters.resolution=30"}, 150},
                                              [&](MpiDistribution& d) { migrated = static_cast<std::size_t>(d.sum(static_cast<double>(d.migrated_in()))); }));
  if (processes() > 1) {
    EXPECT_GT(migrated, 50u) << "few particles crossed a cut: the test shows little migration";
  }
}

// The tank drains through its outflow layer (the layer's fill a sum over the processes, fluid
// joining it and leaving it at the processes that hold it) with AKDE's h (its mean a sum over
// the processes).
TEST(Distributed, TankDrainIsTheSerialRunToRoundOff) {
  std::size_t removed = 0;
  const Difference d = serial_against_distributed({find_builtin_scene("tank_drain")->yaml, {"parameters.resolution=60"}, 400}, nullptr,
                                                  [&](const Solver& serial) { removed = serial.removed_at_outlets(); });
  expect_round_off(d);
  EXPECT_GT(removed, 0u) << "nothing drained: the test shows no particle leaving through the outlet";
}

// The channel's inlet refills its zone and its outlet takes the fluid that leaves, each process
// of its own particles (the refills before its halo, their ids agreed over the processes). Half a
// plate distance long, the channel is cut along the flow at 2 processes, so both refill and drain
// at once. With a sound speed of 10 U the inlet feeds 5 columns in 400 steps (longer, the runs part
// by more than round-off at one process too: the sums in another order, amplified).
TEST(Distributed, ChannelsOpeningsAreTheSerialRunToRoundOff) {
  std::size_t entered = 0, left = 0;
  const Difference d = serial_against_distributed({find_builtin_scene("channel")->yaml, {"parameters.resolution=10", "parameters.length=H/2", "c0=10*U"}, 400}, nullptr,
                                                  [&](const Solver& serial) {
                                                    for (const OpeningFlow& f : serial.openings().flows()) {
                                                      entered += f.particles_in;
                                                      left += f.particles_out;
                                                    }
                                                  });
  expect_round_off(d);
  EXPECT_GE(entered, 50u) << "few particles entered: the test shows little refilling";
  EXPECT_GT(left, 10u) << "few particles left: the test shows little outflow";
}

// Splitting and merging over processes: each particle split or merged as its owner chose, the
// halo's copies alike, the daughters' ids the serial run's (numbered in the order of their parents'
// ids), the band's graded h across the cuts. The dam break refined in its lower part (leapfrog, h by
// its rate, as scripts/same_outputs.sh runs it); the periodic vortex carries particles through a
// small zone, where they split, and out of it, where they merge again, across the cuts.
TEST(Distributed, RefinementIsTheSerialRunToRoundOff) {
  std::size_t split = 0, merged = 0;
  const auto count = [&](const Solver& serial) {
    split += serial.split_count();
    merged += serial.merge_count();
  };
  expect_round_off(serial_against_distributed(
      {dam_break(),
       {"parameters.resolution=20", "integrator=leapfrog", "smoothing_length=rate", "refinement.zones=[{rectangle: [0, 0, 0.146, 0.08]}]",
        "refinement.merge=on", "refinement.velocity_gradient=15"},
       300},
      {}, count));
  // The vortex with a zone (h jumps at its edge) amplifies round-off: at one process, where only
  // the sort's moments differ, the runs part by 1.2e-11 of the largest speed after 320 steps.
  const Difference vortex = serial_against_distributed(
      {find_builtin_scene("taylor_green")->yaml,
       {"parameters.resolution=30", "refinement.zones=[{rectangle: [0.2, 0.45, 0.3, 0.55]}]", "refinement.merge=on"}, 320},
      nullptr, count);
  EXPECT_TRUE(vortex.same_particles);
  EXPECT_LT(std::max({vortex.position, vortex.velocity, vortex.density}), 10 * round_off);
  // The paper's remedy for the tank: refined near the plate and the drain, through its outlet.
  expect_round_off(serial_against_distributed(
      {find_builtin_scene("tank_drain")->yaml,
       {"parameters.resolution=60", "refinement={near: [{wall: plate, distance: 0.01}, {outlet: drain, distance: 0.01}], merge: on}"}, 670},
      {}, count));
  EXPECT_GT(split, 200u) << "few particles split: the test shows little refinement";
  EXPECT_GT(merged, 5u) << "few groups merged: the test shows little merging";
}

// Time bins over a refined zone (h halves, and so do the steps): the coarse steps are agreed over
// the processes, each sweep of the neighbour rule reads the halo's bins from their owners, and
// between sub-steps the halo takes its owners' state; with shifting, whose lists a halo chosen
// again mid-step must search anew; under leapfrog and (shifted) Verlet.
TEST(Distributed, TimeBinsAreTheSerialRunToRoundOff) {
  for (const auto& [integrator, shifting] : {std::pair{"integrator=leapfrog", "shifting=off"},
                                             std::pair{"integrator=leapfrog", "shifting=on"},
                                             std::pair{"integrator=verlet", "shifting=on"}}) {
    std::size_t steps = 0, sub_steps = 0, evaluations = 0;
    const auto count = [&](const Solver& serial) {
      steps = serial.steps();
      sub_steps = serial.sub_steps();
      evaluations = serial.particle_evaluations();
    };
    expect_round_off(serial_against_distributed(
        {dam_break(),
         {"parameters.resolution=20", integrator, "time_bins=on", "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]",
          "refinement.transition=4", shifting},
         150},
        {}, count));
    EXPECT_GT(sub_steps, steps) << "one bin: the test shows no local time stepping";
    EXPECT_GT(evaluations, 0u);
  }
}

// The halo chosen again between sub-steps (a particle moved too far mid-step; here the halo is
// made to expire after 0.05 % of its margin, at most sub-steps): the processes' stores are
// numbered anew mid-step, the particles starting a step are listed again for the shift, and the
// refinement's criteria read lists searched at the coarse step's end.
TEST(Distributed, TimeBinsWithAHaloChosenAgainBetweenSubStepsAreTheSerialRunToRoundOff) {
  for (const char* integrator : {"integrator=leapfrog", "integrator=verlet"}) {
    Case c{dam_break(),
           {"parameters.resolution=20", integrator, "time_bins=on", "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]",
            "refinement.transition=4", "shifting=on"},
           60};
    c.margin_used = 0.0005;
    std::size_t chosen = 0;
    expect_round_off(serial_against_distributed(c, [&](MpiDistribution& d) { chosen = d.halos_chosen_between_sub_steps(); }));
    if (processes() > 1) {
      EXPECT_GT(chosen, 30u) << integrator << ": the halo was seldom chosen between sub-steps: the test shows little of it";
    }
  }
}

// Particles of two smoothing lengths, the larger reaching further into the neighbour's region:
// the halo is as deep as the largest support.
TEST(Distributed, MixedSmoothingLengthsAreTheSerialRunToRoundOff) {
  const auto mixed = [](ParticleStore& s) {
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.x[i] < 0.07) s.h[i] *= 1.4;
  };
  expect_round_off(serial_against_distributed({dam_break(), {"parameters.resolution=20"}, 200, mixed}));
}

// The halo's depth is what the step reads: a halo of one support, the pairs' reach, and the
// particles near a cut read neighbours whose values are not the serial run's. (The solver's depth
// counts every traversal and one more support for what moves; at two supports the difference is
// already 1e-9 dp, the later traversals' errors being small.)
TEST(Distributed, AHaloOfOneSupportIsNotEnough) {
  if (processes() == 1) GTEST_SKIP() << "one process has no halo";
  const Difference d = serial_against_distributed({dam_break(), {"parameters.resolution=20", "shifting=on"}, 200, {}, 1});
  EXPECT_GT(std::max({d.position, d.velocity, d.density}), 1e-6);
}

// A process that fails mid-step (here its search meets a particle with no position) says so at the
// next collective another process asks for in that step (the tank's AKDE mean and outflow layer
// have them; without the agreement OpenMPI fails the run), and every process stops with its
// message: none is left waiting in a collective the failed one never enters.
TEST(Distributed, AFailureOnOneProcessMidStepStopsEveryProcessWithItsMessage) {
  if (processes() == 1) GTEST_SKIP() << "one process cannot fail alone";
  const Scene scene = parse_scene(std::string(find_builtin_scene("tank_drain")->yaml), "tank_drain",
                                  {"parameters.resolution=60", "neighbour_skin=0"});  // a search every step
  const BuiltScene built = build_scene(scene);
  MpiDistribution distribution(MPI_COMM_WORLD);
  ParticleStore local;
  const auto solver = start_distributed_solver(distribution, built.particles, local, built.solver);
  constexpr double no_output = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) distribution.step(*solver, local, no_output);
  const int last = processes() - 1;
  if (distribution.rank() == last) local.x[0] = std::numeric_limits<double>::quiet_NaN();  // an own particle
  std::string message;
  try {
    distribution.step(*solver, local, no_output);
  } catch (const SimulationError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("non-finite position"), std::string::npos) << message;
  EXPECT_NE(message.find("(on process " + std::to_string(last) + " of " + std::to_string(processes()) + ")"), std::string::npos)
      << message;
}

// What a user runs: sph's run of the scene over the processes writes the serial run's numbers.
TEST(Distributed, RunOfASceneGivesTheSerialNumbers) {
  const Scene scene = parse_scene(std::string(dam_break()), "dam_break", {"parameters.resolution=20", "end_time=0.03"});
  RunOptions options;
  options.write_files = false;
  options.progress = false;
  options.adapt_threads = false;
  const RunResult serial = run_scene(scene, options);
  MpiDistribution distribution(MPI_COMM_WORLD);
  options.distribution = &distribution;
  const RunResult distributed = run_scene(scene, options);
  const Json::Value &a = serial.summary, &b = distributed.summary;
  EXPECT_EQ(a["steps"], b["steps"]);
  EXPECT_EQ(a["sim_time"], b["sim_time"]);
  for (const char* measure : {"front_vs_T", "front_vs_T_best_delay"}) {
    const double x = a["validation"][measure]["rms"].asDouble(), y = b["validation"][measure]["rms"].asDouble();
    if (processes() == 1) {
      EXPECT_EQ(x, y) << measure;  // the serial run itself
    } else {
      EXPECT_NEAR(x, y, round_off * x) << measure;
    }
  }
  EXPECT_EQ(b.isMember("processes"), processes() > 1);
}

std::string file_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A run paused with a checkpoint and resumed at as many processes writes what the run in one go
// writes, byte for byte: each process resumes with its own particles in its own order, the
// regions and the halo as they were; the channel's openings with what crossed them, a refined
// run with the parents its daughters merge back into, a run in time bins with each particle's last step.
TEST(Distributed, ACheckpointResumedAtAsManyProcessesIsTheSameRunByteForByte) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int id = static_cast<int>(getpid());
  MPI_Bcast(&id, 1, MPI_INT, 0, MPI_COMM_WORLD);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("sph_distributed_test_" + std::to_string(id));
  struct Paused {
    const char* name;
    std::vector<std::string> sets;
    double stop_at;
  };
  for (const Paused& p : {Paused{"dam_break", {"parameters.resolution=20", "end_time=0.03", "output_interval=0.005"}, 0.012},
                          Paused{"channel", {"parameters.resolution=10", "c0=10*U", "end_time=0.6", "output_interval=0.1"}, 0.25},
                          Paused{"dam_break",
                                 {"parameters.resolution=20", "end_time=0.03", "output_interval=0.005", "integrator=leapfrog",
                                  "refinement.zones=[{rectangle: [0, 0, 0.146, 0.08]}]", "refinement.merge=on"},
                                 0.012},
                          Paused{"dam_break",
                                 {"parameters.resolution=20", "end_time=0.03", "output_interval=0.005", "integrator=leapfrog",
                                  "time_bins=on", "refinement.zones=[{rectangle: [0, 0, 0.6, 0.146]}]", "refinement.transition=4"},
                                 0.012}}) {
    std::vector<std::string> sets = p.sets;
    sets.push_back("pictures=[]");
    const Scene scene = parse_scene(std::string(find_builtin_scene(p.name)->yaml), p.name, sets);
    RunOptions options;
    options.write_files = rank == 0;
    options.progress = false;
    options.adapt_threads = false;
    options.overwrite = true;
    const auto run = [&](const std::filesystem::path& out, double stop_at, io::Checkpoint* resume) {
      MpiDistribution distribution(MPI_COMM_WORLD);
      RunOptions o = options;
      o.out_dir = out;
      o.stop_at = stop_at;
      o.resume = resume;
      o.distribution = &distribution;
      return run_scene(scene, o);
    };
    run(dir / "whole", std::numeric_limits<double>::infinity(), nullptr);
    EXPECT_TRUE(run(dir / "resumed", p.stop_at, nullptr).paused) << p.name;
    MPI_Barrier(MPI_COMM_WORLD);  // the first process has written the checkpoint
    Resumable resumable = read_checkpoint(dir / "resumed");
    EXPECT_TRUE(run(dir / "resumed", std::numeric_limits<double>::infinity(), &resumable.checkpoint).diagnosis.empty()) << p.name;
    if (rank == 0) {
      for (const char* file : {"diagnostics.csv", "particles.pvd", "particles_000006.vtp"}) {
        const std::string whole = file_bytes(dir / "whole" / file), resumed = file_bytes(dir / "resumed" / file);
        EXPECT_FALSE(whole.empty()) << p.name << ": " << file;
        EXPECT_TRUE(whole == resumed) << p.name << ": " << file << " differs";
      }
      std::filesystem::remove_all(dir);
    }
    MPI_Barrier(MPI_COMM_WORLD);
  }
}

}  // namespace
}  // namespace sph

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int failed = RUN_ALL_TESTS();
  MPI_Finalize();
  return failed;
}
