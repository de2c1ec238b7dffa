// Fuzz target: a lab photo through measure_photo_files, the path of `repose photo` (decode
// with OpenCV, grey, base line, binarize, blob, upper outline, bell fit, flank angles), then
// the overlay it draws. The scale is fixed at 0.5 mm/px and every other option is the
// command's default. InputError is the expected answer to bad input.
#include <cstddef>
#include <cstdint>

#include "dem/errors.hpp"
#include "measure/image/overlay.hpp"
#include "measure/image/photo_set.hpp"
#include "memory_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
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
