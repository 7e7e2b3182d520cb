// What the page shows about an uploaded model before anything is folded: the fields of
// `foldkit info --json` (counts, parts, defects, what --repair auto will do), and the mesh itself
// as flat arrays for the 3D view.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace foldkit::serve {

// The report of `foldkit info MODEL --json` for the file at `path`, with "file" set to
// `display_name` (the server's file names never reach a client). Throws InputError for a file
// foldkit cannot read, with the same message the CLI prints.
nlohmann::json model_info_json(const std::string& path, const std::string& display_name);

// The repaired mesh in mm for three.js: {"positions": [x,y,z,...], "indices": [a,b,c,...],
// "colors": [r,g,b,...] per face or absent}. At most `max_faces` faces (the rest are left out
// and "truncated" is true), so a huge upload cannot make a huge response.
nlohmann::json model_mesh_json(const std::string& path, int max_faces = 300000);

}  // namespace foldkit::serve
