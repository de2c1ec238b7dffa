// Image files in and out through OpenCV's imgcodecs, with errors that name the file.
#include "measure/image/raster_image.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "dem/errors.hpp"
#include "measure/image/mat_view.hpp"
#include "measure/image/picture_header.hpp"

namespace repose {

cv::Mat to_mat(const RasterImage& image) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3) ||
      image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
    throw InputError(
        "image: expected width, height > 0, 1 or 3 channels and width*height*channels "
        "pixels");
  cv::Mat m(image.height, image.width, image.channels == 1 ? CV_8UC1 : CV_8UC3,
            const_cast<std::uint8_t*>(image.pixels.data()));
  return m.clone();
}

RasterImage from_mat(const cv::Mat& mat) {
  cv::Mat m = mat.isContinuous() ? mat : mat.clone();
  RasterImage r;
  r.width = m.cols;
  r.height = m.rows;
  r.channels = m.channels();
  r.pixels.assign(m.data, m.data + m.total() * m.elemSize());
  return r;
}

cv::Mat to_gray(const RasterImage& image) {
  cv::Mat m = to_mat(image);
  if (m.channels() == 1) return m;
  cv::Mat g;
  cv::cvtColor(m, g, cv::COLOR_BGR2GRAY);
  return g;
}

RasterImage read_image_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError("image file '" + path + "': no such file");
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw InputError("image file '" + path + "': cannot be read");
  if (bytes.empty()) throw InputError("image file '" + path + "': the file is empty");
  const std::string_view view(bytes.data(), bytes.size());
  if (const std::string problem = picture_problem(view); !problem.empty())
    throw InputError("image file '" + path + "': " + problem);
  cv::Mat m;
  try {
    // Decoding from memory avoids imread's silent failure modes (it returns an empty Mat
    // both for a missing file and for garbage) and lets the message say which it was.
    m = cv::imdecode(
        cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<char*>(bytes.data())),
        cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    m.release();
  }
  if (m.empty())
    throw InputError("image file '" + path + "': its " + read_picture_header(view).format +
                     " data does not decode (the file is damaged)");
  if (m.depth() != CV_8U) m.convertTo(m, CV_8U);
  return from_mat(m);
}

std::string encode_png(const RasterImage& image) {
  std::vector<uchar> buf;
  cv::imencode(".png", to_mat(image), buf);
  return std::string(buf.begin(), buf.end());
}

}  // namespace repose
