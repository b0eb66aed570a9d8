// Where the benchmarks find the shared test rigs (../shared/data, read in place).
#pragma once

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

namespace marionette::bench {

// The shared data folder (holding seed-rigs/): $MARIONETTE_SHARED_DATA, else ../shared/data,
// ../../shared/data or ../../../shared/data relative to the working folder; nothing when none
// holds seed-rigs/robot-arm.json.
inline std::optional<std::filesystem::path> FindSharedData() {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("MARIONETTE_SHARED_DATA")) candidates.emplace_back(env);
  for (const char* relative : {"../shared/data", "../../shared/data", "../../../shared/data"}) {
    candidates.emplace_back(relative);
  }
  for (const std::filesystem::path& dir : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(dir / "seed-rigs" / "robot-arm.json", ec)) return dir;
  }
  return std::nullopt;
}

}  // namespace marionette::bench
