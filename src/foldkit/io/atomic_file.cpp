#include "foldkit/io/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "foldkit/error.hpp"

namespace foldkit {

namespace fs = std::filesystem;

namespace {
std::string temp_name_for(const std::string& path) {
  std::random_device rd;
  const fs::path p(path);
  // Keep the extension last so that libraries choosing a format by suffix still work. Appended
  // part by part: GCC 12 at -O3 warns falsely (-Wrestrict) on `"." + std::string`.
  std::string name = ".";
  name += p.stem().string();
  name += ".tmp";
  name += std::to_string(rd() % 1000000);
  name += p.extension().string();
  return (p.parent_path() / name).string();
}
}  // namespace

void produce_file_atomic(const std::string& path, const std::function<void(const std::string&)>& produce) {
  const fs::path target(path);
  if (fs::is_directory(target)) throw OutputError(path, "is a directory");
  // A device or pipe (/dev/null, /dev/full, a FIFO) is written in place: renaming a file over
  // it would replace the device itself, and a rename cannot make such a write atomic anyway.
  std::error_code st_ec;
  const fs::file_status st = fs::status(target, st_ec);
  if (!st_ec && fs::exists(st) && !fs::is_regular_file(st)) {
    produce(path);
    return;
  }
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir))
    throw OutputError(
        path, fs::exists(dir) ? dir.string() + " is not a folder" : "folder " + dir.string() + " does not exist");
  const std::string temp = temp_name_for(path);
  try {
    produce(temp);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(temp, target, ec);
  if (ec) {
    fs::remove(temp, ec);
    throw OutputError(path, "cannot replace file: " + ec.message());
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  produce_file_atomic(path, [&](const std::string& temp) {
    FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) throw OutputError(path, std::string("cannot write: ") + std::strerror(errno));
    // Keep the first error: a later call (fsync on a device) may overwrite errno.
    errno = 0;
    const size_t written = std::fwrite(content.data(), 1, content.size(), f);
    int error = written != content.size() ? (errno ? errno : EIO) : 0;
    if (std::fflush(f) != 0 && !error) error = errno ? errno : EIO;
    // EINVAL: a device such as /dev/null that cannot be synced, which is not a failure.
    if (!error && fsync(fileno(f)) != 0 && errno != EINVAL) error = errno;
    if (std::fclose(f) != 0 && !error) error = errno ? errno : EIO;
    if (error) throw OutputError(path, std::string("write failed: ") + std::strerror(error));
  });
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size < 0) throw InputError(path, "cannot read");
  if (static_cast<std::size_t>(size) > max_bytes)
    throw InputError(
        path, "file is " + std::to_string(size) + " bytes, larger than the limit of " + std::to_string(max_bytes));
  in.seekg(0);
  std::string data(static_cast<size_t>(size), '\0');
  in.read(data.data(), size);
  if (!in) throw InputError(path, "read failed");
  return data;
}

}  // namespace foldkit
