#include "core/io/ply_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "core/base/error_location.h"
#include "core/io/ply_data_reader.h"
#include "core/io/ply_header.h"
#include "core/io/read_file_bytes.h"

namespace marionette::io {
namespace {

// Where the mesh data lives in the file's elements (property indices within their element).
struct MeshLayout {
  int vertex_element = -1;
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};  // all -1 unless nx, ny and nz are all present
  int face_element = -1;
  int face_indices = -1;
};

// What has been read so far.
struct MeshData {
  std::vector<double> xyz;      // #V by 3, row-major
  std::vector<double> normals;  // #V by 3, row-major, empty without normals in the file
  std::vector<int> triangles;   // #F by 3, row-major
};

std::string ElementPlace(const PlyElement& element) {
  return "line " + std::to_string(element.line);
}

// The index of scalar property `name` of `element` in *index; "" or the problem.
std::string FindScalar(const PlyElement& element, std::string_view name, bool required,
                       int* index) {
  *index = element.FindProperty(name);
  if (*index < 0) {
    return required ? "element '" + element.name + "' has no property '" + std::string(name) + "'"
                    : std::string();
  }
  if (element.properties[static_cast<size_t>(*index)].is_list) {
    return "property '" + std::string(name) + "' must be a scalar, not a list";
  }
  return {};
}

std::string FindVertexLayout(const PlyElement& vertex, MeshLayout* layout) {
  static constexpr const char* kXyz[3] = {"x", "y", "z"};
  static constexpr const char* kNormal[3] = {"nx", "ny", "nz"};
  for (int k = 0; k < 3; ++k) {
    std::string problem = FindScalar(vertex, kXyz[k], true, &layout->xyz[k]);
    if (!problem.empty()) return problem;
    problem = FindScalar(vertex, kNormal[k], false, &layout->normal[k]);
    if (!problem.empty()) return problem;
  }
  if (std::count(layout->normal, layout->normal + 3, -1) > 0) std::fill_n(layout->normal, 3, -1);
  return {};
}

std::string FindFaceLayout(const PlyElement& face, MeshLayout* layout) {
  layout->face_indices = face.FindProperty("vertex_indices");
  if (layout->face_indices < 0) layout->face_indices = face.FindProperty("vertex_index");
  if (layout->face_indices < 0) return "element 'face' has no list property 'vertex_indices'";
  const PlyProperty& property = face.properties[static_cast<size_t>(layout->face_indices)];
  if (!property.is_list) return "face property '" + property.name + "' must be a list";
  if (!PlyTypeIsInteger(property.type)) {
    return "face property '" + property.name + "' must have an integer item type";
  }
  return {};
}

Result<MeshLayout> FindLayout(const PlyHeader& header, std::string_view file) {
  MeshLayout layout;
  layout.vertex_element = header.FindElement("vertex");
  if (layout.vertex_element < 0) return MakeError(file, "header", "no 'vertex' element");
  const PlyElement& vertex = header.elements[static_cast<size_t>(layout.vertex_element)];
  std::string problem = FindVertexLayout(vertex, &layout);
  if (!problem.empty()) return MakeError(file, ElementPlace(vertex), problem);
  layout.face_element = header.FindElement("face");
  if (layout.face_element < 0) return layout;
  const PlyElement& face = header.elements[static_cast<size_t>(layout.face_element)];
  problem = FindFaceLayout(face, &layout);
  if (!problem.empty()) return MakeError(file, ElementPlace(face), problem);
  return layout;
}

// Reads one record of `element`: scalar values into *scalars (one slot per property, 0 for
// lists), the items of list property `list_property` into *list; other lists are skipped.
std::string ReadRecord(PlyDataReader* reader, const PlyElement& element, int list_property,
                       std::vector<double>* scalars, std::vector<double>* list) {
  std::string problem = reader->BeginRecord();
  if (!problem.empty()) return problem;
  scalars->assign(element.properties.size(), 0.0);
  list->clear();
  for (size_t p = 0; p < element.properties.size(); ++p) {
    const PlyProperty& property = element.properties[p];
    if (!property.is_list) {
      problem = reader->Read(property.type, &(*scalars)[p]);
      if (!problem.empty()) return problem;
      continue;
    }
    double count = 0;
    problem = reader->Read(property.count_type, &count);
    if (!problem.empty()) return problem;
    if (count < 0) return "negative list count " + std::to_string(static_cast<long long>(count));
    for (uint64_t k = 0; k < static_cast<uint64_t>(count); ++k) {
      double item = 0;
      problem = reader->Read(property.type, &item);
      if (!problem.empty()) return problem;
      if (static_cast<int>(p) == list_property) list->push_back(item);
    }
  }
  return reader->EndRecord();
}

// "" when `count` records of `element` can follow, else the truncation problem; binary only.
std::string CheckSize(const PlyDataReader& reader, const PlyElement& element, size_t* complete) {
  *complete = element.count;
  if (element.HasLists()) return {};
  return reader.CheckRecords(element.count, element.RecordBytes(), complete);
}

// Appends the record's triangles (fan of polygon `polygon`); "" or the problem.
std::string AddPolygon(const std::vector<double>& polygon, size_t vertex_count,
                       std::vector<int>* triangles) {
  if (polygon.size() < 3) {
    return "has " + std::to_string(polygon.size()) + " vertices (at least 3 needed)";
  }
  for (double index : polygon) {
    if (index < 0 || index >= static_cast<double>(vertex_count)) {
      return "vertex index " + std::to_string(static_cast<long long>(index)) +
             " out of range [0, " + std::to_string(vertex_count) + ")";
    }
  }
  for (size_t k = 1; k + 1 < polygon.size(); ++k) {
    for (double index : {polygon[0], polygon[k], polygon[k + 1]}) {
      triangles->push_back(static_cast<int>(index));
    }
  }
  return {};
}

// Reads (or skips) every record of element `e`; errors name the element and record.
Status ReadElement(PlyDataReader* reader, const PlyHeader& header, int e, const MeshLayout& layout,
                   std::string_view file, MeshData* data) {
  const PlyElement& element = header.elements[static_cast<size_t>(e)];
  if (element.properties.empty()) return Status::Ok();  // records without data
  size_t complete = 0;
  const std::string truncated = CheckSize(*reader, element, &complete);
  if (!truncated.empty()) {
    return MakeError(file, element.name + " " + std::to_string(complete), truncated);
  }
  const bool is_vertex = e == layout.vertex_element;
  const bool is_face = e == layout.face_element;
  const bool has_normals = layout.normal[0] >= 0;
  const size_t vertex_count = header.elements[static_cast<size_t>(layout.vertex_element)].count;
  std::vector<double> scalars, list;
  for (size_t r = 0; r < element.count; ++r) {
    std::string problem =
        ReadRecord(reader, element, is_face ? layout.face_indices : -1, &scalars, &list);
    if (problem.empty() && is_face) problem = AddPolygon(list, vertex_count, &data->triangles);
    if (!problem.empty()) {
      return MakeError(file, element.name + " " + std::to_string(r) + reader->Where(), problem);
    }
    for (int k = 0; k < 3 && is_vertex; ++k) {
      data->xyz.push_back(scalars[static_cast<size_t>(layout.xyz[k])]);
      if (has_normals) data->normals.push_back(scalars[static_cast<size_t>(layout.normal[k])]);
    }
  }
  return Status::Ok();
}

MatX3d ToRows(const std::vector<double>& values) {
  return Eigen::Map<const MatX3d>(values.data(), static_cast<Eigen::Index>(values.size() / 3), 3);
}

// Unit normals from the file's, or area-weighted ones when the file has none.
MatX3d FinalNormals(const MeshData& data, const rig::Mesh& mesh) {
  if (data.normals.empty()) return rig::ComputeVertexNormals(mesh.vertices, mesh.triangles);
  MatX3d normals = ToRows(data.normals);
  for (Eigen::Index v = 0; v < normals.rows(); ++v) {
    const double length = normals.row(v).norm();
    if (length > 0 && std::isfinite(length)) normals.row(v) /= length;
  }
  return normals;
}

rig::Mesh BuildMesh(const MeshData& data) {
  rig::Mesh mesh;
  mesh.vertices = ToRows(data.xyz);
  mesh.triangles = Eigen::Map<const MatX3i>(
      data.triangles.data(), static_cast<Eigen::Index>(data.triangles.size() / 3), 3);
  mesh.normals = FinalNormals(data, mesh);
  return mesh;
}

}  // namespace

Result<rig::Mesh> ReadPly(const std::string& path) {
  const Result<std::string> bytes = ReadFileBytes(path);
  if (!bytes.ok()) return bytes.error();
  return ParsePly(*bytes, BaseName(path));
}

Result<rig::Mesh> ParsePly(std::string_view bytes, std::string_view file) {
  const Result<PlyHeader> header = ParsePlyHeader(bytes, file);
  if (!header.ok()) return header.error();
  const Result<MeshLayout> layout = FindLayout(*header, file);
  if (!layout.ok()) return layout.error();
  PlyDataReader reader(bytes, *header);
  MeshData data;
  for (int e = 0; e < static_cast<int>(header->elements.size()); ++e) {
    const Status status = ReadElement(&reader, *header, e, *layout, file, &data);
    if (!status.ok()) return status.error();
  }
  rig::Mesh mesh = BuildMesh(data);
  const Status valid = rig::ValidateMesh(mesh, file);
  if (!valid.ok()) return valid.error();
  return mesh;
}

}  // namespace marionette::io
