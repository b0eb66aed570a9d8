#include "core/io/eval_json_writer.h"

#include <cstdio>

#include "core/base/format_number.h"

namespace marionette::io {
namespace {

void AppendTransform(const Affine& t, std::string* out) {
  out->push_back('[');
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      if (r || c) out->append(", ");
      AppendNumber(t.matrix()(r, c), out);
    }
  }
  out->push_back(']');
}

void AppendPositions(const MatX3d& positions, std::string* out) {
  out->push_back('[');
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    for (int k = 0; k < 3; ++k) {
      if (v || k) out->append(", ");
      AppendNumber(positions(v, k), out);
    }
  }
  out->push_back(']');
}

void AppendBones(const EvalDocument& document, std::string* out) {
  out->append(" \"bones\": [");
  for (size_t i = 0; i < document.bones.size(); ++i) {
    if (i) out->append(", ");
    out->append("{\"name\": " + JsonString(document.bones[i].name) +
                ", \"parent\": " + std::to_string(document.bones[i].parent) + "}");
  }
  out->append("],\n");
}

void AppendMeshes(const EvalDocument& document, std::string* out) {
  out->append(" \"meshes\": [");
  for (size_t i = 0; i < document.meshes.size(); ++i) {
    const EvalMesh& mesh = document.meshes[i];
    if (i) out->append(", ");
    out->append("{\"name\": " + JsonString(mesh.name) +
                ", \"vertex_count\": " + std::to_string(mesh.vertex_count));
    if (mesh.node >= 0) out->append(", \"node\": " + std::to_string(mesh.node));
    if (mesh.primitive >= 0) out->append(", \"primitive\": " + std::to_string(mesh.primitive));
    out->push_back('}');
  }
  out->append("],\n");
}

void AppendSample(const EvalDocument& document, const EvalSample& sample, std::string* out) {
  out->append("  {\"time\": ");
  if (sample.rest) {
    out->append("null");
  } else {
    AppendNumber(sample.time, out);
  }
  out->append(",\n   \"bone_transforms\": [");
  for (size_t i = 0; i < sample.bone_transforms.size(); ++i) {
    if (i) out->append(",\n     ");
    AppendTransform(sample.bone_transforms[i], out);
  }
  out->append("],\n   \"tips\": [");
  for (size_t i = 0; i < sample.tips.size(); ++i) {
    if (i) out->append(", ");
    AppendJsonVec3(sample.tips[i], out);
  }
  out->append("]");
  if (document.with_vertices) {
    out->append(",\n   \"positions\": [");
    for (size_t m = 0; m < sample.positions.size(); ++m) {
      if (m) out->append(",\n     ");
      AppendPositions(sample.positions[m], out);
    }
    out->append("]");
  }
  out->append("}");
}

}  // namespace

void AppendJsonVec3(const Vec3& v, std::string* out) {
  out->push_back('[');
  for (int k = 0; k < 3; ++k) {
    if (k) out->append(", ");
    AppendNumber(v[k], out);
  }
  out->push_back(']');
}

std::string JsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out.push_back('\\');
      out.push_back(c);
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
      out.append(buffer);
    } else {
      out.push_back(c);
    }
  }
  out.push_back('"');
  return out;
}

std::string WriteEvalJson(const EvalDocument& document) {
  std::string out =
      "{\"format\": \"marionette-eval\", \"version\": 1, \"input\": " + JsonString(document.input) +
      ", \"stride\": " + std::to_string(document.stride) + ",\n";
  AppendBones(document, &out);
  AppendMeshes(document, &out);
  out.append(" \"samples\": [\n");
  for (size_t s = 0; s < document.samples.size(); ++s) {
    if (s) out.append(",\n");
    AppendSample(document, document.samples[s], &out);
  }
  out.append("]}\n");
  return out;
}

}  // namespace marionette::io
