// Zip archives: writing one of files (stored, not compressed: PDFs and PNGs are compressed
// already) for the kit tab's "the whole kit folder" download, and unpacking an uploaded one
// (a .gltf with its .bin and textures).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace foldkit::serve {

// Writes `zip_path` (atomically) holding each of `files` (paths) under its file name, in the
// order given. Throws OutputError when a file cannot be read or the archive written.
void write_zip(const std::string& zip_path, const std::vector<std::string>& files);

// Unpacks a zip held in memory (stored or deflated entries) into `dir` and returns the entries'
// relative paths. Names with "..", absolute names, backslashes or drive letters are refused
// (InputError), as are more than `max_entries` files or more than `max_bytes` unpacked, so an
// upload cannot write outside `dir` or fill the disk.
std::vector<std::string> extract_zip(const std::string& zip, const std::string& dir, std::size_t max_entries = 2000,
                                     std::size_t max_bytes = std::size_t(256) << 20);

}  // namespace foldkit::serve
