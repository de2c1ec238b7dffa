// Fuzz target: a lab photo through measure_photo_files, the path of `repose photo` (decode
// with OpenCV, grey, base line, binarize, blob, upper outline, bell fit, flank angles), then
// the overlay it draws. The scale is fixed at 0.5 mm/px and every other option is the
// command's default. InputError is the expected answer to bad input. A picture whose header
// declares more than 2 MP, and no more than the measurement takes, is left out: its decode and
// measurement take seconds under the sanitizers by its size alone (17 s at 100 MP), which
// -timeout would report as a hang. Larger ones go in: they are refused from their header.
#include <cstddef>
#include <cstdint>

#include "dem/errors.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/photo_set.hpp"
#include "measure/image/picture_header.hpp"
#include "memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr std::uint64_t kLargestDecoded = 2'000'000;
  const repose::PictureHeader header =
      repose::read_picture_header({reinterpret_cast<const char*>(data), size});
  if (header.problem.empty() && header.pixels() > kLargestDecoded &&
      header.pixels() <= repose::kMaxPicturePixels)
    return 0;
  static repose::fuzz::MemoryFile file;
  repose::PhotoScale scale;
  scale.mm_per_px = 0.5;
  try {
    const repose::PhotoSet set =
        repose::measure_photo_files({file.hold(data, size)}, scale, repose::PileImageOptions{});
    (void)repose::draw_overlay(set.images.front(), set.views.front());
  } catch (const repose::InputError&) {
  }
  return 0;
}
