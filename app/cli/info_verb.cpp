#include "app/cli/info_verb.h"

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "app/cli/gltf_input.h"
#include "app/cli/option_groups.h"
#include "core/base/error_location.h"
#include "core/edit/open_rig_file.h"
#include "core/io/file_kind.h"
#include "core/io/gltf_reader.h"

namespace marionette::cli {
namespace {

constexpr const char* kDescription =
    "Describes what a file holds.\n"
    "Bones and their limits, the mesh, skin weights, animation keys and IK handles.";

// "1 bone", "2 bones"; `plural` for irregular words ("vertices").
std::string Plural(int n, const char* word, const char* plural = nullptr) {
  if (n == 1) return "1 " + std::string(word);
  return std::to_string(n) + " " + (plural ? std::string(plural) : std::string(word) + "s");
}

// Limits at or beyond ±1e6 degrees (seed rigs use ±1e10) are printed as "free".
constexpr double kUnlimited = 1e6;

// "θ1 locked, θ2 −60..120°, θ3 locked" for one bone's limits.
std::string DescribeLimits(const rig::Bone& bone) {
  std::ostringstream out;
  for (int c = 0; c < 3; ++c) {
    if (c) out << ", ";
    out << "θ" << (c + 1) << " ";
    if (bone.xzx_min[c] <= -kUnlimited && bone.xzx_max[c] >= kUnlimited) {
      out << "free";
    } else if (bone.xzx_min[c] == bone.xzx_max[c]) {
      out << (bone.xzx_min[c] == 0 ? "locked" : "fixed at " + std::to_string(bone.xzx_min[c]));
    } else {
      out << bone.xzx_min[c] << ".." << bone.xzx_max[c] << "°";
    }
  }
  return out.str();
}

void DescribeWeights(const rig::Rig& rig, std::ostream& out) {
  if (!rig.has_mesh()) return;
  if (!rig.has_weights()) {
    out << "  weights: none (the mesh stays in its rest pose)\n";
    return;
  }
  int unweighted = 0;
  for (int v = 0; v < rig.weights.vertex_count(); ++v)
    unweighted += rig.weights.HeaviestBone(v) < 0;
  out << "  weights: up to " << Plural(rig.weights.max_influences(), "influence") << " per vertex, "
      << Plural(unweighted, "vertex", "vertices") << " without weight\n";
}

void DescribeBones(const io::RigFile& input, std::ostream& out) {
  const rig::Skeleton& s = input.rig.skeleton;
  out << "  bones:\n";
  for (int i = 0; i < s.size(); ++i) {
    const rig::Bone& b = s.bone(i);
    out << "    " << i << " " << b.name << "  parent "
        << (b.parent < 0 ? std::string("none") : s.bone(b.parent).name) << ", length " << b.length
        << ", " << DescribeLimits(b) << "\n";
  }
}

// "hand.L (chain 3)", "foot.L (planted, chain 2)", "bone_4 (pinned, position only)".
std::string HandleText(const rig::Skeleton& s, const rig::IkHandleSetup& h) {
  std::vector<std::string> notes;
  if (h.pinned) notes.push_back(h.position_only ? "pinned, position only" : "planted");
  if (h.chain > 0) notes.push_back("chain " + std::to_string(h.chain));
  std::string text = s.bone(h.bone).name;
  for (size_t i = 0; i < notes.size(); ++i) text += (i == 0 ? " (" : ", ") + notes[i];
  return notes.empty() ? text : text + ")";
}

void Describe(const io::RigFile& input, std::ostream& out) {
  const rig::Rig& rig = input.rig;
  const rig::Skeleton& s = rig.skeleton;
  int roots = 0;
  for (const rig::Bone& b : s.bones()) roots += b.parent < 0;
  out << BaseName(input.path) << ": " << io::RigFileKindName(input.kind) << " \"" << rig.name
      << "\"\n";
  out << "  skeleton: " << Plural(s.size(), "bone") << " (" << Plural(roots, "root")
      << "), rest size " << s.RestSize() << "\n";
  if (rig.has_mesh()) {
    out << "  mesh: " << Plural(rig.mesh.vertex_count(), "vertex", "vertices") << ", "
        << Plural(rig.mesh.triangle_count(), "triangle") << "\n";
  } else {
    out << "  mesh: none\n";
  }
  DescribeWeights(rig, out);
  if (input.kind == io::RigFileKind::kGltf) {
    out << "  skin: " << input.skin_index << " \"" << input.skin_name << "\"\n";
  }
  if (input.clips.size() > 1) {
    out << "  clips: " << input.clips.size() << " (";
    for (size_t c = 0; c < input.clips.size(); ++c) {
      out << (c ? ", " : "") << c << " \"" << input.clips[c].name << "\"";
    }
    out << "), clip " << input.clip_index << " below\n";
  }
  const animation::Clip& clip = input.clip;
  out << "  animation: " << Plural(static_cast<int>(clip.tracks.size()), "track") << ", "
      << Plural(clip.KeyCount(), "key");
  if (clip.KeyCount() > 0) out << ", " << clip.StartTime() << " s to " << clip.EndTime() << " s";
  if (!clip.root_translation.empty()) {
    out << ", root translation " << Plural(static_cast<int>(clip.root_translation.size()), "key");
  }
  for (const auto& [tracks, what] : {std::pair{&clip.translations, "translation track"},
                                     std::pair{&clip.scales, "scale track"}}) {
    if (tracks->empty()) continue;
    int keys = 0;
    for (const animation::VectorTrack& track : *tracks) keys += static_cast<int>(track.keys.size());
    out << ", " << Plural(static_cast<int>(tracks->size()), what) << " (" << Plural(keys, "key")
        << ")";
  }
  if (input.range) {
    out << "\n  frames: " << input.range->start_frame << " to " << input.range->end_frame << " at "
        << input.range->fps << " fps";
  }
  out << "\n  IK handles:";
  if (input.ik_handles.empty()) out << " none";
  for (const rig::IkHandleSetup& h : input.ik_handles) out << " " << HandleText(s, h);
  out << "\n";
  DescribeBones(input, out);
}

// INPUT, and the clip and skin to describe it with: a glTF file is described as glTF unless one
// of them is given, and then as the rig they make.
struct InfoOptions {
  std::string input;
  io::RigFileChoice choice;
};

int RunInfo(const InfoOptions& options) {
  const std::string& path = options.input;
  if (io::IsGltfPath(path) && options.choice.clip.empty() && options.choice.skin.empty()) {
    Result<io::GltfScene> scene = io::ReadGltf(path);
    if (!scene.ok()) return ReportError("info", scene.error().message);
    std::cout << DescribeGltf(*scene, BaseName(path));
    return kExitOk;
  }
  Result<io::RigFile> input =
      edit::OpenRigFile(path, {.automatic_weights = true, .choice = options.choice});
  if (!input.ok()) return ReportError("info", input.error().message);
  for (const std::string& warning : input->warnings) Warn(warning);
  Describe(*input, std::cout);
  return kExitOk;
}

void AddInfoOptions(CLI::App* verb, InfoOptions* options) {
  AddInput(verb, &options->input, "a seed rig, BVH, glTF or keyframe file");
  AddClip(verb, &options->choice.clip);
  AddSkin(verb, &options->choice.skin);
}

}  // namespace

Verb AddInfoVerb(CLI::App* root) {
  return MakeVerb<InfoOptions>(root, "info", kDescription, AddInfoOptions, nullptr, RunInfo,
                               "Exit codes: 0 success, 2 bad usage or bad input.");
}

}  // namespace marionette::cli
