#pragma once
// Text on our pictures (titles, colour-bar ticks), drawn with VTK's FreeType renderer and the
// Arial font VTK embeds: no OpenGL and no system font, so it works on headless machines.

#include <string_view>

#include "sph/io/particle_image.hpp"

namespace sph::io {

struct TextSize {
  int width = 0, height = 0;  // [pixels]
};

// The box `text` fills at a font of `pixels` height (0 x 0 for empty text).
TextSize text_size(std::string_view text, int pixels);

// Draws `text` with its box's top-left corner at (column, row), blending the glyphs' coverage
// over what is there; the parts outside the image are clipped.
void draw_text(RgbImage& image, int column, int row, std::string_view text, int pixels, Rgb colour = {0, 0, 0});

}  // namespace sph::io
