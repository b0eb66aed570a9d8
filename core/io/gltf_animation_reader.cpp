#include "core/io/gltf_animation_reader.h"

#include <optional>
#include <set>
#include <string>
#include <utility>

#include "core/base/error_location.h"
#include "core/io/gltf_accessor_reader.h"
#include "core/io/gltf_place.h"

namespace marionette::io {
namespace {

std::optional<GltfPath> ParsePath(const std::string& path) {
  for (GltfPath p : {GltfPath::kTranslation, GltfPath::kRotation, GltfPath::kScale}) {
    if (path == GltfPathName(p)) return p;
  }
  return std::nullopt;
}

std::optional<GltfInterpolation> ParseInterpolation(const std::string& interpolation) {
  for (GltfInterpolation i :
       {GltfInterpolation::kStep, GltfInterpolation::kLinear, GltfInterpolation::kCubicSpline}) {
    if (interpolation == GltfInterpolationName(i)) return i;
  }
  return std::nullopt;
}

// One animation being read, and where it is for error messages.
struct AnimationSource {
  const tinygltf::Model& model;
  const tinygltf::Animation& animation;
  std::string place;  // `animations[0] ("Walk")`
  std::string_view file;
};

Status ReadTimes(const AnimationSource& source, int input, const std::string& place,
                 GltfChannel* channel) {
  const GltfAccessorUse use{place + ".input", TINYGLTF_TYPE_SCALAR, GltfStorage::kFloat};
  const Result<GltfAccessorValues> times = ReadGltfAccessor(source.model, input, use, source.file);
  if (!times.ok()) return times.error();
  const std::string at = use.place + ": " + GltfPlace("accessors", static_cast<size_t>(input));
  const std::vector<double>& t = times->values;
  if (t[0] < 0) {
    return MakeError(source.file, at, "element 0 is " + GltfNumber(t[0]) + " s, before 0");
  }
  for (size_t k = 1; k < t.size(); ++k) {
    if (!(t[k] > t[k - 1])) {
      return MakeError(source.file, at,
                       "times do not increase: element " + std::to_string(k) + " (" +
                           GltfNumber(t[k]) + " s) after " + GltfNumber(t[k - 1]) + " s");
    }
  }
  channel->times = t;
  return Status::Ok();
}

Status ReadValues(const AnimationSource& source, int output, const std::string& place,
                  GltfChannel* channel) {
  const bool rotation = channel->path == GltfPath::kRotation;
  const GltfAccessorUse use{
      place + ".output", rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3,
      rotation ? GltfStorage::kFloatOrNormalizedAnyInteger : GltfStorage::kFloat};
  const Result<GltfAccessorValues> values =
      ReadGltfAccessor(source.model, output, use, source.file);
  if (!values.ok()) return values.error();
  const bool cubic = channel->interpolation == GltfInterpolation::kCubicSpline;
  const size_t expected = channel->times.size() * (cubic ? 3 : 1);
  if (values->count != expected) {
    return MakeError(
        source.file, use.place + ": " + GltfPlace("accessors", static_cast<size_t>(output)),
        "count " + std::to_string(values->count) + ", expected " + std::to_string(expected) +
            (cubic ? " (3 per key for CUBICSPLINE)" : " (one per key)"));
  }
  channel->values =
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          values->values.data(), static_cast<Eigen::Index>(values->count), values->components);
  return Status::Ok();
}

Status ReadSampler(const AnimationSource& source, int index, GltfChannel* channel) {
  const tinygltf::AnimationSampler& sampler = source.animation.samplers[static_cast<size_t>(index)];
  const std::string place = source.place + ".samplers[" + std::to_string(index) + "]";
  const std::optional<GltfInterpolation> interpolation = ParseInterpolation(sampler.interpolation);
  if (!interpolation) {
    return MakeError(
        source.file, place,
        "interpolation '" + sampler.interpolation + "' is not STEP, LINEAR or CUBICSPLINE");
  }
  channel->interpolation = *interpolation;
  const Status times = ReadTimes(source, sampler.input, place, channel);
  if (!times.ok()) return times;
  return ReadValues(source, sampler.output, place, channel);
}

// The channel, or nullopt for a "weights" channel.
Result<std::optional<GltfChannel>> ReadChannel(const AnimationSource& source, size_t index) {
  const tinygltf::AnimationChannel& channel = source.animation.channels[index];
  const std::string place = source.place + ".channels[" + std::to_string(index) + "]";
  if (!GltfIndexValid(channel.sampler, source.animation.samplers.size())) {
    return MakeError(
        source.file, place,
        GltfIndexProblem("sampler", channel.sampler, source.animation.samplers.size()));
  }
  if (!GltfIndexValid(channel.target_node, source.model.nodes.size())) {
    return MakeError(source.file, place + ".target",
                     GltfIndexProblem("node", channel.target_node, source.model.nodes.size()));
  }
  if (channel.target_path == "weights") return std::optional<GltfChannel>();
  const std::optional<GltfPath> path = ParsePath(channel.target_path);
  if (!path) {
    return MakeError(
        source.file, place + ".target",
        "path '" + channel.target_path + "' is not translation, rotation, scale or weights");
  }
  if (!source.model.nodes[static_cast<size_t>(channel.target_node)].matrix.empty()) {
    return MakeError(source.file, place,
                     "targets " + GltfPlace("nodes", static_cast<size_t>(channel.target_node)) +
                         ", which has a matrix (an animated node needs translation, rotation, "
                         "scale)");
  }
  GltfChannel read;
  read.node = channel.target_node;
  read.path = *path;
  const Status sampler = ReadSampler(source, channel.sampler, &read);
  if (!sampler.ok()) return sampler.error();
  return std::optional<GltfChannel>(std::move(read));
}

Result<GltfAnimation> ReadAnimation(const AnimationSource& source) {
  GltfAnimation animation;
  animation.name = source.animation.name;
  std::set<std::pair<int, std::string>> targets;
  for (size_t c = 0; c < source.animation.channels.size(); ++c) {
    Result<std::optional<GltfChannel>> channel = ReadChannel(source, c);
    if (!channel.ok()) return channel.error();
    const tinygltf::AnimationChannel& target = source.animation.channels[c];
    if (!targets.insert({target.target_node, target.target_path}).second) {
      return MakeError(source.file, source.place + ".channels[" + std::to_string(c) + "]",
                       GltfPlace("nodes", static_cast<size_t>(target.target_node)) + " " +
                           target.target_path + " is the target of an earlier channel too");
    }
    if (channel->has_value()) animation.channels.push_back(std::move(**channel));
  }
  return animation;
}

}  // namespace

Result<std::vector<GltfAnimation>> ReadGltfAnimations(const tinygltf::Model& model,
                                                      std::string_view file) {
  std::vector<GltfAnimation> animations;
  animations.reserve(model.animations.size());
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const AnimationSource source{model, model.animations[a],
                                 GltfPlace("animations", a, model.animations[a].name), file};
    Result<GltfAnimation> animation = ReadAnimation(source);
    if (!animation.ok()) return animation.error();
    animations.push_back(std::move(animation).value());
  }
  return animations;
}

}  // namespace marionette::io
