// A picture as plain data (what the pipeline takes in and gives out, and what a Python
// binding can fill from a numpy array), with reading from and writing to image files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace repose {

// Row-major 8-bit pixels; channels is 1 (grey) or 3 (blue, green, red, OpenCV's order).
struct RasterImage {
  int width = 0, height = 0, channels = 1;
  std::vector<std::uint8_t> pixels;  // width * height * channels
};

// Reads a PNG, JPEG, TIFF or BMP (through OpenCV's imgcodecs) as grey or colour. Throws
// InputError naming the file if it cannot be read, is empty, is another format, declares a
// picture larger than kMaxPicturePixels (picture_header.hpp) or does not decode.
RasterImage read_image_file(const std::string& path);

// The picture encoded as PNG bytes (for write_file_atomically).
std::string encode_png(const RasterImage& image);

}  // namespace repose
