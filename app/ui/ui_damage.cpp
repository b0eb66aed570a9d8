#include "app/ui/ui_damage.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace marionette::app {
namespace {

constexpr float kMergeGap = 8;   // rectangles closer than this (pixels) become one
constexpr size_t kMaxKept = 64;  // rectangles kept apart while adding

bool SameTriangle(const DrawnTriangle& a, const DrawnTriangle& b) {
  return std::memcmp(&a.clip, &b.clip, sizeof(a.clip)) == 0 && a.texture == b.texture &&
         std::memcmp(a.v, b.v, sizeof(a.v)) == 0;
}

// The whole pixels a triangle can cover: its vertices' bounds, clipped to its clip rectangle.
DamageRect Bounds(const DrawnTriangle& t) {
  float x0 = t.v[0].pos.x, x1 = x0, y0 = t.v[0].pos.y, y1 = y0;
  for (const ImDrawVert& v : t.v) {
    x0 = std::min(x0, v.pos.x);
    x1 = std::max(x1, v.pos.x);
    y0 = std::min(y0, v.pos.y);
    y1 = std::max(y1, v.pos.y);
  }
  return DamageRect{std::floor(std::max(x0, t.clip.x)), std::floor(std::max(y0, t.clip.y)),
                    std::ceil(std::min(x1, t.clip.z)), std::ceil(std::min(y1, t.clip.w))};
}

bool Near(const DamageRect& a, const DamageRect& b) {
  return a.x0 <= b.x1 + kMergeGap && b.x0 <= a.x1 + kMergeGap && a.y0 <= b.y1 + kMergeGap &&
         b.y0 <= a.y1 + kMergeGap;
}

float Area(const DamageRect& r) { return (r.x1 - r.x0) * (r.y1 - r.y0); }

// Adds r to *rects, merged into a rectangle near it if there is one. Past kMaxKept rectangles
// (changes scattered everywhere) they become one, so that adding and merging stay cheap.
void Add(const DamageRect& r, std::vector<DamageRect>* rects) {
  if (r.empty()) return;
  for (DamageRect& existing : *rects) {
    if (Near(existing, r)) {
      existing = Union(existing, r);
      return;
    }
  }
  rects->push_back(r);
  if (rects->size() <= kMaxKept) return;
  DamageRect all;
  for (const DamageRect& each : *rects) all = Union(all, each);
  *rects = {all};
}

void AddRange(const std::vector<DrawnTriangle>& triangles, size_t begin, size_t end,
              std::vector<DamageRect>* rects) {
  for (size_t i = begin; i < end; ++i) Add(Bounds(triangles[i]), rects);
}

// The triangles of `a` and `b` that differ (index by index when the counts agree, else the
// span between their common start and common end).
void AddListDamage(const DrawnList& a, const DrawnList& b, std::vector<DamageRect>* rects) {
  const std::vector<DrawnTriangle>&x = a.triangles, &y = b.triangles;
  if (x.size() == y.size()) {
    for (size_t i = 0; i < x.size(); ++i) {
      if (SameTriangle(x[i], y[i])) continue;
      Add(Bounds(x[i]), rects);
      Add(Bounds(y[i]), rects);
    }
    return;
  }
  const size_t shorter = std::min(x.size(), y.size());
  size_t start = 0, end = 0;
  while (start < shorter && SameTriangle(x[start], y[start])) ++start;
  while (end < shorter - start && SameTriangle(x[x.size() - 1 - end], y[y.size() - 1 - end])) {
    ++end;
  }
  AddRange(x, start, x.size() - end, rects);
  AddRange(y, start, y.size() - end, rects);
}

// Merges rectangles that came near each other, then the pairs whose union grows least, until
// at most max_rects remain.
void Consolidate(int max_rects, std::vector<DamageRect>* rects) {
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < rects->size() && !merged; ++i) {
      for (size_t j = i + 1; j < rects->size() && !merged; ++j) {
        if (!Near((*rects)[i], (*rects)[j])) continue;
        (*rects)[i] = Union((*rects)[i], (*rects)[j]);
        rects->erase(rects->begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
    }
  }
  while (rects->size() > static_cast<size_t>(std::max(1, max_rects))) {
    size_t best_i = 0, best_j = 1;
    float best = -1;
    for (size_t i = 0; i < rects->size(); ++i) {
      for (size_t j = i + 1; j < rects->size(); ++j) {
        const DamageRect& a = (*rects)[i];
        const DamageRect& b = (*rects)[j];
        const float growth = Area(Union(a, b)) - Area(a) - Area(b);
        if (best < 0 || growth < best) {
          best = growth;
          best_i = i;
          best_j = j;
        }
      }
    }
    (*rects)[best_i] = Union((*rects)[best_i], (*rects)[best_j]);
    rects->erase(rects->begin() + static_cast<std::ptrdiff_t>(best_j));
  }
}

}  // namespace

DrawnUi SnapshotDrawData(const ImDrawData& data) {
  DrawnUi ui(static_cast<size_t>(data.CmdListsCount));
  for (int n = 0; n < data.CmdListsCount; ++n) {
    const ImDrawList& list = *data.CmdLists[n];
    DrawnList& out = ui[static_cast<size_t>(n)];
    out.owner = list._OwnerName != nullptr ? list._OwnerName : "";
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback != nullptr) {
        out.has_callback = true;
        continue;
      }
      for (unsigned int e = 0; e + 2 < cmd.ElemCount; e += 3) {
        DrawnTriangle t;
        t.clip = cmd.ClipRect;
        t.texture = cmd.TextureId;
        for (int k = 0; k < 3; ++k) {
          const ImDrawIdx index = list.IdxBuffer[static_cast<int>(cmd.IdxOffset + e) + k];
          t.v[k] = list.VtxBuffer[static_cast<int>(cmd.VtxOffset + index)];
        }
        out.triangles.push_back(t);
      }
    }
  }
  return ui;
}

std::optional<std::vector<DamageRect>> UiDamage(const DrawnUi& before, const DrawnUi& after,
                                                int max_rects) {
  if (before.size() != after.size()) return std::nullopt;
  std::vector<DamageRect> rects;
  for (size_t n = 0; n < after.size(); ++n) {
    const DrawnList &a = before[n], &b = after[n];
    if (a.owner != b.owner || a.has_callback || b.has_callback) return std::nullopt;
    AddListDamage(a, b, &rects);
  }
  Consolidate(max_rects, &rects);
  return rects;
}

}  // namespace marionette::app
