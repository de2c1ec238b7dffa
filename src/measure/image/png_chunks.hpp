// The chunk structure of a PNG file, checked before the decoder sees it: libpng skips a chunk
// it does not keep by reading its declared length, so a damaged length field in a file of a
// few hundred bytes makes it read on for gigabytes (tens of seconds) before it fails.
#pragma once

#include <string>
#include <string_view>

namespace repose {

// Empty when `bytes` is not a PNG (no PNG signature) or when every chunk from the signature to
// IEND lies inside the file; otherwise what is wrong, naming the chunk and its byte offset.
std::string png_chunk_problem(std::string_view bytes);

}  // namespace repose
