#include "core/animation/track.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette::animation {

std::string_view InterpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::kCatmullRom:
      return "catmull-rom";
    case Interpolation::kLinear:
      return "linear";
    case Interpolation::kStep:
      return "step";
    case Interpolation::kCubicSpline:
      return "cubic-spline";
    case Interpolation::kBezier:
      return "bezier";
  }
  return "catmull-rom";
}

bool ParseInterpolation(std::string_view name, Interpolation* interpolation) {
  for (Interpolation candidate :
       {Interpolation::kCatmullRom, Interpolation::kLinear, Interpolation::kStep,
        Interpolation::kCubicSpline, Interpolation::kBezier}) {
    if (InterpolationName(candidate) == name) {
      *interpolation = candidate;
      return true;
    }
  }
  return false;
}

std::string_view HandleTypeName(HandleType type) {
  switch (type) {
    case HandleType::kAutoClamped:
      return "auto-clamped";
    case HandleType::kAuto:
      return "auto";
    case HandleType::kVector:
      return "vector";
    case HandleType::kAligned:
      return "aligned";
    case HandleType::kFree:
      return "free";
  }
  return "auto-clamped";
}

bool ParseHandleType(std::string_view name, HandleType* type) {
  for (HandleType candidate : {HandleType::kAutoClamped, HandleType::kAuto, HandleType::kVector,
                               HandleType::kAligned, HandleType::kFree}) {
    if (HandleTypeName(candidate) == name) {
      *type = candidate;
      return true;
    }
  }
  return false;
}

double Clip::StartTime() const {
  double start = std::numeric_limits<double>::infinity();
  for (const Track& track : tracks) {
    if (!track.keys.empty()) start = std::min(start, track.keys.front().time);
  }
  for (const std::vector<VectorTrack>* list : {&translations, &scales}) {
    for (const VectorTrack& track : *list) {
      if (!track.keys.empty()) start = std::min(start, track.keys.front().time);
    }
  }
  if (!root_translation.empty()) start = std::min(start, root_translation.front().time);
  return std::isinf(start) ? 0.0 : start;
}

double Clip::EndTime() const {
  double end = -std::numeric_limits<double>::infinity();
  for (const Track& track : tracks) {
    if (!track.keys.empty()) end = std::max(end, track.keys.back().time);
  }
  for (const std::vector<VectorTrack>* list : {&translations, &scales}) {
    for (const VectorTrack& track : *list) {
      if (!track.keys.empty()) end = std::max(end, track.keys.back().time);
    }
  }
  if (!root_translation.empty()) end = std::max(end, root_translation.back().time);
  return std::isinf(end) ? 0.0 : end;
}

int Clip::KeyCount() const {
  int count = 0;
  for (const Track& track : tracks) count += static_cast<int>(track.keys.size());
  return count;
}

const Track* Clip::FindTrack(int bone) const {
  for (const Track& track : tracks) {
    if (track.bone == bone) return &track;
  }
  return nullptr;
}

namespace {

const VectorTrack* FindVectorTrack(const std::vector<VectorTrack>& tracks, int bone) {
  for (const VectorTrack& track : tracks) {
    if (track.bone == bone) return &track;
  }
  return nullptr;
}

// Calls visit(time) for every key time of the clip's tracks (rotation, translation, scale).
template <typename Visit>
void ForEachKeyTime(const Clip& clip, Visit visit) {
  for (const Track& track : clip.tracks) {
    for (const Key& key : track.keys) visit(key.time);
  }
  for (const std::vector<VectorTrack>* list : {&clip.translations, &clip.scales}) {
    for (const VectorTrack& track : *list) {
      for (const VectorKey& key : track.keys) visit(key.time);
    }
  }
}

}  // namespace

const VectorTrack* Clip::FindTranslation(int bone) const {
  return FindVectorTrack(translations, bone);
}

const VectorTrack* Clip::FindScale(int bone) const { return FindVectorTrack(scales, bone); }

std::optional<double> NextKeyTime(const Clip& clip, double t) {
  std::optional<double> next;
  ForEachKeyTime(clip, [&](double time) {
    if (time > t + kSameKeyTime && (!next || time < *next)) next = time;
  });
  return next;
}

std::optional<double> PreviousKeyTime(const Clip& clip, double t) {
  std::optional<double> previous;
  ForEachKeyTime(clip, [&](double time) {
    if (time < t - kSameKeyTime && (!previous || time > *previous)) previous = time;
  });
  return previous;
}

}  // namespace marionette::animation
