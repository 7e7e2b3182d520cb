// A zip archive of files (stored, not compressed: PDFs and PNGs are compressed already), for
// the kit tab's "the whole kit folder" download.
#pragma once

#include <string>
#include <vector>

namespace foldkit::serve {

// Writes `zip_path` (atomically) holding each of `files` (paths) under its file name, in the
// order given. Throws OutputError when a file cannot be read or the archive written.
void write_zip(const std::string& zip_path, const std::vector<std::string>& files);

}  // namespace foldkit::serve
