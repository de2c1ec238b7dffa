// Writes a whole file or nothing: the text goes to a temporary file beside the target, of a
// random name created exclusively (never one another process made or linked beforehand),
// which is then renamed over it, so a crash never leaves a half-written result. The file
// gets mode 0666 less the umask, as any file the program creates.
#pragma once

#include <string>

namespace repose {

// Throws std::runtime_error naming the path if the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& contents);

}  // namespace repose
