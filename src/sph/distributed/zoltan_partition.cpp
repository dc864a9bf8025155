#include "sph/distributed/zoltan_partition.hpp"

#include <zoltan.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

void check(int code, const char* what) {
  if (code != ZOLTAN_OK && code != ZOLTAN_WARN) throw std::runtime_error(std::string("Zoltan: ") + what + " failed (code " + std::to_string(code) + ")");
}

}  // namespace

ZoltanPartition::ZoltanPartition(MPI_Comm comm) {
  float version = 0.0f;
  check(Zoltan_Initialize(0, nullptr, &version), "Zoltan_Initialize");
  zoltan_ = Zoltan_Create(comm);
  if (!zoltan_) throw std::runtime_error("Zoltan: Zoltan_Create failed");
  int processes = 1;
  MPI_Comm_size(comm, &processes);
  regions_.resize(static_cast<std::size_t>(processes));
  const auto set = [&](const char* name, const char* value) { check(Zoltan_Set_Param(zoltan_, name, value), name); };
  set("DEBUG_LEVEL", "0");
  set("LB_METHOD", "RCB");
  set("KEEP_CUTS", "1");       // the regions, read after each cut
  set("AVERAGE_CUTS", "1");    // a cut halfway between the particles on either side
  set("RETURN_LISTS", "NONE");  // ownership is geometric: owner() of each particle's position
  set("NUM_GID_ENTRIES", "1");
  set("NUM_LID_ENTRIES", "1");
  set("OBJ_WEIGHT_DIM", "1");
  set("IMBALANCE_TOL", "1.02");
  Zoltan_Set_Num_Obj_Fn(
      zoltan_, [](void* data, int* error) {
        *error = ZOLTAN_OK;
        return static_cast<int>(static_cast<Objects*>(data)->x.size());
      },
      &objects_);
  Zoltan_Set_Obj_List_Fn(
      zoltan_,
      [](void* data, int, int, ZOLTAN_ID_PTR global_ids, ZOLTAN_ID_PTR local_ids, int, float* weights, int* error) {
        const Objects& o = *static_cast<Objects*>(data);
        for (std::size_t i = 0; i < o.x.size(); ++i) {
          global_ids[i] = static_cast<ZOLTAN_ID_TYPE>(i);  // only the cuts are used: the ids need not be global
          local_ids[i] = static_cast<ZOLTAN_ID_TYPE>(i);
          weights[i] = o.weights[i];
        }
        *error = ZOLTAN_OK;
      },
      &objects_);
  Zoltan_Set_Num_Geom_Fn(
      zoltan_, [](void*, int* error) {
        *error = ZOLTAN_OK;
        return 2;
      },
      nullptr);
  Zoltan_Set_Geom_Multi_Fn(
      zoltan_,
      [](void* data, int, int, int count, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR local_ids, int, double* coordinates, int* error) {
        const Objects& o = *static_cast<Objects*>(data);
        for (int k = 0; k < count; ++k) {
          const std::size_t i = local_ids[k];
          coordinates[2 * k] = o.x[i];
          coordinates[2 * k + 1] = o.y[i];
        }
        *error = ZOLTAN_OK;
      },
      &objects_);
}

ZoltanPartition::~ZoltanPartition() { Zoltan_Destroy(&zoltan_); }

void ZoltanPartition::cut(std::span<const double> x, std::span<const double> y, std::span<const float> weights) {
  objects_ = {x, y, weights};
  int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr, export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr, *export_parts = nullptr;
  const int code = Zoltan_LB_Partition(zoltan_, &changes, &gid_entries, &lid_entries, &imports, &import_gids, &import_lids,
                                       &import_procs, &import_parts, &exports, &export_gids, &export_lids, &export_procs,
                                       &export_parts);
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  objects_ = {};
  check(code, "Zoltan_LB_Partition");
  if (regions_.size() == 1) {  // no cut: Zoltan keeps no box
    constexpr double inf = std::numeric_limits<double>::infinity();
    regions_[0] = {-inf, -inf, inf, inf};
    return;
  }
  for (std::size_t r = 0; r < regions_.size(); ++r) {
    int dimensions = 0;
    double z0 = 0.0, z1 = 0.0;
    Rectangle& g = regions_[r];
    check(Zoltan_RCB_Box(zoltan_, static_cast<int>(r), &dimensions, &g.x0, &g.y0, &z0, &g.x1, &g.y1, &z1), "Zoltan_RCB_Box");
  }
}

int ZoltanPartition::owner(double x, double y) const {
  for (std::size_t r = 0; r < regions_.size(); ++r) {
    const Rectangle& g = regions_[r];
    if (x >= g.x0 && x < g.x1 && y >= g.y0 && y < g.y1) return static_cast<int>(r);
  }
  throw std::runtime_error("a particle at (" + std::to_string(x) + ", " + std::to_string(y) + ") is in no process's region");
}

void ZoltanPartition::processes_meeting(double x0, double y0, double x1, double y1, std::vector<int>& processes) const {
  processes.clear();
  for (std::size_t r = 0; r < regions_.size(); ++r) {
    const Rectangle& g = regions_[r];
    if (x1 >= g.x0 && x0 < g.x1 && y1 >= g.y0 && y0 < g.y1) processes.push_back(static_cast<int>(r));
  }
}

}  // namespace sph
