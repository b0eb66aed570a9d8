#include "core/edit/open_document.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/edit/open_rig_file.h"
#include "core/gltf/rig_gltf_scene.h"
#include "core/io/gltf_writer.h"
#include "core/io/keyframe_file.h"

namespace marionette::edit {

animation::TimeRange ClipRange(const animation::Clip& clip, double fps) {
  animation::TimeRange range;
  range.fps = fps;
  range.start_frame = 0;
  range.end_frame =
      clip.KeyCount() > 0 ? static_cast<int>(std::ceil(clip.EndTime() * fps - 1e-9)) : 48;
  return range;
}

std::unique_ptr<Document> DocumentFromRigFile(io::RigFile file, std::vector<Vec3> pose_override) {
  DocumentState state;
  state.pose_override = std::move(pose_override);
  state.clip = std::move(file.clip);
  state.range = file.range ? *file.range : ClipRange(state.clip, 24.0);
  state.handles = std::move(file.ik_handles);
  DocumentSource source{file.skin_index, file.skin_name,
                        file.rig_clips.empty() ? file.clips : file.rig_clips};
  if (file.clips.size() > 1) {
    state.clips = std::move(file.clips);
    state.clip_index = file.clip_index;
    state.clips[static_cast<size_t>(state.clip_index)] = animation::Clip{};
  }
  return std::make_unique<Document>(std::move(file.rig), std::move(state), file.path, file.rig_path,
                                    std::move(source));
}

Status SaveDocument(const Document& document, const std::string& path) {
  io::KeyframeDocument keys;
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path();
  keys.rig_path =
      std::filesystem::absolute(document.rig_path()).lexically_relative(folder).generic_string();
  keys.range = document.state().range;
  keys.clip = document.state().clip;
  keys.handles = document.state().handles;
  const DocumentSource& source = document.source();
  const std::vector<animation::Clip> clips = document.AllClips();
  if (source.clips.size() > 1 || !source.skin_name.empty() || source.skin_index > 0) {
    keys.clip_choice = io::KeyframeChoice{document.state().clip_index, keys.clip.name};
    keys.skin_choice = io::KeyframeChoice{source.skin_index, source.skin_name};
  }
  for (size_t c = 0; c < clips.size() && clips.size() == source.clips.size(); ++c) {
    if (static_cast<int>(c) != document.state().clip_index && clips[c] != source.clips[c]) {
      keys.other_clips.emplace_back(static_cast<int>(c), clips[c]);
    }
  }
  return io::SaveKeyframeFile(path, keys, document.rig().skeleton);
}

namespace {

// The document as a glTF scene, every clip an animation, baked by `bake`; *clips and *ranges
// get the clips and their ranges, in the scene's order of animations.
io::GltfScene DocumentScene(const Document& document, const gltf::BakeOptions& bake,
                            std::vector<animation::Clip>* clips,
                            std::vector<animation::TimeRange>* ranges) {
  const DocumentState& state = document.state();
  const std::vector<animation::Clip> all = document.AllClips();
  io::GltfScene scene = gltf::RigGltfScene(document.rig(), {}, state.range);
  for (size_t c = 0; c < all.size(); ++c) {
    const bool edited = static_cast<int>(c) == state.clip_index || all.size() == 1;
    const animation::TimeRange range = edited ? state.range : ClipRange(all[c], state.range.fps);
    const size_t before = scene.animations.size();
    gltf::AddClipAnimation(document.rig(), all[c], range, &scene, bake);
    if (scene.animations.size() == before) continue;
    clips->push_back(all[c]);
    ranges->push_back(range);
  }
  return scene;
}

int KeyCount(const io::GltfScene& scene) {
  int keys = 0;
  for (const io::GltfAnimation& a : scene.animations) {
    for (const io::GltfChannel& c : a.channels) keys += static_cast<int>(c.times.size());
  }
  return keys;
}

// The worst bone error of each animation at 8 times inside every frame of its range.
double WorstError(const Document& document, const io::GltfScene& scene,
                  const std::vector<animation::Clip>& clips,
                  const std::vector<animation::TimeRange>& ranges) {
  double worst = 0;
  for (size_t a = 0; a < clips.size(); ++a) {
    std::vector<double> times;
    const animation::TimeRange& r = ranges[a];
    for (int f = std::max(0, r.start_frame); f <= r.end_frame; ++f) {
      for (int k = 0; k < (f < r.end_frame ? 8 : 1); ++k) times.push_back((f + k / 8.0) / r.fps);
    }
    worst = std::max(worst, gltf::ExportedBoneError(document.rig(), clips[a], scene,
                                                    static_cast<int>(a), times));
  }
  return worst;
}

}  // namespace

std::string DescribeExport(const ExportReport& report) {
  char text[160];
  std::snprintf(text, sizeof text,
                "%d keys (a bake at every frame: %d), worst error %.3g (tolerance %.3g)",
                report.keys, report.frame_keys, report.worst, report.tolerance);
  return text;
}

Status ExportDocument(const Document& document, const std::string& path,
                      std::optional<double> tolerance, ExportReport* report) {
  // Below float32's resolution (1e-7 of the size) no file can do better: such a tolerance is
  // raised to it, which also bounds the keys.
  const double size = document.rig().skeleton.RestSize();
  const double t =
      tolerance ? (*tolerance > 0 ? std::max(*tolerance, 1e-7 * size) : 0.0) : 1e-5 * size;
  gltf::BakeOptions bake;
  if (t > 0) bake.tolerance = t;
  int frame_keys = 0;
  bake.frame_keys = &frame_keys;
  std::vector<animation::Clip> clips;
  std::vector<animation::TimeRange> ranges;
  const io::GltfScene scene = DocumentScene(document, bake, &clips, &ranges);
  const Status written = io::WriteGltf(scene, path);
  if (!written.ok() || report == nullptr) return written;
  report->keys = KeyCount(scene);
  report->frame_keys = frame_keys;
  report->worst = WorstError(document, scene, clips, ranges);
  report->tolerance = t;
  return written;
}

Result<OpenedDocument> OpenDocument(const std::string& path, const io::RigFileChoice& choice) {
  Result<io::RigFile> file = OpenRigFile(path, {.automatic_weights = true, .choice = choice});
  if (!file.ok()) return file.error();
  OpenedDocument opened;
  opened.warnings = std::move(file->warnings);
  opened.document = DocumentFromRigFile(std::move(file).value());
  return opened;
}

}  // namespace marionette::edit
