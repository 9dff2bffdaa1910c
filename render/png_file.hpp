// render/png_file.hpp: 8-bit RGB images to PNG with libpng, atomically.
//
// libpng directly rather than vtkPNGWriter: it writes from the caller's
// buffer with no vtkImageData copy, and the zlib level and row filter are
// chosen for speed (a frame is mostly flat colour: level 1 with the "sub"
// filter is several times faster than the defaults and about as small).
// The file is written to PATH.tmp and renamed, so a reader never sees half
// a PNG.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace bubblebed::render {

// rgb: 3 * width * height bytes, top row first. zlib_level 0..9.
// Throws std::runtime_error when the file cannot be written.
void write_png(const std::string& path, const std::vector<std::uint8_t>& rgb, int width,
               int height, int zlib_level = 1);

// Reads an 8-bit RGB or RGBA PNG (alpha dropped), top row first.
std::vector<std::uint8_t> read_png(const std::string& path, int& width, int& height);

}  // namespace bubblebed::render
