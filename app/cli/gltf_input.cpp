#include "app/cli/gltf_input.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "app/cli/cli_args.h"
#include "core/gltf/gltf_frame_source.h"
#include "core/io/rig_file.h"

namespace marionette::cli {
namespace {

// First and last key time over an animation's channels (0, 0 without keys).
std::pair<double, double> TimeSpan(const io::GltfAnimation& animation) {
  double first = 1e300, last = -1e300;
  for (const io::GltfChannel& c : animation.channels) {
    if (c.times.empty()) continue;
    first = std::min(first, c.times.front());
    last = std::max(last, c.times.back());
  }
  return first > last ? std::make_pair(0.0, 0.0) : std::make_pair(first, last);
}

void DescribeMeshes(const io::GltfScene& scene, std::ostream& out) {
  int primitives = 0, vertices = 0, triangles = 0;
  for (const io::GltfMesh& mesh : scene.meshes) {
    for (const io::GltfPrimitive& p : mesh.primitives) {
      ++primitives;
      vertices += static_cast<int>(p.positions.rows());
      triangles += static_cast<int>(p.triangles.rows());
    }
  }
  out << "  meshes: " << scene.meshes.size() << " (" << primitives << " primitives, " << vertices
      << " vertices, " << triangles << " triangles)\n";
}

}  // namespace

Result<int> ResolveClip(const io::GltfScene& scene, const std::string& clip,
                        const std::string& file) {
  if (clip.empty()) return scene.animations.empty() ? -1 : 0;
  std::vector<std::string> names;
  for (const io::GltfAnimation& a : scene.animations) names.push_back(a.name);
  return io::ChooseByIndexOrName("clip", clip, names, file);
}

std::string DescribeGltf(const io::GltfScene& scene, const std::string& file) {
  std::ostringstream out;
  out << file << ": glTF 2.0\n";
  out << "  nodes: " << scene.nodes.size() << " (" << scene.scene_roots.size()
      << " roots in the scene)\n";
  DescribeMeshes(scene, out);
  out << "  skins: " << scene.skins.size();
  for (size_t s = 0; s < scene.skins.size(); ++s) {
    out << (s ? ", " : " (") << scene.skins[s].joints.size() << " joints";
  }
  out << (scene.skins.empty() ? "\n" : ")\n");
  out << "  animations: " << scene.animations.size() << "\n";
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    const auto [first, last] = TimeSpan(scene.animations[a]);
    out << "    " << a << " \"" << scene.animations[a].name
        << "\": " << scene.animations[a].channels.size() << " channels, " << first << " s to "
        << last << " s\n";
  }
  const std::vector<int> joints = gltf::JointNodes(scene);
  out << "  joints (bones of eval):\n";
  for (size_t j = 0; j < joints.size(); ++j) {
    out << "    " << j << " " << scene.nodes[static_cast<size_t>(joints[j])].name << "  node "
        << joints[j] << "\n";
  }
  return out.str();
}

}  // namespace marionette::cli
