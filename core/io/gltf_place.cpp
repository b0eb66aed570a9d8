#include "core/io/gltf_place.h"

#include <cstdio>

namespace marionette::io {

std::string GltfPlace(std::string_view array, size_t index, std::string_view name) {
  std::string place(array);
  place += "[" + std::to_string(index) + "]";
  if (!name.empty()) {
    place += " (\"";
    place += name;
    place += "\")";
  }
  return place;
}

bool GltfIndexValid(int index, size_t count) {
  return index >= 0 && static_cast<size_t>(index) < count;
}

std::string GltfIndexProblem(std::string_view what, int index, size_t count) {
  return std::string(what) + " index " + std::to_string(index) + " out of range [0, " +
         std::to_string(count) + ")";
}

std::string GltfNumber(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

}  // namespace marionette::io
