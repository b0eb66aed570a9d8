// The `marionette eval` document as binary arrays for NumPy and game tools (docs/CLI.md, "eval
// output formats"): the same numbers as the JSON document (eval_json_writer.h), as little-endian
// float32 or float64 arrays in C order, S samples, B bones, V_m written vertices of mesh m:
//   times            (S)          seconds; NaN for the rest pose
//   bone_transforms  (S, B, 3, 4) T_i, the top three rows, row-major as in the JSON
//   tips             (S, B, 3)
//   positions_<m>    (S, V_m, 3)  one per mesh, m = 0, 1, …; only with vertices
// and a small JSON header: the JSON document's description (format, version, input, stride,
// bones, meshes) plus "dtype" and "arrays" (each array's name and shape).
//
// npz: a zip of stored members, one "<name>.npy" per array and "header.json" (numpy.load gives
// the arrays by name, and the header's bytes under "header.json").
// raw: the header's JSON text as the first line (no line break inside it), padded with spaces
// so the data starts at a multiple of 64 bytes, then the arrays back to back; the header gives
// "data_offset" (from the start of the file) and each array's "offset" (from data_offset) and
// "bytes".
#pragma once

#include <string>

#include "core/base/result.h"
#include "core/io/eval_json_writer.h"

namespace marionette::io {

enum class EvalDtype { kFloat32, kFloat64 };

Result<std::string> WriteEvalNpz(const EvalDocument& document, EvalDtype dtype);
std::string WriteEvalRaw(const EvalDocument& document, EvalDtype dtype);

}  // namespace marionette::io
