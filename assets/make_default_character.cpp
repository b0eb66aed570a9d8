// marionette_make_character OUT_DIR [CELL_METRES]: writes the default character
// (character::MakeDefaultCharacter, its skin meshed on a grid of CELL_METRES, by default
// character::kDefaultCellSize) as files the editor and the verbs open:
//   OUT_DIR/default_character.json, .ply, .dmat   the rig (seed rig format: bones, skin, weights)
//   OUT_DIR/wave.keys.json                        the demo clip and IK handles (keyframe file)
// The build runs it (target marionette_default_character); the output is deterministic. A finer
// cell makes a denser character for benchmarks: 0.0093 m gives about 100k vertices.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "core/character/default_character.h"
#include "core/io/keyframe_file.h"
#include "core/io/seed_rig_writer.h"

namespace {

using namespace marionette;

constexpr const char* kRigFile = "default_character.json";
constexpr const char* kKeysFile = "wave.keys.json";

int Fail(const std::string& message) {
  std::fprintf(stderr, "marionette_make_character: %s\n", message.c_str());
  return 1;
}

io::KeyframeDocument WaveDocument(const character::DefaultCharacter& character) {
  io::KeyframeDocument document;
  document.rig_path = kRigFile;
  document.range.fps = 24;
  document.range.start_frame = 0;
  document.range.end_frame = static_cast<int>(character.clip.EndTime() * document.range.fps + 0.5);
  document.clip = character.clip;
  document.handles = character.handles;
  return document;
}

}  // namespace

int main(int argc, char** argv) {
  double cell = character::kDefaultCellSize;
  if (argc == 3) {
    char* end = nullptr;
    cell = std::strtod(argv[2], &end);
    if (end == argv[2] || *end != '\0' || !(cell >= 0.002 && cell <= 0.1)) {
      return Fail(std::string("CELL_METRES '") + argv[2] +
                  "': expected a number from 0.002 to 0.1");
    }
  }
  if (argc != 2 && argc != 3) {
    std::fprintf(stderr, "usage: marionette_make_character OUT_DIR [CELL_METRES]\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error) return Fail(out.string() + ": cannot create the folder: " + error.message());
  const auto start = std::chrono::steady_clock::now();
  auto character = character::MakeDefaultCharacter(cell);
  if (!character.ok()) return Fail(character.error().message);
  std::vector<int> handle_bones;
  for (const rig::IkHandleSetup& handle : character->handles) handle_bones.push_back(handle.bone);
  if (Status s = io::WriteSeedRig(character->rig, handle_bones, (out / kRigFile).string());
      !s.ok()) {
    return Fail(s.error().message);
  }
  const std::string keys = (out / kKeysFile).string();
  if (Status s = io::SaveKeyframeFile(keys, WaveDocument(*character), character->rig.skeleton);
      !s.ok()) {
    return Fail(s.error().message);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("default character: %d bones, %d vertices, %d triangles, %d keys -> %s (%.1f s)\n",
              character->rig.skeleton.size(), character->rig.mesh.vertex_count(),
              character->rig.mesh.triangle_count(), character->clip.KeyCount(), keys.c_str(),
              seconds);
  return 0;
}
