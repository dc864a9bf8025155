#pragma once
// Particle output for ParaView: one binary .vtp (VTK XML poly data, appended raw, zlib) per output
// time, <base>_000000.vtp, <base>_000001.vtp, ..., and the collection <base>.pvd that lists them
// with their times. The .pvd is rewritten (atomically) after every frame, so the series written
// so far always opens, whenever the run stops.
//
// The writer loops over the store's field registry (for_each_field): every field the store has
// allocated is written, optional ones included, under the names of field_names.hpp.

#include "sph/particles/particle_store.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sph::io {

class Archive;

class VtkSeriesWriter {
 public:
  // Creates `directory` if missing (std::runtime_error naming it and the OS reason if it cannot).
  // Frames of an earlier run in the same directory are overwritten as the new ones are written;
  // the .pvd lists only this writer's frames.
  explicit VtkSeriesWriter(std::filesystem::path directory, std::string base_name = "particles");

  // Writes the next frame at simulated time `time` and rewrites the .pvd; returns the .vtp path.
  std::filesystem::path write(const ParticleStore& store, double time);

  std::size_t frame_count() const { return frames_.size(); }
  // The frames written so far (a checkpoint's part). Restoring rewrites the .pvd to list them and
  // removes the frames a run wrote after its checkpoint.
  void persist(Archive& archive);
  const std::filesystem::path& directory() const { return directory_; }
  std::filesystem::path pvd_path() const { return directory_ / (base_name_ + ".pvd"); }

 private:
  struct Frame {
    double time;
    std::string file;  // relative to the directory, as the .pvd refers to it
  };
  void write_pvd() const;

  std::filesystem::path directory_;
  std::string base_name_;
  std::vector<Frame> frames_;
};

// Encodes the store as one .vtp document (what VtkSeriesWriter writes per frame).
std::string encode_vtp(const ParticleStore& store);

}  // namespace sph::io
