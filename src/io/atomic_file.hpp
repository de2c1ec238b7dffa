// Writes a whole file or nothing: the text goes to a temporary file beside the target,
// which is then renamed over it, so a crash never leaves a half-written result.
#pragma once

#include <string>

namespace repose {

// Throws std::runtime_error naming the path if the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace repose
