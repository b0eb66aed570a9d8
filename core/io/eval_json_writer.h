// The `marionette eval` output document, version 1 (DESIGN §5).
#pragma once

#include <string>
#include <vector>

#include "core/base/math_types.h"

namespace marionette::io {

struct EvalBone {
  std::string name;
  int parent = -1;
};

struct EvalMesh {
  std::string name;
  int vertex_count = 0;  // vertices of the mesh (before --stride)
  int node = -1;         // glTF node index; -1 (not written) for other inputs
  int primitive = -1;    // glTF primitive index; -1 (not written) for other inputs
};

struct EvalSample {
  double time = 0.0;              // seconds; written as null for the rest pose
  bool rest = false;              // true when no time was asked for
  AffineList bone_transforms;     // #bones, rest -> posed space (T_i)
  std::vector<Vec3> tips;         // #bones, posed space
  std::vector<MatX3d> positions;  // per mesh: #written vertices by 3, posed (world) space
};

struct EvalDocument {
  std::string input;  // file name of the input
  int stride = 1;     // every stride-th vertex is written
  bool with_vertices = true;
  std::vector<EvalBone> bones;
  std::vector<EvalMesh> meshes;
  std::vector<EvalSample> samples;
};

class JsonWriter;

// The members that describe the document, written into an open object: format, version, input,
// stride, bones and meshes (the JSON document and the binary formats' headers share them).
void WriteEvalDescription(const EvalDocument& document, JsonWriter* json);

// The JSON text: {"format": "marionette-eval", "version": 1, ...}, numbers with 17 significant
// digits, bone transforms as 12 numbers (3x4 row-major). Ends with a newline.
std::string WriteEvalJson(const EvalDocument& document);

}  // namespace marionette::io
