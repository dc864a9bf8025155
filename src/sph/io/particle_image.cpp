#include "sph/io/particle_image.hpp"

#include "sph/io/field_names.hpp"
#include "sph/io/file_output.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace sph::io {

Rgb RgbImage::at(int column, int row) const {
  const std::size_t k = 3 * (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column));
  return {rgb[k], rgb[k + 1], rgb[k + 2]};
}

void RgbImage::set(int column, int row, Rgb c) {
  const std::size_t k = 3 * (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + static_cast<std::size_t>(column));
  rgb[k] = c[0];
  rgb[k + 1] = c[1];
  rgb[k + 2] = c[2];
}

namespace {

RgbImage blank(int width, int height) {
  RgbImage image{width, height, {}};
  image.rgb.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t k = 0; k < image.rgb.size(); k += 3)
    std::copy(background_colour.begin(), background_colour.end(), image.rgb.begin() + static_cast<std::ptrdiff_t>(k));
  return image;
}

// The colour-by field as doubles; accepts the store's name or the output name.
std::vector<double> field_values(const ParticleStore& store, const std::string& wanted) {
  std::vector<double> out;
  bool found = false;
  std::string known;
  store.for_each_field([&](std::string_view name, const auto& values) {
    known += (known.empty() ? "" : ", ") + std::string(name);
    if (found || (name != wanted && output_field_name(name) != wanted)) return;
    found = true;
    out.reserve(values.size());
    for (const auto& v : values) out.push_back(static_cast<double>(v));
  });
  if (!found) throw std::invalid_argument("render_particles: no field '" + wanted + "' (the store has " + known + ")");
  return out;
}

ColourRange range_of(const ParticleStore& store, const std::vector<double>& values, const ParticleImageOptions& o) {
  double lo = o.range_min, hi = o.range_max;
  if (std::isnan(lo) || std::isnan(hi)) {
    double flo = std::numeric_limits<double>::infinity(), fhi = -flo;
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (store.kind[i] != ParticleKind::fluid || !std::isfinite(values[i])) continue;
      flo = std::min(flo, values[i]);
      fhi = std::max(fhi, values[i]);
    }
    if (flo > fhi) flo = fhi = 0;  // no finite fluid value
    if (std::isnan(lo)) lo = flo;
    if (std::isnan(hi)) hi = fhi;
  }
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  return {lo, hi};
}

void check(const ParticleImageOptions& o) {
  if (o.width < 1) throw std::invalid_argument("render_particles: width < 1");
  if (!(o.box.x1 > o.box.x0) || !(o.box.y1 > o.box.y0)) throw std::invalid_argument("render_particles: empty box");
}

int bar_height(const ParticleImageOptions& o) { return o.colour_bar ? std::max(6, o.width / 40) : 0; }
constexpr int bar_gap = 2;  // background rows between the particles and the bar

}  // namespace

Rgb viridis(double t) {
  // matplotlib viridis at t = 0, 1/8, ..., 1.
  static constexpr Rgb table[] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},  {44, 114, 142}, {33, 145, 140},
                                  {40, 174, 128}, {94, 201, 98},  {173, 220, 48}, {253, 231, 37}};
  constexpr int last = static_cast<int>(std::size(table)) - 1;
  const double s = std::clamp(t, 0.0, 1.0) * last;
  const int k = std::min(static_cast<int>(s), last - 1);
  const double f = s - k;
  Rgb c;
  for (int j = 0; j < 3; ++j)
    c[j] = static_cast<std::uint8_t>(std::lround((1 - f) * table[k][j] + f * table[k + 1][j]));
  return c;
}

ColourRange colour_range(const ParticleStore& store, const ParticleImageOptions& options) {
  return range_of(store, field_values(store, options.field), options);
}

RgbImage render_particles(const ParticleStore& store, const ParticleImageOptions& o) {
  check(o);
  const std::vector<double> values = field_values(store, o.field);
  const ColourRange range = range_of(store, values, o);
  const double scale = o.width / (o.box.x1 - o.box.x0);  // pixels per metre, both axes
  const double plot_height = std::ceil((o.box.y1 - o.box.y0) * scale);
  if (plot_height > 1e5) throw std::invalid_argument("render_particles: image taller than 100000 pixels");
  const int plot_rows = std::max(1, static_cast<int>(plot_height));
  RgbImage image = blank(o.width, plot_rows + (o.colour_bar ? bar_gap + bar_height(o) : 0));

  auto disc = [&](std::size_t i, Rgb c) {
    double r = o.radius;
    if (!(r > 0)) r = store.m[i] > 0 && store.rho[i] > 0 ? std::sqrt(store.m[i] / (std::numbers::pi * store.rho[i])) : 0.5 * store.h[i];
    // Pixel centres within r_px of the particle; 0.71 > sqrt(2)/2 so the nearest centre is always in.
    const double r_px = std::max(r * scale, 0.71);
    const double px = (store.x[i] - o.box.x0) * scale, py = (o.box.y1 - store.y[i]) * scale;
    if (!std::isfinite(px) || !std::isfinite(py)) return;
    const double c_lo = std::max(0.0, std::floor(px - r_px)), c_hi = std::min(o.width - 1.0, std::ceil(px + r_px));
    const double r_lo = std::max(0.0, std::floor(py - r_px)), r_hi = std::min(plot_rows - 1.0, std::ceil(py + r_px));
    if (c_lo > c_hi || r_lo > r_hi) return;  // outside the box
    const int c0 = static_cast<int>(c_lo), c1 = static_cast<int>(c_hi);
    const int r0 = static_cast<int>(r_lo), r1 = static_cast<int>(r_hi);
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col) {
        const double dx = col + 0.5 - px, dy = row + 0.5 - py;
        if (dx * dx + dy * dy <= r_px * r_px) image.set(col, row, c);
      }
  };
  for (std::size_t i = 0; i < store.size(); ++i)
    if (store.kind[i] == ParticleKind::wall) disc(i, wall_colour);
  for (std::size_t i = 0; i < store.size(); ++i)
    if (store.kind[i] == ParticleKind::outlet) disc(i, outlet_colour);
  for (std::size_t i = 0; i < store.size(); ++i)
    if (store.kind[i] == ParticleKind::fluid)
      disc(i, std::isfinite(values[i]) ? viridis((values[i] - range.min) / (range.max - range.min)) : non_finite_colour);

  if (o.colour_bar)
    for (int col = 0; col < o.width; ++col) {
      const Rgb c = viridis((col + 0.5) / o.width);
      for (int row = plot_rows + bar_gap; row < image.height; ++row) image.set(col, row, c);
    }
  return image;
}

RgbImage side_by_side(std::span<const RgbImage> images, int gap) {
  int width = 0, height = 0;
  for (const RgbImage& im : images) {
    width += im.width;
    height = std::max(height, im.height);
  }
  if (!images.empty()) width += gap * static_cast<int>(images.size() - 1);
  RgbImage out = blank(width, height);
  int left = 0;
  for (const RgbImage& im : images) {
    for (int row = 0; row < im.height; ++row)
      for (int col = 0; col < im.width; ++col) out.set(left + col, row, im.at(col, row));
    left += im.width + gap;
  }
  return out;
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  if (image.width < 1 || image.height < 1) throw std::invalid_argument("write_png: empty image for '" + path.string() + "'");
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  // VTK images run bottom-up (row 0 at the bottom), ours top-down: flip while copying.
  const std::size_t row_bytes = 3 * static_cast<std::size_t>(image.width);
  auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
  for (int row = 0; row < image.height; ++row)
    std::memcpy(dst + static_cast<std::size_t>(image.height - 1 - row) * row_bytes,
                image.rgb.data() + static_cast<std::size_t>(row) * row_bytes, row_bytes);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->WriteToMemoryOn();  // then written by write_file_atomic: one error path for all files
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (!png || png->GetNumberOfValues() == 0) throw std::runtime_error("sph::io: VTK failed to encode '" + path.string() + "'");
  write_file_atomic(path, std::string_view(reinterpret_cast<const char*>(png->GetPointer(0)),
                                           static_cast<std::size_t>(png->GetNumberOfValues())));
}

RgbImage read_png(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error("sph::io: no picture '" + path.string() + "'");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3] = {0, 0, 0};
  data->GetDimensions(dims);
  const int components = data->GetNumberOfScalarComponents();
  if (dims[0] < 1 || dims[1] < 1 || components < 3 || data->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw std::runtime_error("sph::io: '" + path.string() + "' is not an 8-bit RGB(A) PNG");
  RgbImage image{dims[0], dims[1], std::vector<std::uint8_t>(3 * static_cast<std::size_t>(dims[0]) * dims[1])};
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int row = 0; row < image.height; ++row)  // VTK's rows run bottom-up
    for (int col = 0; col < image.width; ++col) {
      const std::uint8_t* px = src + (static_cast<std::size_t>(image.height - 1 - row) * image.width + col) * components;
      image.set(col, row, {px[0], px[1], px[2]});
    }
  return image;
}

}  // namespace sph::io
