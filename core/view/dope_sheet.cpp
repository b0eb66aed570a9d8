#include "core/view/dope_sheet.h"

#include <algorithm>
#include <cmath>

namespace marionette::view {
namespace {

using animation::kSameKeyTime;
using edit::KeyRef;

// Every key time of the clip, sorted, times within kSameKeyTime of the previous one merged.
std::vector<double> SummaryTimes(const animation::Clip& clip) {
  std::vector<double> times;
  for (const animation::Track& track : clip.tracks) {
    for (const animation::Key& key : track.keys) times.push_back(key.time);
  }
  std::sort(times.begin(), times.end());
  std::vector<double> merged;
  for (const double t : times) {
    if (merged.empty() || t - merged.back() > kSameKeyTime) merged.push_back(t);
  }
  return merged;
}

// The summary diamonds are the first keys of the sheet (row 0).
std::span<const DopeKey> SummaryKeys(const DopeSheet& sheet) {
  const auto end = std::find_if(sheet.keys.begin(), sheet.keys.end(),
                                [](const DopeKey& k) { return k.row != 0; });
  return {sheet.keys.data(), static_cast<size_t>(end - sheet.keys.begin())};
}

// The index of the summary diamond at `time`, or -1.
int SummaryIndexAt(std::span<const DopeKey> summary, double time) {
  const auto it = std::lower_bound(summary.begin(), summary.end(), time - kSameKeyTime,
                                   [](const DopeKey& k, double t) { return k.time < t; });
  if (it == summary.end() || it->time > time + kSameKeyTime) return -1;
  return static_cast<int>(it - summary.begin());
}

bool RefLess(const KeyRef& a, const KeyRef& b) {
  return a.bone != b.bone ? a.bone < b.bone : a.time < b.time;
}

// Whether `sorted` (by RefLess) holds the key of `bone` at `time`.
bool Contains(std::span<const KeyRef> sorted, int bone, double time) {
  const auto it =
      std::lower_bound(sorted.begin(), sorted.end(), KeyRef{bone, time - kSameKeyTime}, RefLess);
  return it != sorted.end() && it->bone == bone && std::abs(it->time - time) <= kSameKeyTime;
}

}  // namespace

DopeSheet BuildDopeSheet(const animation::Clip& clip) {
  DopeSheet sheet;
  sheet.row_bones.push_back(kSummaryRowBone);
  for (const double t : SummaryTimes(clip)) sheet.keys.push_back({0, t});
  for (const animation::Track& track : clip.tracks) {
    const int row = static_cast<int>(sheet.row_bones.size());
    sheet.row_bones.push_back(track.bone);
    for (const animation::Key& key : track.keys) sheet.keys.push_back({row, key.time});
  }
  return sheet;
}

std::vector<KeyRef> KeysOfDiamonds(const DopeSheet& sheet, std::span<const int> indices) {
  const std::span<const DopeKey> summary = SummaryKeys(sheet);
  std::vector<bool> summary_picked(summary.size(), false);
  std::vector<KeyRef> keys;
  for (const int i : indices) {
    const DopeKey& key = sheet.keys[static_cast<size_t>(i)];
    if (key.row == 0) {
      summary_picked[static_cast<size_t>(i)] = true;
    } else {
      keys.push_back({sheet.row_bones[static_cast<size_t>(key.row)], key.time});
    }
  }
  for (size_t i = summary.size(); i < sheet.keys.size(); ++i) {
    const DopeKey& key = sheet.keys[i];
    const int s = SummaryIndexAt(summary, key.time);
    if (s >= 0 && summary_picked[static_cast<size_t>(s)]) {
      keys.push_back({sheet.row_bones[static_cast<size_t>(key.row)], key.time});
    }
  }
  std::sort(keys.begin(), keys.end(), RefLess);
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

std::vector<bool> SelectedDiamonds(const DopeSheet& sheet, std::span<const KeyRef> selection) {
  std::vector<KeyRef> sorted(selection.begin(), selection.end());
  std::sort(sorted.begin(), sorted.end(), RefLess);
  const std::span<const DopeKey> summary = SummaryKeys(sheet);
  std::vector<int> total(summary.size(), 0), picked(summary.size(), 0);
  std::vector<bool> selected(sheet.keys.size(), false);
  for (size_t i = summary.size(); i < sheet.keys.size(); ++i) {
    const DopeKey& key = sheet.keys[i];
    selected[i] = Contains(sorted, sheet.row_bones[static_cast<size_t>(key.row)], key.time);
    const int s = SummaryIndexAt(summary, key.time);
    if (s < 0) continue;
    ++total[static_cast<size_t>(s)];
    if (selected[i]) ++picked[static_cast<size_t>(s)];
  }
  for (size_t s = 0; s < summary.size(); ++s) selected[s] = total[s] > 0 && picked[s] == total[s];
  return selected;
}

}  // namespace marionette::view
