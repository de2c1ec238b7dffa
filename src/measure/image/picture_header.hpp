// The format and the size a picture file declares in its header, read before any decoder sees
// the file: a JPEG or TIFF of a few hundred bytes can declare a picture of gigabytes, which the
// decoder allocates (and fills with grey where the data ran out) before it notices. A photo is
// refused here when it is not a PNG, JPEG, TIFF or BMP, when its header is cut short, or when
// it declares more pixels than a measurement takes.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace repose {

// The largest picture measured: 100 megapixels, above every camera a lab uses; its
// measurement needs about 1.5 GB and a few seconds.
constexpr std::uint64_t kMaxPicturePixels = 100'000'000;

struct PictureHeader {
  std::string format;                   // "PNG", "JPEG", "TIFF" or "BMP"; "" for another
  std::uint64_t width = 0, height = 0;  // as declared; 0 when the header does not read
  std::string problem;                  // why the header does not read; "" when it does
  std::uint64_t pixels() const { return width * height; }
};

PictureHeader read_picture_header(std::string_view bytes);

// Empty when the file is a PNG, JPEG, TIFF or BMP whose header reads, declares at most
// kMaxPicturePixels and (for a PNG) whose chunks lie inside the file; otherwise what is wrong.
std::string picture_problem(std::string_view bytes);

}  // namespace repose
