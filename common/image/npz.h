// NumPy arrays without NumPy. An .npz (numpy.savez) is a zip archive of .npy files, each entry stored or
// deflated; an .npy is the magic "\x93NUMPY", a version, a Python-dict header (dtype, order, shape) and the
// raw array. Enough of both formats to read a DEM: little-endian integer and float arrays, C or Fortran
// order, any shape; no ZIP64, no object arrays.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace cglab {

struct NpyArray {
  std::string dtype;          // as in the header, e.g. "<i2", "<f8"
  std::vector<size_t> shape;  // () for a scalar
  std::vector<double> values; // in C order (row-major), whatever the file's order
  size_t rows() const { return shape.size() >= 1 ? shape[0] : 1; }
  size_t cols() const { return shape.size() >= 2 ? shape[1] : 1; }
};

// The arrays of an .npz file by name, without the ".npy". Throws InputError naming the file and what is wrong.
std::map<std::string, NpyArray> readNpz(const std::string& path);
// The same from the archive's bytes; `path` names it in error messages.
std::map<std::string, NpyArray> parseNpz(const std::string& bytes, const std::string& path);
// One .npy file's bytes; `what` names it in error messages.
NpyArray parseNpy(const std::string& bytes, const std::string& what);

}  // namespace cglab
