#pragma once
// The run's particle pictures: FIELDS_tT.png at the picture times (several fields side by side),
// pictures.png (a sheet of them all, each labelled with its time) and, when the scene asks,
// movie.gif, a frame at every output time. A picture's colour range is its own (1st to 99th
// percentile unless picture_range is set); the movie's only widens, to the frames' ranges so far,
// so that its colours do not flicker from frame to frame. The ranges and clipped shares go to
// summary.json.

#include <json/value.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sph/io/gif_movie.hpp"
#include "sph/io/particle_image.hpp"
#include "sph/scene/scene.hpp"

namespace sph {

class PictureSeries {
 public:
  // Writes nothing with `out_dir` null, and nothing before the first picture or frame. Throws
  // SceneError naming picture_field when a field is not in the store (before the run, not at
  // the first picture).
  PictureSeries(const Scene& scene, const ParticleStore& store, const std::filesystem::path* out_dir);
  void picture(const ParticleStore& store, double t);      // a picture time
  void movie_frame(const ParticleStore& store, double t);  // an output time
  // summary.json's `pictures`; with `write_files`, the sheet and the movie (and its `movie` entry).
  void finish(Json::Value& summary, bool write_files = true);
  // The pictures drawn and the movie so far (a checkpoint's part), and a checkpointed run's
  // continued from where save() left them.
  void save(io::Archive& archive);
  void resume(io::Archive& archive);

 private:
  io::RgbImage render(const ParticleStore& store, std::vector<io::ParticleImageOptions> fields, double t, int width,
                      Json::Value* ranges) const;

  std::vector<io::ParticleImageOptions> fields_;
  std::vector<io::ParticleImageOptions> movie_fields_;  // with the movie's ranges so far
  std::vector<bool> movie_range_set_;                   // by a frame where the field varied
  std::string name_;  // the fields' names joined, for file names
  std::filesystem::path dir_;
  Json::Value list_{Json::arrayValue};
  bool wants_movie_ = false;
  std::unique_ptr<io::GifMovie> movie_;
};

}  // namespace sph
