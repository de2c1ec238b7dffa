// Bad input to the image pipeline is refused with a message naming the file or option and
// the allowed range: unreadable, empty and non-image files, pictures without a pile or with
// a pile cut off by the frame, and senseless scales.
#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "measure/image/photo_set.hpp"
#include "support/expect_error.hpp"
#include "support/synthetic_photo.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

std::string temp_file(const std::string& name, const std::string& contents) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("repose-image-" + std::to_string(getpid()) + "-" + name);
  std::ofstream(p, std::ios::binary) << contents;
  return p.string();
}

RasterImage uniform(int w, int h, std::uint8_t grey) {
  RasterImage r;
  r.width = w;
  r.height = h;
  r.pixels.assign(static_cast<std::size_t>(w) * h, grey);
  return r;
}

TEST(ImageErrors, FilesThatAreNoPicturesAreRefused) {
  expect_input_error([] { read_image_file("/nonexistent/pile.png"); },
                     {"/nonexistent/pile.png", "no such file"});
  const std::string empty = temp_file("empty.png", "");
  expect_input_error([&] { read_image_file(empty); }, {empty, "empty"});
  const std::string text = temp_file("text.jpg", "not a picture at all\n");
  expect_input_error([&] { read_image_file(text); }, {text, "not a PNG, JPEG, TIFF or BMP picture"});
  std::filesystem::remove(empty);
  std::filesystem::remove(text);
}

TEST(ImageErrors, PicturesWithoutAWholePileAreRefused) {
  PileImageOptions o;
  o.mm_per_px = 0.5;
  expect_input_error([&] { measure_pile_image(uniform(300, 200, 180), o, "blank.png"); },
                     {"blank.png", "no pile found"});
  // A pile wider than the picture: its toes are cut off by the frame.
  testing::SyntheticPile s;
  s.width = 500;
  expect_input_error([&] { measure_pile_image(testing::synthetic_photo(s), o, "cut.png"); },
                     {"cut.png", "touches the picture's"});
  expect_input_error([&] { measure_pile_image(uniform(8, 8, 0), o, "tiny.png"); },
                     {"tiny.png", "too small"});
}

TEST(ImageErrors, SenselessScalesAreRefused) {
  const RasterImage img = testing::synthetic_photo(testing::SyntheticPile{});
  PileImageOptions o;
  for (double bad : {0.0, -1.0, 1e-5, 51.0})
    expect_input_error(
        [&] {
          o.mm_per_px = bad;
          measure_pile_image(img, o, "pile.png");
        },
        {"pile.png", "allowed range [0.001, 50] mm/px"});
  o.mm_per_px = 0.5;
  o.threshold = 256;
  expect_input_error([&] { measure_pile_image(img, o, "pile.png"); }, {"threshold", "[0, 255]"});
}

}  // namespace
}  // namespace repose
