#include "core/io/gltf_model_loader.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <exception>
#include <filesystem>
#include <limits>
#include <string_view>
#include <vector>

#include "core/base/error_location.h"
#include "core/io/glb_container.h"
#include "core/io/gltf_json_check.h"
#include "core/io/gltf_place.h"
#include "core/io/read_file_bytes.h"

namespace marionette::io {
namespace {

constexpr size_t kMaxMessage = 300;  // characters of tinygltf text kept in one error

// Where the file-system callbacks look: tinygltf joins each buffer URI to this folder (and then
// to "." too, which is refused, so that nothing is found relative to the working directory).
struct FileAccess {
  std::string folder;  // absolute, normalised
};

std::string FolderPrefix(const std::string& folder) {
  return folder.ends_with('/') ? folder : folder + '/';
}

bool FileExistsInFolder(const std::string& path, void* user) {
  const auto* access = static_cast<const FileAccess*>(user);
  if (!path.starts_with(FolderPrefix(access->folder))) return false;
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

std::string KeepPath(const std::string& path, void* /*user*/) { return path; }

bool ReadWholeFileBytes(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                        void* /*user*/) {
  const Result<std::string> bytes = ReadFileBytes(path);
  if (!bytes.ok()) {
    *err = bytes.error().message;
    return false;
  }
  out->assign(bytes->begin(), bytes->end());
  return true;
}

// Keeps an image's encoded bytes in image->image, undecoded (image::DecodeImage decodes the ones
// a material uses, and a bad one is a warning there, not a failed load).
bool KeepEncodedImage(tinygltf::Image* image, const int /*index*/, std::string* /*err*/,
                      std::string* /*warn*/, int /*width*/, int /*height*/,
                      const unsigned char* bytes, int size, void* /*user*/) {
  image->image.assign(bytes, bytes + std::max(size, 0));
  image->width = image->height = -1;
  image->as_is = true;
  return true;
}

std::string Trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  return std::string(text);
}

// tinygltf's text as one line: lines trimmed, empty ones dropped, joined by "; ", shortened.
std::string OneLine(std::string_view text) {
  std::string line;
  while (!text.empty()) {
    const size_t end = std::min(text.find('\n'), text.size());
    const std::string part = Trim(text.substr(0, end));
    if (!part.empty()) line += (line.empty() ? "" : "; ") + part;
    text.remove_prefix(std::min(end + 1, text.size()));
  }
  if (line.size() > kMaxMessage) line = line.substr(0, kMaxMessage) + "...";
  return line.empty() ? "tinygltf could not load the file" : line;
}

// Whether `text` starts with `prefix`; if so *rest is the rest of that line, trimmed.
bool After(std::string_view text, std::string_view prefix, std::string* rest) {
  if (!text.starts_with(prefix)) return false;
  text.remove_prefix(prefix.size());
  *rest = Trim(text.substr(0, std::min(text.find('\n'), text.size())));
  return true;
}

std::string RelativeTo(const FileAccess& access, const std::string& path) {
  const std::string prefix = FolderPrefix(access.folder);
  return path.starts_with(prefix) ? path.substr(prefix.size()) : path;
}

// A buffer problem that tinygltf reported, in this reader's words; "" when `err` is none.
std::string BufferProblem(const std::string& err, const FileAccess& access) {
  std::string rest;
  if (After(err, "'uri' is missing", &rest)) return "no uri (a .gltf buffer needs one)";
  if (After(err, "File not found : ", &rest)) {
    return "cannot read " + rest + " (looked in " + access.folder + ")";
  }
  if (After(err, "File read error : ", &rest)) {
    const size_t split = rest.find(" : ");
    if (split == std::string::npos) return "cannot read " + rest;
    return "cannot read " + RelativeTo(access, rest.substr(0, split)) + " (" +
           rest.substr(split + 3) + ")";
  }
  if (After(err, "File is empty : ", &rest)) return RelativeTo(access, rest) + " is empty";
  if (After(err, "File size mismatch : ", &rest)) {
    // "<path>, requestedBytes <N>, but got <M>"
    const size_t path_end = rest.rfind(", requestedBytes ");
    const size_t got = rest.rfind(", but got ");
    if (path_end == std::string::npos || got == std::string::npos || got < path_end) return {};
    return RelativeTo(access, rest.substr(0, path_end)) + " has " + rest.substr(got + 10) +
           " bytes, byteLength is " + rest.substr(path_end + 17, got - path_end - 17);
  }
  if (After(err, "Failed to decode 'uri' : ", &rest)) {
    return "the data URI is not base64 data of byteLength bytes";
  }
  if (After(err, "Invalid `byteLength'", &rest)) return "byteLength is larger than the BIN chunk";
  if (After(err, "Invalid binary data in `Buffer'", &rest)) {
    return "no uri and no GLB BIN chunk to use";
  }
  return {};
}

// `err` without the lines tinygltf writes for valid files: it wants inverseBindMatrices in every
// skin, which glTF 2.0 makes optional (identity matrices), and carries on without them.
std::string WithoutSpuriousErrors(std::string_view err) {
  static constexpr std::string_view kSkinWithoutMatrices =
      "'inverseBindMatrices' property is missing in Skin.";
  std::string kept;
  while (!err.empty()) {
    const size_t end = std::min(err.find('\n'), err.size());
    const std::string_view line = err.substr(0, end);
    if (Trim(line) != kSkinWithoutMatrices) {
      kept += line;
      kept += '\n';
    }
    err.remove_prefix(std::min(end + 1, err.size()));
  }
  return Trim(kept).empty() ? std::string() : kept;
}

// tinygltf's error text as this reader's one-line Error.
Error TranslateError(const std::string& err, const tinygltf::Model& model, const FileAccess& access,
                     std::string_view file) {
  const std::string buffer = BufferProblem(err, access);
  if (!buffer.empty()) return MakeError(file, GltfPlace("buffers", model.buffers.size()), buffer);
  std::string rest;
  if (After(err, "[json.exception.", &rest)) {
    const size_t end = err.find("] ");
    if (end != std::string::npos) {
      return MakeError(file, "", "JSON " + OneLine(err.substr(end + 2)));
    }
  }
  return MakeError(file, "", OneLine(err));
}

bool NamedGlb(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".glb";
}

std::string AbsoluteFolder(const std::string& path) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  if (ec) absolute = path;
  return absolute.parent_path().lexically_normal().string();
}

// Runs tinygltf on `bytes` (the whole .gltf text, or the checked GLB).
Result<tinygltf::Model> Parse(std::string_view bytes, bool binary, FileAccess* access,
                              std::string_view file) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&KeepEncodedImage, nullptr);
  loader.SetFsCallbacks({&FileExistsInFolder, &KeepPath, &ReadWholeFileBytes, nullptr, access});
  tinygltf::Model model;
  std::string err;
  std::string warn;
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const auto size = static_cast<unsigned int>(bytes.size());
  bool loaded = false;
  try {
    loaded = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, data, size, access->folder)
                    : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size,
                                                 access->folder);
  } catch (const std::exception& e) {
    return MakeError(file, "", OneLine(e.what()));
  }
  err = WithoutSpuriousErrors(err);
  if (!loaded || !err.empty()) return TranslateError(err, model, *access, file);
  return model;
}

bool ConcernsOnlyMaterials(std::string_view extension) {
  static constexpr std::array<std::string_view, 3> kPrefixes = {"KHR_materials_", "KHR_texture_",
                                                                "EXT_texture_"};
  return std::any_of(kPrefixes.begin(), kPrefixes.end(),
                     [&](std::string_view prefix) { return extension.starts_with(prefix); });
}

// tinygltf gives the BIN chunk to every GLB buffer without a uri; only buffers[0] may use it.
Status CheckGlbBuffers(const tinygltf::Model& model, std::string_view file) {
  for (size_t i = 1; i < model.buffers.size(); ++i) {
    if (model.buffers[i].uri.empty()) {
      return MakeError(file, GltfPlace("buffers", i),
                       "no uri (only buffers[0] may use the GLB BIN chunk)");
    }
  }
  return Status::Ok();
}

Status CheckRequiredExtensions(const tinygltf::Model& model, std::string_view file) {
  for (const std::string& extension : model.extensionsRequired) {
    if (!ConcernsOnlyMaterials(extension)) {
      return MakeError(file, "extensionsRequired", extension + " is not supported");
    }
  }
  return Status::Ok();
}

}  // namespace

Result<tinygltf::Model> LoadGltfModel(const std::string& path) {
  const Result<std::string> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.error();
  return LoadGltfModelFromBytes(*bytes, path);
}

Result<tinygltf::Model> LoadGltfModelFromBytes(std::string_view bytes, const std::string& path) {
  const std::string file = BaseName(path);
  if (bytes.size() > std::numeric_limits<uint32_t>::max()) {
    return MakeError(file, "", "larger than 4 GiB");
  }
  FileAccess access{AbsoluteFolder(path)};
  const bool binary = HasGlbMagic(bytes) || NamedGlb(path);
  std::string_view content = bytes;
  std::string_view json = content;
  if (binary) {
    const Result<GlbLayout> layout = CheckGlbContainer(content, file);
    if (!layout.ok()) return layout.error();
    content = content.substr(0, layout->length);
    json = layout->json;
  }
  const Status checked = CheckGltfJson(json, file);
  if (!checked.ok()) return checked.error();
  Result<tinygltf::Model> model = Parse(content, binary, &access, file);
  if (!model.ok()) return model;
  const Status buffers = binary ? CheckGlbBuffers(*model, file) : Status::Ok();
  if (!buffers.ok()) return buffers.error();
  const Status extensions = CheckRequiredExtensions(*model, file);
  if (!extensions.ok()) return extensions.error();
  return model;
}

}  // namespace marionette::io
