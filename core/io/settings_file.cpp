#include "core/io/settings_file.h"

#include <filesystem>

#include "core/io/json_access.h"

namespace marionette::io {

Result<Settings> ReadSettings(const std::string& path) {
  std::error_code missing;
  if (!std::filesystem::exists(path, missing)) return Settings{};
  Result<JsonDocument> json = JsonDocument::Read(path);
  if (!json.ok()) return json.error();
  const JsonValue root = json->root();
  if (!root.IsObject())
    return root.ErrorAt("not an object (got " + std::string(root.TypeName()) + ")");
  Settings settings;
  if (const std::optional<JsonValue> interval = root.Find("autosave_interval_seconds")) {
    const Result<double> seconds = interval->Number();
    if (!seconds.ok()) return seconds.error();
    if (*seconds < 0) return interval->ErrorAt("negative (0 turns autosave off)");
    settings.autosave_interval_seconds = *seconds;
  }
  return settings;
}

}  // namespace marionette::io
