// How glTF error messages name places in the file: "nodes[3]", `nodes[3] ("Hip")`, and index
// problems as "node index 9 out of range [0, 4)". Shared by the glTF readers (gltf_reader.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace marionette::io {

// "<array>[<index>]", followed by ` ("<name>")` when `name` is not empty.
std::string GltfPlace(std::string_view array, size_t index, std::string_view name = {});

// True when 0 <= index < count.
bool GltfIndexValid(int index, size_t count);

// "<what> index <index> out of range [0, <count>)", e.g. "node index 9 out of range [0, 4)".
std::string GltfIndexProblem(std::string_view what, int index, size_t count);

// A number for a message, "%g" (6 significant digits): "0.0416667", "nan".
std::string GltfNumber(double value);

}  // namespace marionette::io
