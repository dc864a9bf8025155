#include "sph/distributed/mpi_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "sph/neighbours/neighbour_search.hpp"
#include "sph/particles/particle_transfer.hpp"
#include "sph/particles/spatial_sort.hpp"
#include "sph/time/time_step.hpp"

namespace sph {

namespace {

using Clock = std::chrono::steady_clock;

// A SimulationError that agree_on_failure() has already said on every process.
class AgreedFailure : public SimulationError {
 public:
  using SimulationError::SimulationError;
};

double max_h(const ParticleStore& s, std::size_t count) {
  double h = 0.0;
  for (std::size_t i = 0; i < count; ++i) h = std::max(h, s.h[i]);
  return h;
}

// Every process's `mine`, in process order, on every process; `lengths` each one's count.
template <typename T>
std::vector<T> all_gathered(MPI_Comm comm, std::span<const T> mine, MPI_Datatype type, std::vector<int>& lengths) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const int length = static_cast<int>(mine.size());
  lengths.resize(static_cast<std::size_t>(size));
  std::vector<int> offsets(static_cast<std::size_t>(size));
  MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, comm);
  std::exclusive_scan(lengths.begin(), lengths.end(), offsets.begin(), 0);
  std::vector<T> all(static_cast<std::size_t>(offsets.back() + lengths.back()));
  MPI_Allgatherv(mine.data(), length, type, all.data(), lengths.data(), offsets.data(), type, comm);
  return all;
}

}  // namespace

MpiDistribution::MpiDistribution(MPI_Comm comm, double margin_used) : comm_(comm), margin_used_(margin_used) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  partition_ = std::make_unique<ZoltanPartition>(comm_);
}

void MpiDistribution::distribute(const ParticleStore& global, ParticleStore& local, const SolverOptions& options,
                                 std::size_t halo_depth) {
  take_options(options);
  halo_depth_ = halo_depth;
  // Every process holds every particle: each hands its slice to the first cut.
  const std::size_t n = global.size();
  take_range(global, n * static_cast<std::size_t>(rank_) / static_cast<std::size_t>(size_),
             n * static_cast<std::size_t>(rank_ + 1) / static_cast<std::size_t>(size_), local);
  cut(local);
  migrate(local);
  sort_owned(local);
  make_halo(local);
}

void MpiDistribution::take_range(const ParticleStore& global, std::size_t begin, std::size_t end, ParticleStore& local) {
  local = ParticleStore{};
  enable_fields_of(global, local);
  local.set_next_id(global.next_id());
  std::vector<std::uint32_t> range(end - begin);
  std::iota(range.begin(), range.end(), static_cast<std::uint32_t>(begin));
  std::vector<std::byte> bytes;
  pack_particles(global, range, bytes);
  append_packed(local, bytes);
  owned_ = local.size();
}

void MpiDistribution::sort_owned(ParticleStore& local) {
  if (sort_interval_ <= 0 || owned_ == 0) return;
  const double h_min = *std::min_element(local.h.begin(), local.h.begin() + static_cast<std::ptrdiff_t>(owned_));
  sort_by_cell(local, support_ * h_min, sort_grid_);
}

void MpiDistribution::take_options(const SolverOptions& options) {
  options_ = options;
  support_ = kernel_support(options.kernel);
  sort_interval_ = options.sort_interval;
}

void MpiDistribution::prepare_checkpoint(Solver& solver) {
  io::Archive solver_state;
  solver.persist(solver_state);
  std::string own_solver = solver_state.bytes();
  io::Archive mine;
  mine(sent_, chosen_x_, chosen_y_, chosen_h_, own_solver);
  int length = static_cast<int>(mine.bytes().size());
  std::vector<int> lengths(static_cast<std::size_t>(size_)), offsets(static_cast<std::size_t>(size_));
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm_);
  std::exclusive_scan(lengths.begin(), lengths.end(), offsets.begin(), 0);
  std::string all(rank_ == 0 ? static_cast<std::size_t>(offsets.back() + lengths.back()) : 0, '\0');
  MPI_Gatherv(mine.bytes().data(), length, MPI_BYTE, all.data(), lengths.data(), offsets.data(), MPI_BYTE, 0, comm_);
  checkpoint_states_.clear();
  if (rank_ != 0) return;
  for (int r = 0; r < size_; ++r) checkpoint_states_.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
}

void MpiDistribution::persist(io::Archive& a) {
  a.section("processes");
  std::uint64_t processes = static_cast<std::uint64_t>(size_);
  std::vector<Rectangle> regions = partition_->regions();
  a(processes, gathered_counts_, regions, halo_depth_, rebalances_, checkpoint_states_);
}

void MpiDistribution::resume(io::Archive& a, const ParticleStore& global, ParticleStore& local, const SolverOptions& options) {
  take_options(options);
  a.section("processes");
  std::uint64_t processes = 0;
  std::vector<Rectangle> regions;
  a(processes, gathered_counts_, regions, halo_depth_, rebalances_, checkpoint_states_);
  if (processes != static_cast<std::uint64_t>(size_))
    a.refuse("a run of " + std::to_string(processes) + " processes, resumed with " + std::to_string(size_) +
             " (resume it with as many: its particles are held in their processes' order)");
  const std::uint64_t held = std::accumulate(gathered_counts_.begin(), gathered_counts_.end(), std::uint64_t{0});
  if (gathered_counts_.size() != processes || regions.size() != processes || checkpoint_states_.size() != processes ||
      held != global.size() || halo_depth_ == 0 || halo_depth_ > 64)
    a.refuse(std::to_string(gathered_counts_.size()) + " processes' counts of " + std::to_string(held) + " particles for " +
             std::to_string(global.size()) + ", " + std::to_string(regions.size()) + " regions, a halo " +
             std::to_string(halo_depth_) + " supports deep");
  partition_->set_regions(std::move(regions));
  const std::uint64_t begin = std::accumulate(gathered_counts_.begin(), gathered_counts_.begin() + rank_, std::uint64_t{0});
  take_range(global, begin, begin + gathered_counts_[static_cast<std::size_t>(rank_)], local);
  // The halo as the process had it, so that its sums run in the same order.
  io::Archive state(checkpoint_states_[static_cast<std::size_t>(rank_)], "the checkpoint's halo of process " + std::to_string(rank_));
  std::string own_solver;
  state(sent_, chosen_x_, chosen_y_, chosen_h_, own_solver);
  state.expect_end();
  resumed_solver_ = io::Archive(std::move(own_solver), "the checkpoint's solver of process " + std::to_string(rank_));
  const auto within = [&](const std::vector<std::uint32_t>& list) {
    return std::all_of(list.begin(), list.end(), [&](std::uint32_t i) { return i < owned_; });
  };
  if (sent_.size() != processes || chosen_x_.size() != owned_ || chosen_y_.size() != owned_ || !std::all_of(sent_.begin(), sent_.end(), within))
    a.refuse("a halo of process " + std::to_string(rank_) + " that is not of its " + std::to_string(owned_) + " particles");
  checkpoint_states_.clear();
  send_halo(local, false);
  halo_ = local.size() - owned_;
}

void MpiDistribution::cut(const ParticleStore& local) {
  std::vector<float> weights(owned_);
  for (std::size_t i = 0; i < owned_; ++i) weights[i] = static_cast<float>(particle_cost(local.kind[i]));
  partition_->cut(std::span(local.x).first(owned_), std::span(local.y).first(owned_), weights);
  ++rebalances_;
}

void MpiDistribution::migrate(ParticleStore& local) {
  std::vector<std::vector<std::uint32_t>> leaving(static_cast<std::size_t>(size_));
  flags_.assign(local.size(), 0);
  for (std::size_t i = 0; i < owned_; ++i) {
    const int owner = partition_->owner(local.x[i], local.y[i]);
    if (owner == rank_) continue;
    leaving[static_cast<std::size_t>(owner)].push_back(static_cast<std::uint32_t>(i));
    flags_[i] = 1;
  }
  std::vector<std::vector<std::byte>> outgoing(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r)
    if (r != rank_) pack_particles(local, leaving[static_cast<std::size_t>(r)], outgoing[static_cast<std::size_t>(r)]);
  local.remove_if_flagged(flags_);
  const std::size_t arrived = append_packed(local, all_to_all(outgoing));
  if (exchanges_ > 0) migrated_in_ += arrived;
  owned_ = local.size();
}

void MpiDistribution::make_halo(ParticleStore& local) {
  double h = max_h(local, owned_);
  MPI_Allreduce(MPI_IN_PLACE, &h, 1, MPI_DOUBLE, MPI_MAX, comm_);
  const double width = static_cast<double>(halo_depth_) * support_ * h;
  const Domain& d = options_.domain;
  const double lx = d.periodic_x ? d.x_max - d.x_min : 0.0, ly = d.periodic_y ? d.y_max - d.y_min : 0.0;
  std::vector<std::vector<std::uint32_t>> copies(static_cast<std::size_t>(size_));
  std::vector<int> meeting;
  std::vector<std::size_t> last_sent(static_cast<std::size_t>(size_), owned_);  // a particle goes once to each process
  for (std::size_t i = 0; i < owned_; ++i) {
    // The box and, across a periodic axis, its images that reach into the domain.
    for (const double sx : {0.0, lx, -lx}) {
      const double x = local.x[i] + sx;
      if (sx != 0.0 && (lx == 0.0 || x - width > d.x_max || x + width < d.x_min)) continue;
      for (const double sy : {0.0, ly, -ly}) {
        const double y = local.y[i] + sy;
        if (sy != 0.0 && (ly == 0.0 || y - width > d.y_max || y + width < d.y_min)) continue;
        partition_->processes_meeting(x - width, y - width, x + width, y + width, meeting);
        for (const int r : meeting) {
          std::size_t& last = last_sent[static_cast<std::size_t>(r)];
          if (r == rank_ || last == i) continue;
          last = i;
          copies[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
  }
  sent_ = std::move(copies);
  chosen_x_.assign(local.x.begin(), local.x.begin() + static_cast<std::ptrdiff_t>(owned_));
  chosen_y_.assign(local.y.begin(), local.y.begin() + static_cast<std::ptrdiff_t>(owned_));
  chosen_h_ = h;
  send_halo(local, false);
  halo_ = local.size() - owned_;
  ++exchanges_;
  renumbered_ = true;
}

void MpiDistribution::send_halo(ParticleStore& local, bool in_place) {
  std::vector<std::vector<std::byte>> outgoing(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r)
    if (r != rank_) pack_particles(local, sent_[static_cast<std::size_t>(r)], outgoing[static_cast<std::size_t>(r)]);
  const std::vector<std::byte> received = all_to_all(outgoing);
  if (in_place) overwrite_packed(local, received, owned_);
  else append_packed(local, received);
}

bool MpiDistribution::halo_expired(const ParticleStore& local, bool changed) {
  // The farthest any own particle moved (across a periodic axis, the way it went, not the wrap),
  // and how much further the halo's chains reach as h grows.
  const Domain& d = options_.domain;
  const double lx = d.periodic_x ? d.x_max - d.x_min : 0.0, ly = d.periodic_y ? d.y_max - d.y_min : 0.0;
  double moved2 = 0.0;
  for (std::size_t i = 0; i < owned_; ++i) {
    double dx = local.x[i] - chosen_x_[i], dy = local.y[i] - chosen_y_[i];
    if (lx > 0.0) dx = minimum_image(dx, lx);
    if (ly > 0.0) dy = minimum_image(dy, ly);
    moved2 = std::max(moved2, dx * dx + dy * dy);
  }
  double reach[3] = {std::sqrt(moved2), max_h(local, owned_), changed ? 1.0 : 0.0};
  MPI_Allreduce(MPI_IN_PLACE, reach, 3, MPI_DOUBLE, MPI_MAX, comm_);
  if (reach[2] > 0.0) return true;  // the copies of the changed set are not where the halo holds them
  const double growth = static_cast<double>(halo_depth_) * support_ * std::max(0.0, reach[1] - chosen_h_);
  // A pair of particles closes in by twice what each moved; the margin is one support.
  return 2.0 * reach[0] + growth > margin_used_ * support_ * chosen_h_ || !(reach[0] >= 0.0);
}

void MpiDistribution::drop_halo(ParticleStore& local) {
  flags_.assign(local.size(), 0);
  std::fill(flags_.begin() + static_cast<std::ptrdiff_t>(owned_), flags_.end(), 1);
  local.remove_if_flagged(flags_);
}

void MpiDistribution::set_halo_depth(ParticleStore& local, std::size_t supports, std::size_t own) {
  halo_depth_ = supports;
  owned_ = own;
  drop_halo(local);
  make_halo(local);
}

void MpiDistribution::exchange(ParticleStore& local, std::size_t steps, bool changed) {
  // The serial solver sorts before the steps it starts at multiples of sort_interval (the same on
  // every process).
  const bool sort_due = sort_interval_ > 0 && steps % static_cast<std::size_t>(sort_interval_) == 0;
  if (!sort_due && !halo_expired(local, changed)) {
    send_halo(local, true);
    ++refreshes_;
    return;
  }
  choose_halo_again(local, sort_due);
}

bool MpiDistribution::refresh_halo(ParticleStore& local, std::size_t& own) {
  agree_on_failure("");  // where a process that failed in the sub-step says so
  const Clock::time_point began = Clock::now();
  const bool expired = halo_expired(local, false);
  if (expired) {
    choose_halo_again(local, false);
    ++mid_step_halos_;
  } else {
    send_halo(local, true);
    ++refreshes_;
  }
  exchange_seconds_ += std::chrono::duration<double>(Clock::now() - began).count();
  own = owned_;
  return expired;
}

void MpiDistribution::choose_halo_again(ParticleStore& local, bool sort) {
  drop_halo(local);
  double weight = 0.0;
  for (std::size_t i = 0; i < owned_; ++i) weight += particle_cost(local.kind[i]);
  double load[2] = {weight, weight};  // the largest, and the sum
  MPI_Allreduce(MPI_IN_PLACE, &load[0], 1, MPI_DOUBLE, MPI_MAX, comm_);
  MPI_Allreduce(MPI_IN_PLACE, &load[1], 1, MPI_DOUBLE, MPI_SUM, comm_);
  imbalance_ = load[1] > 0.0 ? load[0] * size_ / load[1] : 1.0;
  if (imbalance_ > rebalance_threshold) cut(local);
  migrate(local);
  if (sort) sort_owned(local);
  make_halo(local);
}

StepReport MpiDistribution::step(Solver& solver, ParticleStore& local, double max_dt) {
  const SolverOptions& o = solver.options();
  MPI_Bcast(&max_dt, 1, MPI_DOUBLE, 0, comm_);  // the first process's outputs set where a step must end
  // The step every process takes: the smallest any asks for (min is exact, so it is the serial
  // run's), its limit the first such process's. Time bins agree on theirs as they choose them.
  StepReport report{max_dt, TimeStepLimit::output};
  if (!o.time_bins) {
    const TimeStepChoice mine = choose_time_step(local, o.time_step, o.eos);
    std::vector<double> dts(static_cast<std::size_t>(size_));
    std::vector<int> limits(static_cast<std::size_t>(size_));
    const int my_limit = static_cast<int>(mine.limit);
    MPI_Allgather(&mine.dt, 1, MPI_DOUBLE, dts.data(), 1, MPI_DOUBLE, comm_);
    MPI_Allgather(&my_limit, 1, MPI_INT, limits.data(), 1, MPI_INT, comm_);
    const std::size_t first = static_cast<std::size_t>(std::min_element(dts.begin(), dts.end()) - dts.begin());
    if (dts[first] <= max_dt) report = {dts[first], static_cast<TimeStepLimit>(limits[first])};
  }
  std::string failure;
  solver.set_own_particles(owned_);
  try {
    if (o.time_bins) {
      if (renumbered_) solver.store_renumbered();
      report = solver.step(max_dt);
    } else {
      solver.step_of(report);
    }
  } catch (const AgreedFailure&) {
    throw;  // said on every process already
  } catch (const SimulationError& e) {
    failure = e.what();
  }
  renumbered_ = false;
  owned_ = solver.own_particles();  // less what its outlets took
  const Clock::time_point stepped = Clock::now();
  agree_on_failure(failure);  // the first collective after the step: where the faster processes wait
  const Clock::time_point began = Clock::now();
  exchange(local, solver.steps(), solver.changed_particles());
  wait_seconds_ += std::chrono::duration<double>(began - stepped).count();
  exchange_seconds_ += std::chrono::duration<double>(Clock::now() - began).count();
  return report;
}

void MpiDistribution::agree_on_failure(const std::string& failure) {
  int failed = failure.empty() ? size_ : rank_;  // the first failing process speaks
  MPI_Allreduce(MPI_IN_PLACE, &failed, 1, MPI_INT, MPI_MIN, comm_);
  if (failed == size_) return;
  int length = static_cast<int>(failure.size());
  MPI_Bcast(&length, 1, MPI_INT, failed, comm_);
  std::string message = failure;
  message.resize(static_cast<std::size_t>(length));
  MPI_Bcast(message.data(), length, MPI_CHAR, failed, comm_);
  throw AgreedFailure(message + " (on process " + std::to_string(failed) + " of " + std::to_string(size_) + ")");
}

void MpiDistribution::gather(const ParticleStore& local, ParticleStore& global) {
  std::vector<std::uint32_t> own(owned_);
  std::iota(own.begin(), own.end(), 0u);
  std::vector<std::byte> mine;
  pack_particles(local, own, mine);
  std::vector<int> lengths;
  global = ParticleStore{};
  enable_fields_of(local, global);
  append_packed(global, all_gathered<std::byte>(comm_, mine, MPI_BYTE, lengths));
  global.set_next_id(local.next_id());
  std::uint64_t count = owned_;
  gathered_counts_.resize(static_cast<std::size_t>(size_));
  MPI_Allgather(&count, 1, MPI_UINT64_T, gathered_counts_.data(), 1, MPI_UINT64_T, comm_);
}

std::vector<std::byte> MpiDistribution::all_to_all(const std::vector<std::vector<std::byte>>& outgoing) {
  const auto n = static_cast<std::size_t>(size_);
  std::vector<int> send_counts(n), send_offsets(n), receive_counts(n), receive_offsets(n);
  for (std::size_t r = 0; r < n; ++r) send_counts[r] = static_cast<int>(outgoing[r].size());
  bytes_sent_ += std::accumulate(send_counts.begin(), send_counts.end(), 0.0);
  std::exclusive_scan(send_counts.begin(), send_counts.end(), send_offsets.begin(), 0);
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, receive_counts.data(), 1, MPI_INT, comm_);
  std::exclusive_scan(receive_counts.begin(), receive_counts.end(), receive_offsets.begin(), 0);
  std::vector<std::byte> sent(static_cast<std::size_t>(send_offsets.back() + send_counts.back()));
  for (std::size_t r = 0; r < n; ++r) std::copy(outgoing[r].begin(), outgoing[r].end(), sent.begin() + send_offsets[r]);
  std::vector<std::byte> received(static_cast<std::size_t>(receive_offsets.back() + receive_counts.back()));
  MPI_Alltoallv(sent.data(), send_counts.data(), send_offsets.data(), MPI_BYTE, received.data(), receive_counts.data(),
                receive_offsets.data(), MPI_BYTE, comm_);
  return received;
}

bool MpiDistribution::first_says(bool value) {
  int said = value ? 1 : 0;
  MPI_Bcast(&said, 1, MPI_INT, 0, comm_);
  return said != 0;
}

std::vector<std::uint64_t> MpiDistribution::concatenate(std::span<const std::uint64_t> values) {
  std::vector<int> lengths;
  return all_gathered(comm_, values, MPI_UINT64_T, lengths);
}

double MpiDistribution::sum(double value) {
  sum_each(std::span(&value, 1));
  return value;
}

void MpiDistribution::sum_each(std::span<double> values) {
  MPI_Allreduce(MPI_IN_PLACE, values.data(), static_cast<int>(values.size()), MPI_DOUBLE, MPI_SUM, comm_);
}

double MpiDistribution::largest(double value) {
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return value;
}

void MpiDistribution::share_with_halo(std::vector<std::uint8_t>& values) {
  std::vector<std::vector<std::byte>> outgoing(static_cast<std::size_t>(size_));
  for (int r = 0; r < size_; ++r)
    if (r != rank_)
      for (const std::uint32_t i : sent_[static_cast<std::size_t>(r)]) outgoing[static_cast<std::size_t>(r)].push_back(std::byte{values[i]});
  const std::vector<std::byte> received = all_to_all(outgoing);  // in the halo's order
  if (owned_ + received.size() != values.size())
    throw std::logic_error("MpiDistribution::share_with_halo: " + std::to_string(received.size()) + " values for a halo of " +
                           std::to_string(values.size() - owned_));
  std::transform(received.begin(), received.end(), values.begin() + static_cast<std::ptrdiff_t>(owned_),
                 [](std::byte b) { return std::to_integer<std::uint8_t>(b); });
}

void MpiDistribution::summarise(Json::Value& summary) {
  // Each process's numbers, in process order.
  constexpr int fields = 6;
  const double mine[fields] = {static_cast<double>(owned_), static_cast<double>(halo_),
                               exchange_seconds_, wait_seconds_, static_cast<double>(migrated_in_), bytes_sent_};
  std::vector<double> all(static_cast<std::size_t>(fields * size_));
  MPI_Allgather(mine, fields, MPI_DOUBLE, all.data(), fields, MPI_DOUBLE, comm_);
  Json::Value& s = summary["processes"];
  s["count"] = size_;
  s["halo_depth_supports"] = static_cast<Json::UInt64>(halo_depth_);
  s["cuts"] = static_cast<Json::UInt64>(rebalances_);
  s["last_imbalance"] = imbalance_;  // the heaviest process's load over the mean, weighted as cut()
  s["halo_refreshes"] = static_cast<Json::UInt64>(refreshes_);  // steps (sub-steps) whose halo was kept, its values sent again
  s["halos_chosen"] = static_cast<Json::UInt64>(exchanges_);
  if (options_.time_bins) s["halos_chosen_between_sub_steps"] = static_cast<Json::UInt64>(mid_step_halos_);
  const char* names[fields] = {"own_particles", "halo_copies", "exchange_seconds", "wait_seconds", "migrated_in",
                               "bytes_sent"};
  for (int f = 0; f < fields; ++f)
    for (int r = 0; r < size_; ++r) s[names[f]].append(all[static_cast<std::size_t>(r * fields + f)]);
}

}  // namespace sph
