// Writing a file so that a failure never leaves it half-written: write PATH.tmp-PID, flush it
// to disk, then rename it over PATH (atomic on POSIX file systems).
#pragma once
#include <string>

namespace rs {

// Throws InputError naming `path` if the file cannot be written; the old file stays as it was.
void write_file_atomic(const std::string& path, const std::string& bytes);

std::string read_text_file(const std::string& path);  // throws InputError if unreadable

}  // namespace rs
