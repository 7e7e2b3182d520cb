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

std::uint32_t get16(const std::string& s, std::size_t at) {
  if (at + 2 > s.size()) throw InputError("", "the zip is truncated");
  return static_cast<unsigned char>(s[at]) | static_cast<unsigned char>(s[at + 1]) << 8;
}
std::uint32_t get32(const std::string& s, std::size_t at) { return get16(s, at) | get16(s, at + 2) << 16; }

bool safe_entry_name(const std::string& name) {
  if (name.empty() || name.front() == '/' || name.find('\\') != std::string::npos ||
      name.find(':') != std::string::npos || name.find('\0') != std::string::npos)
    return false;
  for (const auto& part : std::filesystem::path(name))
    if (part == ".." || part == ".") return false;
  return true;
}

std::string inflate_raw(const std::string& in, std::size_t expected) {
  std::string out(expected, '\0');
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw InputError("", "cannot unpack the zip");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = static_cast<uInt>(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  const int rc = inflate(&z, Z_FINISH);
  const std::size_t produced = z.total_out;
  inflateEnd(&z);
  if (rc != Z_STREAM_END || produced != expected)
    throw InputError("", "a zip entry does not unpack to its stated size");
  return out;
}

}  // namespace

std::vector<std::string> extract_zip(const std::string& zip, const std::string& dir, std::size_t max_entries,
                                     std::size_t max_bytes) {
  // The end record is in the last 64 KiB + 22 bytes (its comment is at most 64 KiB).
  std::size_t end = std::string::npos;
  for (std::size_t at = zip.size() >= 22 ? zip.size() - 22 : std::string::npos;
       at != std::string::npos && zip.size() - at <= 65557; --at) {
    if (get32(zip, at) == 0x06054b50) {
      end = at;
      break;
    }
    if (at == 0) break;
  }
  if (end == std::string::npos) throw InputError("", "not a zip file (no end record)");
  const std::size_t count = get16(zip, end + 10);
  std::size_t entry = get32(zip, end + 16);
  if (count > max_entries) throw InputError("", "the zip holds more than " + std::to_string(max_entries) + " files");
  std::vector<std::string> names;
  std::size_t total = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (get32(zip, entry) != 0x02014b50) throw InputError("", "the zip's directory is damaged");
    const std::uint32_t flags = get16(zip, entry + 8), method = get16(zip, entry + 10);
    const std::size_t packed = get32(zip, entry + 20), size = get32(zip, entry + 24);
    const std::size_t name_len = get16(zip, entry + 28), extra_len = get16(zip, entry + 30),
                      comment_len = get16(zip, entry + 32);
    const std::size_t local = get32(zip, entry + 42);
    if (entry + 46 + name_len > zip.size()) throw InputError("", "the zip is truncated");
    const std::string name = zip.substr(entry + 46, name_len);
    entry += 46 + name_len + extra_len + comment_len;
    if (!name.empty() && name.back() == '/') continue;  // a folder
    if (!safe_entry_name(name)) throw InputError("", "the zip entry \"" + name + "\" points outside its folder");
    if (flags & 1) throw InputError("", "the zip entry " + name + " is encrypted");
    if (method != 0 && method != 8)
      throw InputError("", "the zip entry " + name + " uses a compression foldkit does not read");
    total += size;
    if (total > max_bytes)
      throw InputError("", "the zip unpacks to more than " + std::to_string(max_bytes >> 20) + " MiB");
    if (get32(zip, local) != 0x04034b50) throw InputError("", "the zip entry " + name + " is damaged");
    const std::size_t data = local + 30 + get16(zip, local + 26) + get16(zip, local + 28);
    if (data + packed > zip.size()) throw InputError("", "the zip is truncated");
    const std::string bytes = method == 0 ? zip.substr(data, packed) : inflate_raw(zip.substr(data, packed), size);
    if (bytes.size() != size) throw InputError("", "the zip entry " + name + " has the wrong size");
    const std::filesystem::path target = std::filesystem::path(dir) / name;
    std::filesystem::create_directories(target.parent_path());
    write_file_atomic(target.string(), bytes);
    names.push_back(name);
  }
  return names;
}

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
    put16(out, 20);      // version needed
    put16(out, 0x0800);  // UTF-8 names
    put16(out, 0);       // stored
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
