#include "core/io/eval_json_writer.h"

#include "core/io/json_writer.h"

namespace marionette::io {
namespace {

// The top 3 rows of `t`, row-major: 12 numbers.
void WriteTransform(const Affine& t, JsonWriter* json) {
  json->BeginArray();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) json->Number(t.matrix()(r, c));
  }
  json->EndArray();
}

// #V by 3 positions as one flat array x0, y0, z0, x1, ...
void WritePositions(const MatX3d& positions, JsonWriter* json) {
  json->BeginArray();
  for (Eigen::Index v = 0; v < positions.rows(); ++v) {
    for (int k = 0; k < 3; ++k) json->Number(positions(v, k));
  }
  json->EndArray();
}

void WriteBones(const EvalDocument& document, JsonWriter* json) {
  json->NewLine(1).Key("bones").BeginArray();
  for (const EvalBone& bone : document.bones) {
    json->BeginObject().Key("name").String(bone.name).Key("parent").Int(bone.parent).EndObject();
  }
  json->EndArray();
}

void WriteMeshes(const EvalDocument& document, JsonWriter* json) {
  json->NewLine(1).Key("meshes").BeginArray();
  for (const EvalMesh& mesh : document.meshes) {
    json->BeginObject().Key("name").String(mesh.name).Key("vertex_count").Int(mesh.vertex_count);
    if (mesh.node >= 0) json->Key("node").Int(mesh.node);
    if (mesh.primitive >= 0) json->Key("primitive").Int(mesh.primitive);
    json->EndObject();
  }
  json->EndArray();
}

void WriteSample(const EvalDocument& document, const EvalSample& sample, JsonWriter* json) {
  json->NewLine(2).BeginObject().Key("time");
  if (sample.rest) {
    json->Null();
  } else {
    json->Number(sample.time);
  }
  json->NewLine(3).Key("bone_transforms").BeginArray();
  for (size_t i = 0; i < sample.bone_transforms.size(); ++i) {
    if (i) json->NewLine(5);
    WriteTransform(sample.bone_transforms[i], json);
  }
  json->EndArray().NewLine(3).Key("tips").BeginArray();
  for (const Vec3& tip : sample.tips) json->Vec3(tip);
  json->EndArray();
  if (document.with_vertices) {
    json->NewLine(3).Key("positions").BeginArray();
    for (size_t m = 0; m < sample.positions.size(); ++m) {
      if (m) json->NewLine(5);
      WritePositions(sample.positions[m], json);
    }
    json->EndArray();
  }
  json->EndObject();
}

}  // namespace

void WriteEvalDescription(const EvalDocument& document, JsonWriter* json) {
  json->Key("format").String("marionette-eval").Key("version").Int(1);
  json->Key("input").String(document.input).Key("stride").Int(document.stride);
  WriteBones(document, json);
  WriteMeshes(document, json);
}

std::string WriteEvalJson(const EvalDocument& document) {
  JsonWriter json;
  json.BeginObject();
  WriteEvalDescription(document, &json);
  json.NewLine(1).Key("samples").BeginArray();
  for (const EvalSample& sample : document.samples) WriteSample(document, sample, &json);
  json.EndArray().EndObject();
  return json.Finish();
}

}  // namespace marionette::io
