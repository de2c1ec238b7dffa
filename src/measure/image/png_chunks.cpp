// Walking a PNG's chunks (see png_chunks.hpp): signature, then length, type, data and CRC per
// chunk (PNG specification, section 5), up to IEND.
#include "measure/image/png_chunks.hpp"

#include <cstddef>
#include <cstdint>

namespace repose {
namespace {

constexpr std::string_view kSignature("\x89PNG\r\n\x1a\n", 8);
constexpr std::size_t kChunkOverhead = 12;  // length, type, CRC: 4 bytes each

std::uint32_t read_u32_be(std::string_view b, std::size_t at) {
  const auto byte = [&](std::size_t k) { return std::uint32_t(static_cast<unsigned char>(b[k])); };
  return byte(at) << 24 | byte(at + 1) << 16 | byte(at + 2) << 8 | byte(at + 3);
}

// The chunk type for a message: four letters, or their hex codes when they are not letters.
std::string type_name(std::string_view type) {
  std::string name;
  for (char ch : type) {
    if ((ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z')) {
      name += ch;
    } else {
      static const char* hex = "0123456789abcdef";
      const auto u = static_cast<unsigned char>(ch);
      name += std::string("\\x") + hex[u >> 4] + hex[u & 15];
    }
  }
  return name;
}

}  // namespace

std::string png_chunk_problem(std::string_view bytes) {
  if (bytes.substr(0, kSignature.size()) != kSignature) return {};
  std::size_t at = kSignature.size();
  for (;;) {
    if (bytes.size() - at < kChunkOverhead)
      return "PNG cut short: no IEND chunk, the file ends at byte " + std::to_string(bytes.size());
    const std::uint64_t length = read_u32_be(bytes, at);
    const std::string_view type = bytes.substr(at + 4, 4);
    // The specification caps a chunk at 2^31 - 1 bytes; the file must hold it and its CRC.
    if (length > 0x7fffffffu || length > bytes.size() - at - kChunkOverhead)
      return "PNG chunk '" + type_name(type) + "' at byte " + std::to_string(at) + " declares " +
             std::to_string(length) + " bytes, past the end of the file (" +
             std::to_string(bytes.size()) + " bytes): the file is damaged or cut short";
    if (type == "IEND") return {};
    at += kChunkOverhead + length;
  }
}

}  // namespace repose
