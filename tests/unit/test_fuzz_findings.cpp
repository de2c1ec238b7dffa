// Every input the fuzz targets (fuzz/) found to crash, hang or misbehave, fed exactly as found
// (tests/unit/fuzz_findings/) to the reader it broke: each must now be refused cleanly with an
// InputError naming the file and what is wrong.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

#include "measure/image/png_chunks.hpp"
#include "measure/image/raster_image.hpp"
#include "support/expect_error.hpp"

namespace repose {
namespace {

using testing::expect_input_error;

std::string finding(const std::string& name) {
  return std::string(REPOSE_FUZZ_FINDINGS_DIR) + "/" + name;
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// fuzz_photo: a 40 x 25 PNG whose second tEXt chunk declares 1.8 GB. libpng skipped it by
// reading on for its whole length, tens of seconds, before OpenCV gave up on the file.
TEST(FuzzFindings, PngChunkRunningPastTheEndIsRefusedBeforeDecoding) {
  const std::string f = finding("photo-png-chunk-past-end.png");
  const std::string problem = png_chunk_problem(bytes_of(f));
  EXPECT_NE(problem.find("PNG chunk"), std::string::npos) << problem;
  EXPECT_NE(problem.find("past the end of the file (229 bytes)"), std::string::npos) << problem;
  expect_input_error([&] { read_image_file(f); }, {f, "PNG chunk", "damaged or cut short"});
}

// fuzz_photo: an 861-byte JPEG whose frame header declares 51200 x 17920 px. libjpeg filled
// the missing data with grey, so OpenCV asked for 2.75 GB before the measurement began.
TEST(FuzzFindings, JpegDeclaringAHugePictureIsRefusedBeforeDecoding) {
  const std::string f = finding("photo-jpeg-declares-917-mp.jpg");
  expect_input_error(
      [&] { read_image_file(f); },
      {f, "JPEG declares a picture of 51200 x 17920 px (917.5 MP)", "scale it down"});
}

TEST(FuzzFindings, PngChunkCheckPassesWholeFilesAndIgnoresOtherFormats) {
  const std::string png = std::string(REPOSE_SOURCE_DIR) + "/docs/image/silhouette-+x.png";
  EXPECT_EQ(png_chunk_problem(bytes_of(png)), "");
  EXPECT_EQ(
      png_chunk_problem(bytes_of(std::string(REPOSE_SOURCE_DIR) + "/docs/image/lab-pile.jpg")), "");
  // The same file cut inside its last chunk, and cut right after the signature.
  const std::string whole = bytes_of(png);
  EXPECT_NE(png_chunk_problem(whole.substr(0, whole.size() - 6)).find("IEND"), std::string::npos);
  EXPECT_NE(png_chunk_problem(whole.substr(0, 8)).find("cut short"), std::string::npos);
}

}  // namespace
}  // namespace repose
