// A strict look at a glTF document's JSON before tinygltf sees it: tinygltf quietly accepts
// wrong types (a name that is a number, an index of -1, an object where an array belongs) and
// crashes on absurd nesting; foldkit refuses such files with a message naming the JSON path.
#pragma once

#include <string>

namespace foldkit {

// `json_text` is the .gltf text or the GLB JSON chunk. Throws InputError naming `where` and the
// JSON path of the first problem; also refuses Draco-compressed meshes with a clear message.
void check_gltf_json(const std::string& json_text, const std::string& where);

}  // namespace foldkit
