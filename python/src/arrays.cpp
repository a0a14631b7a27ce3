#include "arrays.h"

#include <cmath>
#include <string>

namespace swept::python {

std::string shapeText(const py::array& a) {
    std::string s = "shape (";
    for (py::ssize_t k = 0; k < a.ndim(); ++k) {
        if (k) s += ", ";
        s += std::to_string(a.shape(k));
    }
    return s + (a.ndim() == 1 ? ",)" : ")");
}

Doubles realArray(py::handle value, const char* what, bool finite) {
    if (value.is_none()) throw py::type_error(std::string(what) + " must be an array of numbers, not None");
    py::array a;
    if (py::isinstance<py::array>(value)) {
        a = py::reinterpret_borrow<py::array>(value);
    } else {
        // Lists, tuples, scalars: NumPy decides what they hold.
        try {
            a = py::array::ensure(value);
        } catch (const py::error_already_set&) {
        }
        if (!a)
            throw py::type_error(std::string(what) + " must be an array of numbers, not " +
                                 std::string(py::str(value.get_type().attr("__name__"))));
    }
    const char kind = a.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u')
        throw py::type_error(std::string(what) + " must hold real numbers, not dtype " +
                             std::string(py::str(a.dtype())));
    Doubles d = Doubles::ensure(a);
    if (!d) throw py::type_error(std::string(what) + " cannot be read as float64");
    if (finite) {
        const double* p = d.data();
        for (py::ssize_t i = 0; i < d.size(); ++i)
            if (!std::isfinite(p[i]))
                throw py::value_error(std::string(what) + " holds " + (std::isnan(p[i]) ? "NaN" : "an infinity") +
                                      " at flat index " + std::to_string(i));
    }
    return d;
}

std::vector<Point3> pointArray(py::handle value, const char* what, int& dims, std::size_t minCount) {
    const Doubles a = realArray(value, what);
    if (a.ndim() != 2 || (a.shape(1) != 2 && a.shape(1) != 3))
        throw py::value_error(std::string(what) + " must have shape (n, 2) or (n, 3), not " + shapeText(a));
    const std::size_t n = static_cast<std::size_t>(a.shape(0));
    if (n < minCount)
        throw py::value_error(std::string(what) + " needs at least " + std::to_string(minCount) + " point" +
                              (minCount == 1 ? "" : "s") + ", not " + std::to_string(n));
    dims = static_cast<int>(a.shape(1));
    std::vector<Point3> points(n, Point3(0.0));
    const double* p = a.data();
    for (std::size_t i = 0; i < n; ++i)
        for (int j = 0; j < dims; ++j)
            points[i][j] = p[i * static_cast<std::size_t>(dims) + static_cast<std::size_t>(j)];
    return points;
}

Point3 onePoint(py::handle value, const char* what, int& dims) {
    const Doubles a = realArray(value, what);
    if (a.ndim() != 1 || (a.size() != 2 && a.size() != 3))
        throw py::value_error(std::string(what) + " must be a point of 2 or 3 numbers, not " + shapeText(a));
    dims = static_cast<int>(a.size());
    Point3 p(0.0);
    for (int j = 0; j < dims; ++j) p[j] = a.data()[j];
    return p;
}

std::vector<double> numberList(py::handle value, const char* what, std::size_t minCount) {
    const Doubles a = realArray(value, what);
    if (a.ndim() != 1) throw py::value_error(std::string(what) + " must be a 1-D array, not " + shapeText(a));
    if (static_cast<std::size_t>(a.size()) < minCount)
        throw py::value_error(std::string(what) + " needs at least " + std::to_string(minCount) + " values, not " +
                              std::to_string(a.size()));
    return {a.data(), a.data() + a.size()};
}

py::array_t<double> newDoubles(const std::vector<py::ssize_t>& shape) { return py::array_t<double>(shape); }

py::array_t<double> pointsOut(const std::vector<Point3>& points, int dims) {
    py::array_t<double> out = newDoubles({static_cast<py::ssize_t>(points.size()), dims});
    double* p = out.mutable_data();
    for (std::size_t i = 0; i < points.size(); ++i)
        for (int j = 0; j < dims; ++j) *p++ = points[i][j];
    return out;
}

py::array_t<double> pointOut(const Point3& q, int dims) {
    py::array_t<double> out = newDoubles({dims});
    for (int j = 0; j < dims; ++j) out.mutable_data()[j] = q[j];
    return out;
}

}  // namespace swept::python
