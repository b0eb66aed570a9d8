#include "app/cli/load_input.h"

#include <filesystem>

#include "core/base/error_location.h"
#include "core/io/seed_rig_reader.h"

namespace marionette::cli {

Result<LoadedInput> LoadInput(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return MakeError(BaseName(path), "", "file not found");
  const std::string extension = std::filesystem::path(path).extension().string();
  if (extension != ".json") {
    return MakeError(BaseName(path), "",
                     "unsupported file type \"" + extension + "\" (expected a seed rig .json)");
  }
  Result<io::SeedRig> seed = io::ReadSeedRig(path);
  if (!seed.ok()) return seed.error();
  LoadedInput input;
  input.path = path;
  input.kind = "seed rig";
  input.rig = std::move(seed->rig);
  input.clip = std::move(seed->clip);
  input.ik_handle_bones = std::move(seed->ik_handle_bones);
  input.warnings = std::move(seed->warnings);
  return input;
}

}  // namespace marionette::cli
