// STL reading: file bytes, binary/ASCII detection, the binary record decoder and the ASCII
// parser, with error messages naming the file. The contract is in stl_reader.hpp.
#include "dem/walls/stl_reader.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string_view>
#include <system_error>

#include "dem/errors.hpp"

namespace repose {
namespace {

using TriangleList = std::vector<std::array<Vec3, 3>>;

constexpr std::size_t kBinaryHeaderBytes = 84;    // 80-byte header + uint32 triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;  // normal, 3 vertices (12 float32), uint16

[[noreturn]] void throw_stl_error(const std::string& path, const std::string& what) {
  throw InputError("STL file '" + path + "': " + what);
}

std::string read_whole_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw_stl_error(path, "is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_stl_error(path, "cannot open file for reading");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw_stl_error(path, "cannot determine file size");
  in.seekg(0, std::ios::beg);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), size);
  if (in.gcount() != size) throw_stl_error(path, "read error");
  return bytes;
}

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    const auto lower = [](char ch) { return (ch >= 'A' && ch <= 'Z') ? char(ch - 'A' + 'a') : ch; };
    return lower(x) == lower(y);
  });
}

bool is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v';
}

bool starts_with_solid_keyword(const std::string& bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && is_space(bytes[i])) ++i;
  return bytes.size() - i >= 5 &&
         equals_ignoring_case(std::string_view(bytes).substr(i, 5), "solid");
}

// Text STL never holds control characters other than whitespace; a binary STL almost always
// holds zero bytes. Used to give a "binary, wrong size" message instead of a confusing ASCII
// parse error for a binary file whose header happens to begin with "solid".
bool contains_binary_bytes(const std::string& bytes) {
  return std::any_of(bytes.begin(), bytes.end(), [](char ch) {
    const auto byte = static_cast<unsigned char>(ch);
    return (byte < 0x20 && !is_space(ch)) || byte == 0x7f;
  });
}

std::uint32_t read_u32_le(const unsigned char* p) {
  return std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
         (std::uint32_t(p[3]) << 24);
}

// Assembled byte by byte so the reader does not depend on the host's endianness.
float read_f32_le(const unsigned char* p) {
  return std::bit_cast<float>(read_u32_le(p));
}

std::uint64_t declared_binary_size(const std::string& bytes) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  return kBinaryHeaderBytes + std::uint64_t(kBinaryTriangleBytes) * read_u32_le(data + 80);
}

TriangleList parse_binary_stl(const std::string& bytes, const std::string& path, double scale) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const std::uint32_t count = read_u32_le(data + 80);
  TriangleList triangles(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    // Skip the stored normal (first 12 bytes): it is often wrong or zero, and the geometry
    // is defined by the vertices alone.
    const unsigned char* record = data + kBinaryHeaderBytes + std::size_t(t) * kBinaryTriangleBytes;
    for (int v = 0; v < 3; ++v) {
      const unsigned char* xyz = record + 12 + 12 * v;
      const Vec3 vertex{double(read_f32_le(xyz)) * scale, double(read_f32_le(xyz + 4)) * scale,
                        double(read_f32_le(xyz + 8)) * scale};
      if (!is_finite(vertex)) {
        throw_stl_error(path, "non-finite vertex coordinate in triangle " + std::to_string(t + 1));
      }
      triangles[t][v] = vertex;
    }
  }
  return triangles;
}

// Recursive-descent reader for "solid name / facet normal nx ny nz / outer loop /
// vertex x y z (x3) / endloop / endfacet / ... / endsolid name". Keywords are matched without
// regard to case because some exporters write them in capitals; several solids may follow
// one another in one file.
class AsciiStlParser {
 public:
  AsciiStlParser(const std::string& text, const std::string& path, double scale)
      : text_(text), path_(path), scale_(scale) {}

  TriangleList parse() {
    TriangleList triangles;
    expect("solid");
    skip_rest_of_line();  // the solid's name, which may contain spaces
    for (;;) {
      const Token token = next();
      if (equals_ignoring_case(token.text, "facet")) {
        triangles.push_back(parse_facet_body());
      } else if (equals_ignoring_case(token.text, "endsolid")) {
        skip_rest_of_line();
        const Token after = next();
        if (after.text.empty()) break;
        if (!equals_ignoring_case(after.text, "solid")) {
          fail(after, "expected 'solid' or end of file after 'endsolid'");
        }
        skip_rest_of_line();
      } else {
        fail(token, "expected 'facet' or 'endsolid'");
      }
    }
    return triangles;
  }

 private:
  struct Token {
    std::string_view text;  // empty at end of file
    int line = 0;
  };

  std::array<Vec3, 3> parse_facet_body() {
    expect("normal");
    for (int i = 0; i < 3; ++i) read_number(/*must_be_finite=*/false);  // stored normal: ignored
    expect("outer");
    expect("loop");
    std::array<Vec3, 3> triangle;
    for (Vec3& vertex : triangle) {
      const Token keyword = expect("vertex");
      vertex.x = read_number(true) * scale_;
      vertex.y = read_number(true) * scale_;
      vertex.z = read_number(true) * scale_;
      // The scaled value can overflow even when the text was finite.
      if (!is_finite(vertex)) fail(keyword, "non-finite vertex coordinate");
    }
    expect("endloop");
    expect("endfacet");
    return triangle;
  }

  Token next() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return {std::string_view(text_).substr(start, pos_ - start), line_};
  }

  void skip_rest_of_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

  Token expect(std::string_view keyword) {
    const Token token = next();
    if (!equals_ignoring_case(token.text, keyword)) {
      fail(token, "expected '" + std::string(keyword) + "'");
    }
    return token;
  }

  double read_number(bool must_be_finite) {
    const Token token = next();
    std::string_view digits = token.text;
    // from_chars rejects a leading '+', which some exporters write.
    if (digits.size() > 1 && digits[0] == '+' && digits[1] != '-') digits.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || end != digits.data() + digits.size() ||
        (ec != std::errc() && ec != std::errc::result_out_of_range)) {
      fail(token, "expected a number");
    }
    if (must_be_finite && (ec == std::errc::result_out_of_range || !std::isfinite(value))) {
      fail(token, "non-finite vertex coordinate");
    }
    return value;
  }

  [[noreturn]] void fail(const Token& token, const std::string& what) const {
    const std::string found =
        token.text.empty() ? "end of file" : "'" + std::string(token.text.substr(0, 40)) + "'";
    throw_stl_error(path_, "malformed ASCII STL at line " + std::to_string(token.line) + ": " +
                               what + ", found " + found);
  }

  const std::string& text_;
  const std::string& path_;
  double scale_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

std::vector<std::array<Vec3, 3>> read_stl_triangles(const std::string& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw_stl_error(path, "scale must be positive and finite, got " + std::to_string(scale));
  }
  const std::string bytes = read_whole_file(path);
  if (bytes.empty()) throw_stl_error(path, "file is empty");

  // The size test comes first because binary headers are free text and many exporters start
  // them with "solid" too; a text file matching the size exactly by chance is not plausible.
  TriangleList triangles;
  const bool binary_size_matches =
      bytes.size() >= kBinaryHeaderBytes && declared_binary_size(bytes) == bytes.size();
  if (binary_size_matches) {
    triangles = parse_binary_stl(bytes, path, scale);
  } else if (starts_with_solid_keyword(bytes) && !contains_binary_bytes(bytes)) {
    triangles = AsciiStlParser(bytes, path, scale).parse();
  } else if (bytes.size() < kBinaryHeaderBytes) {
    throw_stl_error(path,
                    "not an STL file: no 'solid' keyword for ASCII, and truncated as "
                    "binary STL (" +
                        std::to_string(bytes.size()) + " bytes, the binary header alone is " +
                        std::to_string(kBinaryHeaderBytes) + ")");
  } else {
    // Either a damaged binary file or not an STL file at all; the size arithmetic says which
    // is likelier to the reader.
    const std::uint64_t expected = declared_binary_size(bytes);
    throw_stl_error(path,
                    std::string(expected > bytes.size() ? "truncated" : "oversized") +
                        " binary STL (or not an STL file): header declares " +
                        std::to_string((expected - kBinaryHeaderBytes) / kBinaryTriangleBytes) +
                        " triangles, which needs " + std::to_string(expected) +
                        " bytes, but the file has " + std::to_string(bytes.size()));
  }
  if (triangles.empty()) throw_stl_error(path, "contains no triangles");
  return triangles;
}

}  // namespace repose
