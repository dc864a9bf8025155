#pragma once
// Plane shapes that scenes are drawn with and diagnostics measure against.

namespace sph {

struct Point {
  double x, y;
};

struct Rectangle {
  double x0, y0, x1, y1;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

}  // namespace sph
