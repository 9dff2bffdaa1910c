// tests/render/render_test_support.hpp: output directories, pixels, walls.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace bubblebed::render::test {

// Every render test runs as if there were no X server.
inline const bool kNoDisplay = [] {
  unsetenv("DISPLAY");
  return true;
}();

// A fresh render_test_out/NAME under the working directory.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::absolute("render_test_out") / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

using Rgb = std::array<int, 3>;

// Pixel (col, row) of an RGB image, row 0 at the top.
inline Rgb pixel(const std::vector<std::uint8_t>& rgb, int width, int col, int row) {
  const std::size_t k = 3 * (static_cast<std::size_t>(row) * width + col);
  return {rgb[k], rgb[k + 1], rgb[k + 2]};
}

inline bool near(const Rgb& a, const Rgb& b, int tolerance) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(a[c] - b[c]) > tolerance) return false;
  return true;
}

inline bool is_dark(const Rgb& p) { return p[0] < 90 && p[1] < 90 && p[2] < 90; }

// The bed as found in the image, from its dark walls: the window x of the
// inner faces of the left and right walls, the window y of the floor's top
// face and of the walls' top ends (window y goes up from the bottom edge). Independent of the
// layout code: the test measures where the walls were drawn.
// The window y of the top end of the left wall gives the scale to 1 in
// 600: the bed width alone, about 117 px, would only give 1 in 230.
struct MeasuredBed {
  double left = 0, right = 0, floor = 0, top = 0;
  double pixels_per_metre(double height) const { return (top - floor) / height; }
};

// Scans image row `row` (top = 0) from column `start` for the walls, then
// the column halfway between them for the floor.
inline MeasuredBed measure_bed(const std::vector<std::uint8_t>& rgb, int width, int height,
                               int row, int start = 0) {
  MeasuredBed m;
  int c = start;
  while (c < width && !is_dark(pixel(rgb, width, c, row))) ++c;  // left wall
  while (c < width && is_dark(pixel(rgb, width, c, row))) ++c;
  m.left = c;
  while (c < width && !is_dark(pixel(rgb, width, c, row))) ++c;  // right wall
  m.right = c;
  const int col = static_cast<int>(0.5 * (m.left + m.right));
  int r = height - 1;
  while (r > 0 && !is_dark(pixel(rgb, width, col, r))) --r;  // floor, from below
  while (r > 0 && is_dark(pixel(rgb, width, col, r))) --r;
  m.floor = height - 1 - r;
  // Up the left wall from the floor to its end.
  const int wall = static_cast<int>(m.left) - 1;
  r = height - 1 - static_cast<int>(m.floor);
  while (r > 0 && is_dark(pixel(rgb, width, wall, r))) --r;
  m.top = height - 1 - r;
  return m;
}

}  // namespace bubblebed::render::test
