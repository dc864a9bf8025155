#include "sph/io/text.hpp"

#include <vtkFreeTypeTools.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace sph::io {

namespace {

// The glyphs' coverage (alpha, 0..255) as VTK renders it: rows bottom-up, the text in the
// bottom-left width x height corner of an image that may be padded beyond it.
struct Coverage {
  vtkNew<vtkImageData> image;
  int width = 0, height = 0;
};

void render(std::string_view text, int pixels, Coverage& out) {
  vtkNew<vtkTextProperty> font;
  font->SetFontFamilyToArial();
  font->SetFontSize(pixels);  // points at 72 dpi: pixels
  font->SetColor(0, 0, 0);
  int dims[2] = {0, 0};
  if (!vtkFreeTypeTools::GetInstance()->RenderString(font, vtkStdString(std::string(text)), 72, out.image, dims))
    throw std::runtime_error("sph::io: FreeType could not draw the text '" + std::string(text) + "'");
  out.width = dims[0];
  out.height = dims[1];
}

}  // namespace

TextSize text_size(std::string_view text, int pixels) {
  if (text.empty()) return {};
  Coverage c;
  render(text, pixels, c);
  return {c.width, c.height};
}

void draw_text(RgbImage& image, int column, int row, std::string_view text, int pixels, Rgb colour) {
  if (text.empty()) return;
  Coverage c;
  render(text, pixels, c);
  int dims[3];
  c.image->GetDimensions(dims);
  const auto* rgba = static_cast<const unsigned char*>(c.image->GetScalarPointer());
  for (int r = 0; r < c.height; ++r) {
    const int target_row = row + r;
    if (target_row < 0 || target_row >= image.height) continue;
    const unsigned char* line = rgba + 4 * static_cast<std::size_t>(c.height - 1 - r) * dims[0];
    for (int col = 0; col < c.width; ++col) {
      const int target_col = column + col;
      if (target_col < 0 || target_col >= image.width) continue;
      const double a = line[4 * col + 3] / 255.0;
      if (a == 0.0) continue;
      Rgb under = image.at(target_col, target_row);
      for (int j = 0; j < 3; ++j) under[j] = static_cast<std::uint8_t>(std::lround((1 - a) * under[j] + a * colour[j]));
      image.set(target_col, target_row, under);
    }
  }
}

}  // namespace sph::io
