// Writing outputs so that a crash, a full disk or Ctrl-C never leaves a half-written file:
// write beside the target under a temporary name, flush, then rename over the target.
#pragma once

#include <functional>
#include <string>

namespace foldkit {

// Writes `content` to `path` atomically. Throws OutputError naming the path on failure; the
// previous file at `path`, if any, is left untouched.
void write_file_atomic(const std::string& path, const std::string& content);

// For writers that need a file name (Cairo surfaces, libraries): `produce` writes the output to
// the temporary path it is given; on success the temporary file is renamed to `path`, on an
// exception it is removed and the exception propagates.
void produce_file_atomic(const std::string& path, const std::function<void(const std::string& temp_path)>& produce);

// Reads a whole file. Throws InputError ("cannot open", "is a directory", "larger than
// max_bytes") naming the path.
std::string read_file(const std::string& path, std::size_t max_bytes = std::size_t(1) << 30);

}  // namespace foldkit
