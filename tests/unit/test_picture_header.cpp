// The size a picture file declares, read from its header before decoding: it must agree with
// what OpenCV's encoders write for each format, and a header that is cut short, of another
// format, or that declares more than kMaxPicturePixels must be refused before any decoding.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "measure/image/picture_header.hpp"

namespace repose {
namespace {

std::string encoded(const std::string& extension, int width, int height, int type = CV_8UC3) {
  cv::Mat m(height, width, type, cv::Scalar::all(90));
  std::vector<uchar> bytes;
  EXPECT_TRUE(cv::imencode(extension, m, bytes));
  return {bytes.begin(), bytes.end()};
}

TEST(PictureHeader, ReadsTheSizeEachEncoderWrites) {
  for (const auto& [extension, format] : std::vector<std::pair<std::string, std::string>>{
           {".png", "PNG"}, {".jpg", "JPEG"}, {".tif", "TIFF"}, {".bmp", "BMP"}}) {
    for (const int type : {CV_8UC1, CV_8UC3}) {
      const PictureHeader h = read_picture_header(encoded(extension, 317, 45, type));
      EXPECT_EQ(h.format, format);
      EXPECT_EQ(h.width, 317u) << format;
      EXPECT_EQ(h.height, 45u) << format;
      EXPECT_EQ(h.problem, "") << format;
      EXPECT_EQ(picture_problem(encoded(extension, 317, 45, type)), "") << format;
    }
  }
}

TEST(PictureHeader, JpegMarkersAreWalkedPastJunkAsLibjpegDoes) {
  std::string jpeg = encoded(".jpg", 64, 48);
  // Junk bytes and a stuffed 0xFF 0x00 between the first segment (APP0) and the next marker.
  const std::size_t after_app0 = 4 + ((unsigned char)jpeg[4] << 8 | (unsigned char)jpeg[5]);
  jpeg.insert(after_app0, std::string("\x12\x34\xFF\x00\x56", 5));
  const PictureHeader h = read_picture_header(jpeg);
  EXPECT_EQ(h.problem, "");
  EXPECT_EQ(h.width, 64u);
  EXPECT_EQ(h.height, 48u);
}

TEST(PictureHeader, HeadersCutShortOrOfAnotherFormatAreRefused) {
  EXPECT_EQ(picture_problem("GIF89a\x10\x00\x10\x00"), "not a PNG, JPEG, TIFF or BMP picture");
  EXPECT_EQ(picture_problem(""), "not a PNG, JPEG, TIFF or BMP picture");
  for (const std::string extension : {".png", ".jpg", ".tif", ".bmp"}) {
    const std::string whole = encoded(extension, 40, 30);
    const std::string problem = picture_problem(whole.substr(0, 12));
    EXPECT_NE(problem.find("cut short"), std::string::npos) << extension << ": " << problem;
  }
  // A BigTIFF's signature, and a JPEG whose data begins before any frame header.
  EXPECT_NE(picture_problem(std::string("II+\0\x08\0\0\0", 8)).find("BigTIFF"), std::string::npos);
  EXPECT_NE(picture_problem(std::string("\xFF\xD8\xFF\xDA\x00\x02", 6)).find("frame header"),
            std::string::npos);
}

// A JPEG's frame header rewritten to declare another size: nothing else of the file changes.
std::string jpeg_declaring(unsigned width, unsigned height) {
  std::string jpeg = encoded(".jpg", 16, 16);
  const std::size_t sof = jpeg.find("\xFF\xC0");
  EXPECT_NE(sof, std::string::npos);
  jpeg[sof + 5] = static_cast<char>(height >> 8);
  jpeg[sof + 6] = static_cast<char>(height & 255);
  jpeg[sof + 7] = static_cast<char>(width >> 8);
  jpeg[sof + 8] = static_cast<char>(width & 255);
  return jpeg;
}

TEST(PictureHeader, PicturesDeclaringMoreThanTheLimitAreRefused) {
  EXPECT_EQ(kMaxPicturePixels, 100'000'000u);
  EXPECT_EQ(picture_problem(jpeg_declaring(10000, 10000)), "");  // exactly the limit
  const std::string over = picture_problem(jpeg_declaring(10000, 10001));
  EXPECT_NE(over.find("JPEG declares a picture of 10000 x 10001 px (100.0 MP), more than the 100 "
                      "MP a measurement takes"),
            std::string::npos)
      << over;
  EXPECT_NE(picture_problem(jpeg_declaring(0, 20)).find("damaged"), std::string::npos);
}

}  // namespace
}  // namespace repose
