// Reads a triangle mesh from a PLY 1.0 file.
#pragma once

#include <string>
#include <string_view>

#include "core/base/result.h"
#include "core/rig/mesh.h"

namespace marionette::io {

// The mesh of the PLY file at `path`, taken as rest space in the file's units.
//
// Formats: "ascii 1.0" (one record per line) and "binary_little_endian 1.0"; big-endian files are
// rejected. The "vertex" element needs properties x, y, z of any scalar type; nx, ny, nz (all
// three) give the normals, which are renormalised, else area-weighted normals are computed. The
// "face" element needs a list property "vertex_indices" (or "vertex_index") of an integer type;
// polygons with more than 3 vertices are fan-triangulated (v0, vk, vk+1) in order, fewer than 3
// is an error. Other properties and elements are skipped. Every error names the file and the
// place: the header line ("line 4"), or the record ("vertex 12", "face 7", with " (line L)" for
// ASCII), or for short binary data "truncated at byte N (expected M bytes)".
Result<rig::Mesh> ReadPly(const std::string& path);

// The same for the PLY file's bytes already in memory; errors name `file`.
Result<rig::Mesh> ParsePly(std::string_view bytes, std::string_view file);

}  // namespace marionette::io
