#pragma once
// The partition of the plane among a distributed run's processes: Zoltan's recursive coordinate
// bisection of the particles, weighted by what each costs. Bisection cuts the plane into one
// rectangle a process (the outer ones reaching to infinity), and those rectangles are kept: a
// point's process, and the processes a box meets, are found from them, and they are what a
// checkpoint saves of the partition.

#include <mpi.h>

#include <span>
#include <vector>

#include "sph/geometry/shapes.hpp"

struct Zoltan_Struct;

namespace sph {

class ZoltanPartition {
 public:
  explicit ZoltanPartition(MPI_Comm comm);
  ~ZoltanPartition();
  ZoltanPartition(const ZoltanPartition&) = delete;
  ZoltanPartition& operator=(const ZoltanPartition&) = delete;

  // Cuts the plane anew so that each process's share of the weights of the particles at (x, y),
  // each process handing in its own, is as even as bisection allows.
  void cut(std::span<const double> x, std::span<const double> y, std::span<const float> weights);
  // The process whose region holds the point: each region holds its lower edges, not its upper.
  int owner(double x, double y) const;
  // The processes whose regions meet the box [x0, x1] x [y0, y1], into `processes` (replaced).
  void processes_meeting(double x0, double y0, double x1, double y1, std::vector<int>& processes) const;

  // Each process's region, [x0, x1) x [y0, y1).
  const std::vector<Rectangle>& regions() const { return regions_; }
  // A checkpoint's regions, in place of a cut.
  void set_regions(std::vector<Rectangle> regions) { regions_ = std::move(regions); }

 private:
  struct Objects {
    std::span<const double> x, y;
    std::span<const float> weights;
  };
  Zoltan_Struct* zoltan_ = nullptr;
  Objects objects_;
  std::vector<Rectangle> regions_;
};

}  // namespace sph
