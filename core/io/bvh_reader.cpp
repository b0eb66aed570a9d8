#include "core/io/bvh_reader.h"

#include <charconv>
#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "core/base/angles.h"
#include "core/base/error_location.h"
#include "core/io/line_tokens.h"
#include "core/io/read_file_bytes.h"

namespace marionette::io {
namespace {

// Joints nested deeper than this are refused: real skeletons have a few dozen levels, and the
// parser recurses once per level.
constexpr int kMaxJointDepth = 256;

bool ParseChannel(std::string_view name, BvhChannel* channel) {
  static constexpr std::pair<std::string_view, BvhChannel> kNames[] = {
      {"Xposition", BvhChannel::kXposition}, {"Yposition", BvhChannel::kYposition},
      {"Zposition", BvhChannel::kZposition}, {"Xrotation", BvhChannel::kXrotation},
      {"Yrotation", BvhChannel::kYrotation}, {"Zrotation", BvhChannel::kZrotation}};
  for (const auto& [text, value] : kNames) {
    if (name == text) {
      *channel = value;
      return true;
    }
  }
  return false;
}

bool ParseNumber(std::string_view token, double* value) {
  if (!token.empty() && token[0] == '+') token.remove_prefix(1);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), *value);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(*value);
}

class BvhParser {
 public:
  BvhParser(std::string_view text, std::string_view file) : tokens_(text), file_(file) {}

  Result<BvhFile> Parse() {
    if (Status s = Expect("HIERARCHY"); !s.ok()) return s.error();
    while (true) {
      std::string_view word;
      if (!Take(&word)) return Fail(line_, "unexpected end of the file: no MOTION section");
      if (word == "MOTION") break;
      if (word != "ROOT") {
        return Fail(line_, "expected ROOT or MOTION (got \"" + std::string(word) + "\")");
      }
      if (Status s = ParseJoint(-1, 1); !s.ok()) return s.error();
    }
    if (bvh_.joints.empty()) return Fail(line_, "the hierarchy has no joints");
    if (Status s = ParseMotion(); !s.ok()) return s.error();
    return std::move(bvh_);
  }

 private:
  Error Fail(int line, const std::string& what) const {
    return MakeError(file_, "line " + std::to_string(line), what);
  }

  bool Take(std::string_view* token) { return tokens_.Next(token, &line_); }

  Status Expect(std::string_view word) {
    std::string_view token;
    if (!Take(&token))
      return Fail(line_, "unexpected end of the file: expected " + std::string(word));
    if (token != word) {
      return Fail(line_, "expected " + std::string(word) + " (got \"" + std::string(token) + "\")");
    }
    return Status::Ok();
  }

  Status ParseVec3(Vec3* v, std::string_view what) {
    for (int k = 0; k < 3; ++k) {
      std::string_view token;
      if (!Take(&token) || !ParseNumber(token, &(*v)[k])) {
        return Fail(line_, std::string(what) + " needs 3 finite numbers");
      }
    }
    return Status::Ok();
  }

  Status ParseChannels(BvhJoint* joint) {
    std::string_view token;
    int count = 0;
    if (!Take(&token) ||
        std::from_chars(token.data(), token.data() + token.size(), count).ec != std::errc() ||
        count < 0 || count > 6) {
      return Fail(line_, "CHANNELS needs a count from 0 to 6");
    }
    const int line = line_;
    const std::vector<std::string_view> names = tokens_.RestOfLine();
    if (static_cast<int>(names.size()) != count) {
      return Fail(line, "CHANNELS " + std::to_string(count) + " lists " +
                            std::to_string(names.size()) + " channel names");
    }
    for (std::string_view name : names) {
      BvhChannel channel;
      if (!ParseChannel(name, &channel)) {
        return Fail(line, "unknown channel \"" + std::string(name) + "\"");
      }
      joint->channels.push_back(channel);
    }
    return Status::Ok();
  }

  Status ParseEndSite(int joint) {
    if (Status s = Expect("Site"); !s.ok()) return s;
    if (Status s = Expect("{"); !s.ok()) return s;
    if (Status s = Expect("OFFSET"); !s.ok()) return s;
    Vec3 offset;
    if (Status s = ParseVec3(&offset, "OFFSET"); !s.ok()) return s;
    bvh_.joints[static_cast<size_t>(joint)].end_site = offset;
    return Expect("}");
  }

  // After ROOT or JOINT: name { OFFSET ... CHANNELS ... children }; `depth` is 1 for a root.
  Status ParseJoint(int parent, int depth) {
    std::string_view name;
    if (!Take(&name)) return Fail(line_, "unexpected end of the file: expected a joint name");
    const int name_line = line_;
    if (depth > kMaxJointDepth) {
      return Fail(name_line, "joint \"" + std::string(name) + "\" is nested more than " +
                                 std::to_string(kMaxJointDepth) + " joints deep");
    }
    if (!names_.insert(std::string(name)).second) {
      return Fail(name_line, "a second joint named \"" + std::string(name) + "\"");
    }
    BvhJoint joint;
    joint.name = std::string(name);
    joint.parent = parent;
    if (Status s = Expect("{"); !s.ok()) return s;
    if (Status s = Expect("OFFSET"); !s.ok()) return s;
    if (Status s = ParseVec3(&joint.offset, "OFFSET"); !s.ok()) return s;
    if (Status s = Expect("CHANNELS"); !s.ok()) return s;
    if (Status s = ParseChannels(&joint); !s.ok()) return s;
    joint.first_channel = bvh_.channel_count;
    bvh_.channel_count += static_cast<int>(joint.channels.size());
    const int index = static_cast<int>(bvh_.joints.size());
    bvh_.joints.push_back(std::move(joint));
    return ParseChildren(index, depth);
  }

  Status ParseChildren(int joint, int depth) {
    while (true) {
      std::string_view word;
      if (!Take(&word)) {
        return Fail(line_, "unexpected end of the file inside joint \"" +
                               bvh_.joints[static_cast<size_t>(joint)].name + "\"");
      }
      if (word == "}") return Status::Ok();
      Status s = word == "JOINT" ? ParseJoint(joint, depth + 1)
                 : word == "End" ? ParseEndSite(joint)
                                 : Status(Fail(line_, "expected JOINT, End Site or } (got \"" +
                                                          std::string(word) + "\")"));
      if (!s.ok()) return s;
    }
  }

  Status ParseMotion() {
    if (Status s = Expect("Frames:"); !s.ok()) return s;
    std::string_view token;
    int frames = -1;
    if (!Take(&token) ||
        std::from_chars(token.data(), token.data() + token.size(), frames).ec != std::errc() ||
        frames < 0) {
      return Fail(line_, "Frames: needs a whole number ≥ 0");
    }
    if (Status s = Expect("Frame"); !s.ok()) return s;
    if (Status s = Expect("Time:"); !s.ok()) return s;
    if (!Take(&token) || !ParseNumber(token, &bvh_.frame_time) || bvh_.frame_time <= 0) {
      return Fail(line_, "Frame Time: needs a number of seconds > 0");
    }
    // Values are collected as they are read, not allocated from "Frames:", which may be huge.
    std::vector<double> values;
    for (int f = 0; f < frames; ++f) {
      if (Status s = ParseFrame(f, frames, &values); !s.ok()) return s;
    }
    if (tokens_.Next(&token, &line_)) {
      return Fail(line_, "more frames than \"Frames: " + std::to_string(frames) + "\" says");
    }
    bvh_.frames =
        Eigen::Map<const decltype(bvh_.frames)>(values.data(), frames, bvh_.channel_count);
    return Status::Ok();
  }

  // Appends frame `f` of `frames` (channel_count values) to *values.
  Status ParseFrame(int f, int frames, std::vector<double>* values) {
    const int line = tokens_.PeekLine();
    std::string_view first;
    if (!Take(&first)) {
      return Fail(line_, "the file ends after " + std::to_string(f) + " of " +
                             std::to_string(frames) + " frames");
    }
    std::vector<std::string_view> tokens = {first};
    for (std::string_view v : tokens_.RestOfLine()) tokens.push_back(v);
    const std::string where = "frame " + std::to_string(f);
    if (static_cast<int>(tokens.size()) != bvh_.channel_count) {
      return Fail(line, where + " has " + std::to_string(tokens.size()) + " values, expected " +
                            std::to_string(bvh_.channel_count) + " (one per channel)");
    }
    for (int c = 0; c < bvh_.channel_count; ++c) {
      double value = 0;
      if (!ParseNumber(tokens[static_cast<size_t>(c)], &value)) {
        return Fail(line, where + ", value " + std::to_string(c) + ": not a finite number (\"" +
                              std::string(tokens[static_cast<size_t>(c)]) + "\")");
      }
      values->push_back(value);
    }
    return Status::Ok();
  }

  LineTokens tokens_;
  std::string_view file_;
  int line_ = 1;
  BvhFile bvh_;
  std::set<std::string> names_;
};

}  // namespace

Result<BvhFile> ParseBvh(std::string_view text, std::string_view file) {
  return BvhParser(text, file).Parse();
}

Result<BvhFile> ReadBvh(const std::string& path) {
  Result<std::string> text = ReadFileBytes(path);
  if (!text.ok()) return text.error();
  return ParseBvh(*text, BaseName(path));
}

Affine BvhLocalTransform(const BvhFile& bvh, int joint, int frame) {
  const BvhJoint& j = bvh.joints[static_cast<size_t>(joint)];
  Vec3 translation = j.offset;
  Mat3 rotation = Mat3::Identity();
  for (size_t k = 0; k < j.channels.size(); ++k) {
    const double value = bvh.frames(frame, j.first_channel + static_cast<int>(k));
    switch (j.channels[k]) {
      case BvhChannel::kXposition:
        translation.x() += value;
        break;
      case BvhChannel::kYposition:
        translation.y() += value;
        break;
      case BvhChannel::kZposition:
        translation.z() += value;
        break;
      case BvhChannel::kXrotation:
        rotation = rotation *
                   Eigen::AngleAxisd(value * kRadiansPerDegree, Vec3::UnitX()).toRotationMatrix();
        break;
      case BvhChannel::kYrotation:
        rotation = rotation *
                   Eigen::AngleAxisd(value * kRadiansPerDegree, Vec3::UnitY()).toRotationMatrix();
        break;
      case BvhChannel::kZrotation:
        rotation = rotation *
                   Eigen::AngleAxisd(value * kRadiansPerDegree, Vec3::UnitZ()).toRotationMatrix();
        break;
    }
  }
  Affine local = Affine::Identity();
  local.linear() = rotation;
  local.translation() = translation;
  return local;
}

}  // namespace marionette::io
