#include "core/io/eval_binary_writer.h"

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/io/json_writer.h"
#include "core/io/npy_writer.h"
#include "core/io/zip_writer.h"

namespace marionette::io {
namespace {

struct Array {
  std::string name;
  std::vector<std::int64_t> shape;
  std::vector<double> values;  // C order
};

std::int64_t Size(size_t n) { return static_cast<std::int64_t>(n); }

std::vector<Array> ArraysOf(const EvalDocument& d) {
  const size_t samples = d.samples.size(), bones = d.bones.size();
  Array times{"times", {Size(samples)}, {}};
  Array transforms{"bone_transforms", {Size(samples), Size(bones), 3, 4}, {}};
  Array tips{"tips", {Size(samples), Size(bones), 3}, {}};
  for (const EvalSample& s : d.samples) {
    times.values.push_back(s.rest ? std::numeric_limits<double>::quiet_NaN() : s.time);
    for (const Affine& t : s.bone_transforms) {
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) transforms.values.push_back(t.matrix()(r, c));
      }
    }
    for (const Vec3& tip : s.tips)
      tips.values.insert(tips.values.end(), {tip.x(), tip.y(), tip.z()});
  }
  std::vector<Array> arrays = {std::move(times), std::move(transforms), std::move(tips)};
  if (!d.with_vertices) return arrays;
  for (size_t m = 0; m < d.meshes.size(); ++m) {
    const Eigen::Index rows = samples > 0 ? d.samples[0].positions[m].rows() : 0;
    Array p{"positions_" + std::to_string(m), {Size(samples), rows, 3}, {}};
    for (const EvalSample& s : d.samples) {
      const MatX3d& positions = s.positions[m];
      p.values.insert(p.values.end(), positions.data(), positions.data() + positions.size());
    }
    arrays.push_back(std::move(p));
  }
  return arrays;
}

// The values as little-endian float32 or float64 bytes (the machines built for are
// little-endian: x86-64 and AArch64).
std::string Bytes(const std::vector<double>& values, EvalDtype dtype) {
  std::string out;
  if (dtype == EvalDtype::kFloat64) {
    out.resize(values.size() * sizeof(double));
    std::memcpy(out.data(), values.data(), out.size());
    return out;
  }
  out.resize(values.size() * sizeof(float));
  for (size_t i = 0; i < values.size(); ++i) {
    const float f = static_cast<float>(values[i]);
    std::memcpy(out.data() + i * sizeof(float), &f, sizeof(float));
  }
  return out;
}

size_t ItemSize(EvalDtype dtype) { return dtype == EvalDtype::kFloat64 ? 8 : 4; }

// The header: the description, dtype and the arrays; with offsets for raw (data_offset is
// written by the caller once the header's length is known, so it is left out here).
void WriteHeader(const EvalDocument& d, EvalDtype dtype, const std::vector<Array>& arrays,
                 bool offsets, JsonWriter* json) {
  json->BeginObject();
  WriteEvalDescription(d, json);
  json->NewLine(1).Key("dtype").String(dtype == EvalDtype::kFloat64 ? "float64" : "float32");
  json->NewLine(1).Key("arrays").BeginArray();
  size_t offset = 0;
  for (const Array& a : arrays) {
    json->NewLine(2).BeginObject().Key("name").String(a.name).Key("shape").BeginArray();
    for (std::int64_t n : a.shape) json->Int(n);
    json->EndArray();
    if (offsets) {
      const size_t bytes = a.values.size() * ItemSize(dtype);
      json->Key("offset").Int(Size(offset)).Key("bytes").Int(Size(bytes));
      offset += bytes;
    }
    json->EndObject();
  }
  json->EndArray();
}

// `text` without its line breaks and their indentation (JSON strings hold no raw line break).
std::string OneLine(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\n') {
      out += text[i];
      continue;
    }
    while (i + 1 < text.size() && text[i + 1] == ' ') ++i;
  }
  return out;
}

}  // namespace

Result<std::string> WriteEvalNpz(const EvalDocument& document, EvalDtype dtype) {
  const std::vector<Array> arrays = ArraysOf(document);
  std::vector<ZipMember> members;
  const char* descr = dtype == EvalDtype::kFloat64 ? "<f8" : "<f4";
  for (const Array& a : arrays) {
    members.push_back({a.name + ".npy", WriteNpy(descr, a.shape, Bytes(a.values, dtype))});
  }
  JsonWriter header;
  WriteHeader(document, dtype, arrays, false, &header);
  header.EndObject();
  members.push_back({"header.json", header.Finish()});
  return WriteZipStored(members);
}

std::string WriteEvalRaw(const EvalDocument& document, EvalDtype dtype) {
  const std::vector<Array> arrays = ArraysOf(document);
  // data_offset is the header line's own padded length: the first multiple of 64 that holds it.
  std::string line;
  for (size_t width = 64;; width += 64) {
    JsonWriter json;
    WriteHeader(document, dtype, arrays, true, &json);
    line = OneLine(json.Key("data_offset").Int(Size(width)).EndObject().Finish());
    if (line.size() + 1 > width) continue;
    line += std::string(width - line.size() - 1, ' ') + "\n";
    break;
  }
  for (const Array& a : arrays) line += Bytes(a.values, dtype);
  return line;
}

}  // namespace marionette::io
