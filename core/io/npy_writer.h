// One NumPy .npy array (format version 1.0): the magic "\x93NUMPY", the version, a little-endian
// header length and a Python dict literal header ('descr', 'fortran_order', 'shape') padded with
// spaces to a multiple of 64 bytes, then the data in C order. numpy.load reads it.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace marionette::io {

// `descr`: "<f4" or "<f8" (little-endian float32 or float64); `shape`: the dimensions (empty: a
// scalar); `data`: the array's bytes, product(shape) × item size of them.
std::string WriteNpy(std::string_view descr, std::span<const std::int64_t> shape,
                     std::string_view data);

}  // namespace marionette::io
