// Reading a picture's declared size (see picture_header.hpp) from the header of each format:
// PNG's IHDR chunk, JPEG's frame header (SOFn), found by walking the markers as libjpeg does,
// the first image file directory of a TIFF, and a BMP's DIB header.
#include "measure/image/picture_header.hpp"

#include <cstdio>
#include <cstdlib>

#include "measure/image/png_chunks.hpp"

namespace repose {
namespace {

unsigned byte_at(std::string_view b, std::size_t at) {
  return static_cast<unsigned char>(b[at]);
}

std::uint32_t read_be(std::string_view b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int k = 0; k < n; ++k) v = v << 8 | byte_at(b, at + k);
  return v;
}

std::uint32_t read_le(std::string_view b, std::size_t at, int n) {
  std::uint32_t v = 0;
  for (int k = n - 1; k >= 0; --k) v = v << 8 | byte_at(b, at + k);
  return v;
}

PictureHeader cut_short(PictureHeader h, const std::string& where) {
  h.problem = h.format + " cut short in its " + where;
  return h;
}

PictureHeader png_header(std::string_view b) {
  PictureHeader h{"PNG", 0, 0, ""};
  if (b.size() < 24) return cut_short(h, "header (IHDR)");
  if (b.substr(12, 4) != "IHDR") {
    h.problem = "PNG whose first chunk is not its header (IHDR)";
    return h;
  }
  h.width = read_be(b, 16, 4);
  h.height = read_be(b, 20, 4);
  return h;
}

bool is_frame_header(unsigned marker) {
  // SOF0..SOF15 without DHT (C4), JPG (C8) and DAC (CC), which share the range.
  return marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
}

PictureHeader jpeg_header(std::string_view b) {
  PictureHeader h{"JPEG", 0, 0, ""};
  std::size_t at = 2;  // after SOI
  for (;;) {
    // The next marker: libjpeg skips any bytes before an 0xFF, the 0xFF fill bytes, and a
    // stuffed 0xFF 0x00.
    while (at < b.size() && byte_at(b, at) != 0xFF) ++at;
    while (at < b.size() && byte_at(b, at) == 0xFF) ++at;
    if (at >= b.size()) return cut_short(h, "markers, before its frame header (SOF)");
    const unsigned marker = byte_at(b, at++);
    if (marker == 0x00 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) continue;
    if (marker == 0xD8 || marker == 0xD9 || marker == 0xDA) {
      h.problem = "JPEG without a frame header (SOF) before its data";
      return h;
    }
    if (b.size() - at < 2) return cut_short(h, "markers, before its frame header (SOF)");
    const std::uint32_t length = read_be(b, at, 2);
    if (is_frame_header(marker)) {
      if (length < 8 || b.size() - at < 7) return cut_short(h, "frame header (SOF)");
      h.height = read_be(b, at + 3, 2);
      h.width = read_be(b, at + 5, 2);
      if (h.height == 0) h.problem = "JPEG whose height is set by a later DNL marker, not read";
      return h;
    }
    if (length < 2) {
      h.problem = "JPEG marker segment at byte " + std::to_string(at - 2) +
                  " shorter than its length field";
      return h;
    }
    at += length;
  }
}

PictureHeader tiff_header(std::string_view b) {
  PictureHeader h{"TIFF", 0, 0, ""};
  const bool little = b[0] == 'I';
  const auto read = [&](std::size_t at, int n) {
    return little ? read_le(b, at, n) : read_be(b, at, n);
  };
  if (read(2, 2) == 43) {
    // A BigTIFF holds more than 4 GB, far beyond kMaxPicturePixels in any classic TIFF.
    h.problem = "BigTIFF, not read: save the picture as a plain TIFF";
    return h;
  }
  if (b.size() < 8) return cut_short(h, "header");
  const std::uint64_t ifd = read(4, 4);
  if (ifd > b.size() || b.size() - ifd < 2) return cut_short(h, "first image directory");
  const std::uint64_t entries = read(ifd, 2);
  if ((b.size() - ifd - 2) / 12 < entries) return cut_short(h, "first image directory");
  for (std::uint64_t k = 0; k < entries; ++k) {
    const std::size_t e = ifd + 2 + 12 * k;
    const std::uint32_t tag = read(e, 2), type = read(e + 2, 2);
    if (tag != 256 && tag != 257) continue;  // ImageWidth, ImageLength
    std::uint64_t value = 0;
    if (type == 3)
      value = read(e + 8, 2);  // SHORT
    else if (type == 4)
      value = read(e + 8, 4);  // LONG
    else {
      h.problem = "TIFF whose image " + std::string(tag == 256 ? "width" : "length") +
                  " is neither a SHORT nor a LONG";
      return h;
    }
    (tag == 256 ? h.width : h.height) = value;
  }
  if (h.width == 0 || h.height == 0)
    h.problem = "TIFF whose first image directory gives no image width or length";
  return h;
}

PictureHeader bmp_header(std::string_view b) {
  PictureHeader h{"BMP", 0, 0, ""};
  if (b.size() < 18) return cut_short(h, "header");
  const std::uint32_t dib = read_le(b, 14, 4);
  if (dib == 12) {  // BITMAPCOREHEADER: 16-bit sizes
    if (b.size() < 22) return cut_short(h, "header");
    h.width = read_le(b, 18, 2);
    h.height = read_le(b, 20, 2);
    return h;
  }
  if (b.size() < 26) return cut_short(h, "header");
  // Signed: a negative height is a picture stored top row first.
  h.width = std::abs(static_cast<std::int64_t>(static_cast<std::int32_t>(read_le(b, 18, 4))));
  h.height = std::abs(static_cast<std::int64_t>(static_cast<std::int32_t>(read_le(b, 22, 4))));
  return h;
}

}  // namespace

PictureHeader read_picture_header(std::string_view b) {
  if (b.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8)) return png_header(b);
  if (b.substr(0, 3) == "\xFF\xD8\xFF") return jpeg_header(b);
  if (b.substr(0, 4) == std::string_view("II*\0", 4) ||
      b.substr(0, 4) == std::string_view("MM\0*", 4) ||
      b.substr(0, 4) == std::string_view("II+\0", 4) ||
      b.substr(0, 4) == std::string_view("MM\0+", 4))
    return tiff_header(b);
  if (b.substr(0, 2) == "BM") return bmp_header(b);
  return {"", 0, 0, "not a PNG, JPEG, TIFF or BMP picture"};
}

std::string picture_problem(std::string_view bytes) {
  const PictureHeader h = read_picture_header(bytes);
  if (!h.problem.empty()) return h.problem;
  if (h.width == 0 || h.height == 0 || h.pixels() > kMaxPicturePixels) {
    char size[160];
    std::snprintf(size, sizeof size, "%s declares a picture of %llu x %llu px (%.1f MP)",
                  h.format.c_str(), static_cast<unsigned long long>(h.width),
                  static_cast<unsigned long long>(h.height), h.pixels() / 1e6);
    if (h.pixels() == 0) return std::string(size) + ": the header is damaged";
    return std::string(size) + ", more than the " + std::to_string(kMaxPicturePixels / 1'000'000) +
           " MP a measurement takes: scale it down (a few megapixels measure the angle as well)";
  }
  return png_chunk_problem(bytes);
}

}  // namespace repose
