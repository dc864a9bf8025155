#pragma once
// PNG pictures of the particles, readable without ParaView: each particle a filled disc, fluid
// coloured by a scalar field through the viridis colour map, walls grey, outlet particles red, on
// a white background, with a colour bar strip along the bottom edge (left = range min, right =
// max; no labels: the range is the caller's to print). Software rasterisation, no OpenGL, so it
// runs on headless machines.

#include "sph/particles/particle_store.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace sph::io {

using Rgb = std::array<std::uint8_t, 3>;

inline constexpr Rgb background_colour{255, 255, 255};
inline constexpr Rgb wall_colour{150, 150, 150};
inline constexpr Rgb outlet_colour{214, 39, 40};
inline constexpr Rgb non_finite_colour{0, 0, 0};  // a NaN or inf value: a diverged particle shows

// An 8-bit RGB picture, row-major, row 0 at the top (as a viewer shows it).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 * width * height

  Rgb at(int column, int row) const;
  void set(int column, int row, Rgb c);
};

// Viridis (matplotlib's perceptually uniform map), t in [0, 1] (clamped), interpolated linearly
// between nine samples of the published table.
Rgb viridis(double t);

struct WorldBox {
  double x0 = 0, y0 = 0, x1 = 1, y1 = 1;  // [m]
};

struct ParticleImageOptions {
  std::string field = "p";  // colour-by field: a store name ("p") or its output name ("pressure")
  WorldBox box;             // the part of the world drawn
  int width = 800;          // pixels; the height follows from the box's aspect ratio
  // Disc radius [m]; 0: the particle's own area as a disc, sqrt(m / (pi rho)), so the painted area
  // matches the fluid's and split daughters come out smaller (h / 2 where m or rho is not > 0).
  // At least one pixel is drawn.
  double radius = 0;
  // Colour range; NaN: min and max of the field over the fluid particles.
  double range_min = std::numeric_limits<double>::quiet_NaN();
  double range_max = std::numeric_limits<double>::quiet_NaN();
  bool colour_bar = true;
};

struct ColourRange {
  double min, max;
};

// The range render_particles uses for these options (for printing beside the picture). A constant
// field gets min - 0.5 .. max + 0.5, so that it shows the middle colour.
ColourRange colour_range(const ParticleStore& store, const ParticleImageOptions& options);

// Rasterises the particles; walls first, then outlet, then fluid on top. Throws
// std::invalid_argument for an unknown field, an empty box or a width < 1.
RgbImage render_particles(const ParticleStore& store, const ParticleImageOptions& options);

// Lays images left to right with `gap` background pixels between them, tops aligned (a shorter
// image is padded with background below). For comparison figures.
RgbImage side_by_side(std::span<const RgbImage> images, int gap = 8);

// Writes a PNG (atomically; std::runtime_error naming the path and the OS reason).
void write_png(const std::filesystem::path& path, const RgbImage& image);
// Reads an 8-bit RGB or RGBA PNG (alpha dropped), e.g. to lay pictures of several runs side by side.
RgbImage read_png(const std::filesystem::path& path);

}  // namespace sph::io
