#include "serve/zip_folder.hpp"

#include <zlib.h>

#include <cstdint>
#include <filesystem>

#include "foldkit/error.hpp"
#include "foldkit/io/atomic_file.hpp"

namespace foldkit::serve {

namespace {

void put16(std::string& out, std::uint32_t v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>((v >> 8) & 0xff);
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}

}  // namespace

// The zip format's simplest form (APPNOTE 4.3: local headers, central directory, end record;
// method 0, no zip64, so the kit must stay under 4 GiB, which a kit of sheets always does).
void write_zip(const std::string& zip_path, const std::vector<std::string>& files) {
  std::string out, directory;
  const std::uint32_t dos_time = 0, dos_date = (1 << 5) | 1;  // 1980-01-01: the same bytes every run
  for (const std::string& path : files) {
    const std::string name = std::filesystem::path(path).filename().string();
    const std::string data = read_file(path);
    if (data.size() >= 0xffffffffu || out.size() >= 0xffffffffu - data.size())
      throw OutputError(zip_path, "the kit is too large for a zip without zip64");
    const std::uint32_t crc = static_cast<std::uint32_t>(
        crc32(0L, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    const std::uint32_t offset = static_cast<std::uint32_t>(out.size());
    put32(out, 0x04034b50);
    put16(out, 20);  // version needed
    put16(out, 0x0800);  // UTF-8 names
    put16(out, 0);   // stored
    put16(out, dos_time);
    put16(out, dos_date);
    put32(out, crc);
    put32(out, static_cast<std::uint32_t>(data.size()));
    put32(out, static_cast<std::uint32_t>(data.size()));
    put16(out, static_cast<std::uint32_t>(name.size()));
    put16(out, 0);
    out += name;
    out += data;

    put32(directory, 0x02014b50);
    put16(directory, 20);  // made by
    put16(directory, 20);
    put16(directory, 0x0800);
    put16(directory, 0);
    put16(directory, dos_time);
    put16(directory, dos_date);
    put32(directory, crc);
    put32(directory, static_cast<std::uint32_t>(data.size()));
    put32(directory, static_cast<std::uint32_t>(data.size()));
    put16(directory, static_cast<std::uint32_t>(name.size()));
    put16(directory, 0);  // extra
    put16(directory, 0);  // comment
    put16(directory, 0);  // disk
    put16(directory, 0);  // internal attributes
    put32(directory, 0);  // external attributes
    put32(directory, offset);
    directory += name;
  }
  const std::uint32_t directory_offset = static_cast<std::uint32_t>(out.size());
  out += directory;
  put32(out, 0x06054b50);
  put16(out, 0);
  put16(out, 0);
  put16(out, static_cast<std::uint32_t>(files.size()));
  put16(out, static_cast<std::uint32_t>(files.size()));
  put32(out, static_cast<std::uint32_t>(directory.size()));
  put32(out, directory_offset);
  put16(out, 0);
  write_file_atomic(zip_path, out);
}

}  // namespace foldkit::serve
