// NumPy arrays in and out of the module: what every binding checks about
// its inputs (type, shape, finite numbers) and how results go back.
//
// Inputs are read as float64 whatever their real dtype (float32, integers);
// a non-contiguous array is copied first, as numpy.ascontiguousarray would.
// Anything else (complex, bool, strings, objects, a shape that does not fit)
// is a TypeError or ValueError that names the argument.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "swept/math/vec.h"

namespace swept::python {

namespace py = pybind11;

/// Doubles as the module reads them: C order, float64.
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// `value` as an array of real numbers (any shape), float64 and C-ordered.
/// TypeError if it is not array-like or its dtype is not real (bool,
/// complex, strings, objects); ValueError if `finite` and a number is NaN
/// or infinite, naming its index.
Doubles realArray(py::handle value, const char* what, bool finite = true);

/// Points as an (n, 2) or (n, 3) array: their count checked against
/// `minCount`, z = 0 for 2D points; `dims` is set to 2 or 3.
std::vector<Point3> pointArray(py::handle value, const char* what, int& dims, std::size_t minCount = 1);

/// One point: a sequence or array of 2 or 3 numbers (dims set to 2 or 3).
Point3 onePoint(py::handle value, const char* what, int& dims);

/// A 1-D array of numbers (a scalar is not one), of at least `minCount`.
std::vector<double> numberList(py::handle value, const char* what, std::size_t minCount = 0);

/// A fresh float64 array of this shape.
py::array_t<double> newDoubles(const std::vector<py::ssize_t>& shape);

/// Points as an (n, dims) float64 array.
py::array_t<double> pointsOut(const std::vector<Point3>& points, int dims);

/// One point as a (dims,) float64 array.
py::array_t<double> pointOut(const Point3& p, int dims);

/// "shape (3, 4)": for messages.
std::string shapeText(const py::array& a);

}  // namespace swept::python
