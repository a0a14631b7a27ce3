// swept.Mesh: a mesh's arrays as NumPy views of its own vectors (no copy),
// its checks, and the writers: every mesh format of the command line, STEP
// and IGES for the exact geometry of a model or surface, SVG for curves.
#include <filesystem>
#include <sstream>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.h"
#include "module.h"
#include "swept/io/atomic_file.h"
#include "swept/io/iges.h"
#include "swept/io/mesh_file.h"
#include "swept/io/step.h"
#include "swept/io/svg.h"
#include "swept/math/number_text.h"
#include "swept/mesh/check.h"
#include "swept/mesh/intersections.h"
#include "swept/mesh/mesh_export.h"
#include "swept/mesh/normals.h"
#include "swept/scene/exact_form.h"

namespace swept::python {

namespace {

/// A view of `count` rows of `columns` values of type T at `data`, kept
/// alive by `owner` (the Python Mesh): no copy.
template <class T>
py::array view(const T* data, std::size_t count, std::size_t columns, py::handle owner) {
    const std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(columns)};
    const std::vector<py::ssize_t> strides{static_cast<py::ssize_t>(columns * sizeof(T)),
                                           static_cast<py::ssize_t>(sizeof(T))};
    return py::array(py::dtype::of<T>(), shape, strides, data, owner);
}

/// What a Mesh's check() returns: checkMesh's counts, and judge's verdict.
struct MeshReport {
    MeshCheck check;
    MeshVerdict verdict;
    std::optional<std::size_t> intersectingPairs;  ///< when asked for
};

UpAxis upAxis(const std::string& text, const char* what) {
    if (text == "y") return UpAxis::Y;
    if (text == "z") return UpAxis::Z;
    throw py::value_error(std::string(what) + " must be 'y' or 'z', not '" + text + "'");
}

LengthUnit unitOf(const std::string& text) {
    const std::optional<LengthUnit> unit = lengthUnitNamed(text);
    if (!unit) throw py::value_error("unit must be micron, mm, cm, inch, foot or m, not '" + text + "'");
    return *unit;
}

/// The format of a path (its extension) or of `format`; ValueError listing
/// the formats for another.
MeshFormat formatOf(const std::string& path, const std::optional<std::string>& format) {
    if (format) {
        const std::optional<MeshFormat> f = meshFormatNamed(*format);
        if (!f) throw py::value_error("format '" + *format + "' is not one swept writes: " + meshFormatNameList());
        return *f;
    }
    const std::optional<MeshFormat> f = meshFormatOfPath(path);
    if (!f)
        throw py::value_error("'" + path + "' has no extension swept writes (" + meshExtensionList() +
                              "); give format= to choose one");
    return *f;
}

/// How a write call turns and scales what it writes.
struct Placement {
    UpAxis drawnUp = UpAxis::Y;
    UpAxis up = UpAxis::Y;
    double scale = 1.0;
};

Placement placementOf(MeshFormat format, const std::optional<std::string>& up, const std::string& drawnUp,
                      double scale) {
    Placement p;
    p.drawnUp = upAxis(drawnUp, "drawn_up");
    p.up = up ? upAxis(*up, "up") : defaultUp(format);
    if (!(scale > 0.0) || !std::isfinite(scale)) throw py::value_error("scale must be a positive number");
    p.scale = scale;
    return p;
}

/// Writes through an AtomicFile: the file is whole or untouched.
void writeAtomically(const std::string& path, const std::function<bool(std::ostream&, std::string&)>& write) {
    if (path.empty()) throw py::value_error("the path is empty");
    std::string error;
    bool ok = false;
    {
        py::gil_scoped_release release;
        AtomicFile file(path);
        if (!file.ok()) {
            error = file.error();
        } else if (write(file.stream(), error)) {
            ok = file.commit();
            if (!ok) error = file.error();
        }
    }
    if (!ok) {
        PyErr_SetString(PyExc_OSError, error.empty() ? ("cannot write '" + path + "'").c_str() : error.c_str());
        throw py::error_already_set();
    }
}

/// The meshes of `items` (a Mesh, a list of them, or a dict name -> Mesh).
std::vector<std::pair<std::string, std::shared_ptr<MeshHandle>>> meshesOf(py::handle items) {
    std::vector<std::pair<std::string, std::shared_ptr<MeshHandle>>> meshes;
    const auto add = [&](py::handle item, std::string name) {
        if (!py::isinstance<MeshHandle>(item))
            throw py::type_error("meshes must be swept.Mesh objects, not " +
                                 std::string(py::str(item.get_type().attr("__name__"))));
        auto mesh = item.cast<std::shared_ptr<MeshHandle>>();
        meshes.emplace_back(name.empty() ? mesh->name : std::move(name), mesh);
    };
    if (py::isinstance<MeshHandle>(items)) {
        add(items, "");
    } else if (py::isinstance<py::dict>(items)) {
        for (auto [key, value] : py::reinterpret_borrow<py::dict>(items)) add(value, py::str(key));
    } else {
        for (py::handle item : items) add(item, "");
    }
    if (meshes.empty()) throw py::value_error("no mesh to write");
    return meshes;
}

void writeMeshes(py::handle items, const std::filesystem::path& path, const std::optional<std::string>& format,
                 bool ascii, const std::optional<std::string>& up, const std::string& drawnUp, double scale,
                 const std::string& unit) {
    const std::string file = path.string();
    const MeshFormat f = formatOf(file, format);
    if (infoOf(f).exact)
        throw py::value_error("STEP and IGES hold exact geometry, not meshes: write a Model or a Surface to '" + file +
                              "' with its write()");
    const auto meshes = meshesOf(items);
    const Placement placement = placementOf(f, up, drawnUp, scale);
    MeshFileOptions options;
    options.ascii = ascii;
    options.unit = unitOf(unit);
    options.description = "written by swept from Python";
    // Turned copies where the placement changes them; the meshes themselves otherwise.
    std::vector<Mesh> turned;
    const bool turn = placement.drawnUp != placement.up || placement.scale != 1.0;
    if (turn) {
        turned.reserve(meshes.size());
        for (const auto& [name, mesh] : meshes) {
            turned.push_back(mesh->mesh);
            orientForExport(turned.back(), placement.drawnUp, placement.up, placement.scale);
        }
    }
    std::vector<NamedMesh> named;
    for (std::size_t i = 0; i < meshes.size(); ++i)
        named.push_back({meshes[i].first, turn ? &turned[i] : &meshes[i].second->mesh, meshes[i].second->closed});
    writeAtomically(
        file, [&](std::ostream& out, std::string& error) { return writeMeshFile(out, f, named, options, error); });
}

/// The exact forms of a model's named objects (or of one), turned.
void writeExact(const ModelHandle& model, std::optional<std::size_t> only, const std::string& file, MeshFormat f,
                const Placement& placement, const BuildOptions& build, const std::string& unit) {
    std::vector<ExactForm> all = namedExactForms(model.model, build);
    std::vector<ExactForm> forms;
    std::string leftOut;
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (only && i != *only) continue;
        if (model.model.objects[i].anonymous()) continue;
        if (!all[i].exists()) {
            leftOut += (leftOut.empty() ? "" : "; ") + labelOf(model.model.objects[i]) + ": " + all[i].none;
            continue;
        }
        orientForExport(all[i], placement.drawnUp, placement.up, placement.scale);
        forms.push_back(std::move(all[i]));
    }
    if (forms.empty())
        throw py::value_error("nothing has an exact form to write" + (leftOut.empty() ? "" : " (" + leftOut + ")"));
    if (!leftOut.empty())
        PyErr_WarnEx(PyExc_UserWarning, ("left out of the file, having no exact form: " + leftOut).c_str(), 1);
    const std::string name = std::filesystem::path(file).filename().string();
    writeAtomically(file, [&](std::ostream& out, std::string&) {
        if (f == MeshFormat::Step) {
            StepOptions o;
            o.unit = unitOf(unit);
            o.description = "Exact NURBS geometry written by swept from Python";
            o.fileName = name;
            // As the command line names it: the one object, else the model's file without its folder and extension.
            std::string product = model.file.empty() || model.file[0] == '<'
                                      ? std::string("swept")
                                      : std::filesystem::path(model.file).stem().string();
            o.productName = forms.size() == 1 && !forms[0].name.empty() ? forms[0].name : product;
            return writeStep(out, forms, o);
        }
        IgesOptions o;
        o.unit = unitOf(unit);
        o.description = "Exact NURBS geometry written by swept from Python";
        o.fileName = name;
        return writeIges(out, forms, o);
    });
}

/// Builds the named surfaces (or one) and writes them in a mesh format, or
/// their exact forms as STEP or IGES.
void writeModel(const ModelHandle& model, std::optional<std::size_t> only, const std::filesystem::path& path,
                const std::optional<std::string>& format, bool ascii, const std::optional<std::string>& up,
                const std::string& drawnUp, double scale, const std::string& unit, std::optional<double> tolerance) {
    const std::string file = path.string();
    const MeshFormat f = formatOf(file, format);
    const Placement placement = placementOf(f, up, drawnUp, scale);
    const BuildOptions build = buildOptions(tolerance, "swept");
    if (infoOf(f).exact) {
        writeExact(model, only, file, f, placement, build, unit);
        return;
    }
    py::list meshes;
    for (std::size_t i = 0; i < model.model.objects.size(); ++i) {
        const SwpObject& o = model.model.objects[i];
        if ((only && i != *only) || !isSurface(o.kind) || o.anonymous()) continue;
        SurfaceMesh<float> mesh;
        runInterruptible([&](const std::atomic<bool>&) { mesh = buildSurface<float>(model.model, i, build); });
        meshes.append(meshObject(std::move(mesh), o.name));
    }
    if (meshes.empty()) throw py::value_error("the model has no named surface to write");
    writeMeshes(meshes, path, format, ascii, up, drawnUp, scale, unit);
}

std::string reprOf(const MeshHandle& m) {
    std::string s = "<swept.Mesh '" + m.name + "': " + std::to_string(m.mesh.vertexCount()) + " vertices, " +
                    std::to_string(m.mesh.triangleCount()) + " triangles";
    if (m.closed) s += ", closed";
    return s + ">";
}

MeshArray<std::uint32_t> indexArray(py::handle value, const char* what, std::size_t count) {
    const Doubles a = realArray(value, what);
    if (a.ndim() != 2 || a.shape(1) != 3)
        throw py::value_error(std::string(what) + " must have shape (f, 3), not " + shapeText(a));
    MeshArray<std::uint32_t> indices;
    indices.reserve(static_cast<std::size_t>(a.size()));
    for (py::ssize_t i = 0; i < a.size(); ++i) {
        const double v = a.data()[i];
        if (!(v >= 0.0) || v != std::floor(v) || v >= static_cast<double>(count))
            throw py::value_error(std::string(what) + " holds " + shortestText(v) + " at flat index " +
                                  std::to_string(i) + ", not an index below " + std::to_string(count));
        indices.push_back(static_cast<std::uint32_t>(v));
    }
    return indices;
}

MeshArray<glm::vec3> vec3Array(py::handle value, const char* what, std::size_t rows) {
    const Doubles a = realArray(value, what);
    if (a.ndim() != 2 || a.shape(1) != 3 || (rows && static_cast<std::size_t>(a.shape(0)) != rows))
        throw py::value_error(std::string(what) + " must have shape (" + (rows ? std::to_string(rows) : "n") +
                              ", 3), not " + shapeText(a));
    MeshArray<glm::vec3> out;
    for (py::ssize_t i = 0; i < a.size(); i += 3)
        out.emplace_back(static_cast<float>(a.data()[i]), static_cast<float>(a.data()[i + 1]),
                         static_cast<float>(a.data()[i + 2]));
    return out;
}

}  // namespace

py::object meshObject(SurfaceMesh<float> mesh, const std::string& name) {
    auto handle = std::make_shared<MeshHandle>();
    handle->mesh = std::move(mesh.mesh);
    handle->closed = mesh.closed;
    handle->name = name;
    return py::cast(handle);
}

void bindMeshes(py::module_& m) {
    py::class_<MeshReport>(m, "MeshCheck", "What Mesh.check() measured, and the verdict on it.")
        .def_property_readonly("vertices", [](const MeshReport& r) { return r.check.vertices; })
        .def_property_readonly("triangles", [](const MeshReport& r) { return r.check.triangles; })
        .def_property_readonly("non_finite", [](const MeshReport& r) { return r.check.nonFinite; })
        .def_property_readonly("bad_indices", [](const MeshReport& r) { return r.check.badIndices; })
        .def_property_readonly("non_unit_normals", [](const MeshReport& r) { return r.check.nonUnitNormals; })
        .def_property_readonly("degenerate", [](const MeshReport& r) { return r.check.degenerate; })
        .def_property_readonly("slivers", [](const MeshReport& r) { return r.check.slivers; })
        .def_property_readonly("non_manifold_edges", [](const MeshReport& r) { return r.check.nonManifoldEdges; })
        .def_property_readonly("misoriented_edges", [](const MeshReport& r) { return r.check.misorientedEdges; })
        .def_property_readonly("boundary_edges", [](const MeshReport& r) { return r.check.boundaryEdges; })
        .def_property_readonly("inverted_faces", [](const MeshReport& r) { return r.check.invertedFaces; })
        .def_property_readonly("area", [](const MeshReport& r) { return r.check.area; })
        .def_property_readonly(
            "volume", [](const MeshReport& r) { return r.check.signedVolume; },
            "The signed volume: positive when the normals point out.")
        .def_property_readonly("watertight", [](const MeshReport& r) { return r.check.watertight(); })
        .def_property_readonly(
            "intersecting_pairs", [](const MeshReport& r) { return r.intersectingPairs; },
            "Pairs of triangles that pass through each other (None unless check(intersections=True)).")
        .def_property_readonly("ok", [](const MeshReport& r) { return r.verdict.ok; })
        .def_property_readonly("failures", [](const MeshReport& r) { return r.verdict.failures; })
        .def_property_readonly("warnings", [](const MeshReport& r) { return r.verdict.warnings; })
        .def("__bool__", [](const MeshReport& r) { return r.verdict.ok; })
        .def("__repr__", [](const MeshReport& r) {
            std::string s = "<swept.MeshCheck: " + std::string(r.verdict.ok ? "ok" : "failed");
            for (const std::string& f : r.verdict.failures) s += ", " + f;
            return s + ">";
        });

    py::class_<MeshHandle, std::shared_ptr<MeshHandle>>(m, "Mesh", R"doc(
An indexed triangle mesh. Its arrays are NumPy views of the mesh's own
memory (float32 positions, normals and uvs, uint32 indices): no copy is made,
each array's .base is the Mesh, and writing into one changes the mesh.
Normals and uvs may be indexed apart from the positions (normal_indices,
uv_indices), the way OBJ indexes them: a seam keeps one position with two uvs,
a crease one position with two normals; per_vertex() gives the layout of
glTF and PLY (a copy). Mesh(positions, triangles, normals=None, uvs=None)
makes one from arrays (a copy, converted to float32 and uint32); without
normals, each position gets the angle-weighted normal of its triangles.)doc")
        .def(py::init([](py::handle positions, py::handle triangles, py::handle normals, py::handle uvs, bool closed,
                         const std::string& name) {
                 auto h = std::make_shared<MeshHandle>();
                 h->mesh.positions = vec3Array(positions, "positions", 0);
                 h->mesh.indices = indexArray(triangles, "triangles", h->mesh.positions.size());
                 if (normals.is_none())
                     setVertexNormals(h->mesh);
                 else
                     h->mesh.normals = vec3Array(normals, "normals", h->mesh.positions.size());
                 if (!uvs.is_none()) {
                     const Doubles a = realArray(uvs, "uvs");
                     if (a.ndim() != 2 || a.shape(1) != 2 ||
                         static_cast<std::size_t>(a.shape(0)) != h->mesh.positions.size())
                         throw py::value_error("uvs must have shape (" + std::to_string(h->mesh.positions.size()) +
                                               ", 2), not " + shapeText(a));
                     for (py::ssize_t i = 0; i < a.size(); i += 2)
                         h->mesh.uvs.emplace_back(static_cast<float>(a.data()[i]), static_cast<float>(a.data()[i + 1]));
                 }
                 h->closed = closed;
                 h->name = name;
                 return h;
             }),
             py::arg("positions"), py::arg("triangles"), py::arg("normals") = py::none(), py::arg("uvs") = py::none(),
             py::arg("closed") = false, py::arg("name") = "mesh")
        .def_readwrite("name", &MeshHandle::name)
        .def_readwrite("closed", &MeshHandle::closed, "Whether it is meant to enclose a volume.")
        .def_property_readonly("vertex_count", [](const MeshHandle& h) { return h.mesh.vertexCount(); })
        .def_property_readonly("triangle_count", [](const MeshHandle& h) { return h.mesh.triangleCount(); })
        .def_property_readonly(
            "positions",
            [](py::object self) {
                MeshHandle& h = self.cast<MeshHandle&>();
                return view(reinterpret_cast<const float*>(h.mesh.positions.data()), h.mesh.positions.size(), 3, self);
            },
            "(V, 3) float32, a view.")
        .def_property_readonly(
            "triangles",
            [](py::object self) {
                MeshHandle& h = self.cast<MeshHandle&>();
                return view(h.mesh.indices.data(), h.mesh.triangleCount(), 3, self);
            },
            "(F, 3) uint32 indices into positions, counter-clockwise seen from the side the normals point to; a view.")
        .def_property_readonly(
            "normals",
            [](py::object self) {
                MeshHandle& h = self.cast<MeshHandle&>();
                return view(reinterpret_cast<const float*>(h.mesh.normals.data()), h.mesh.normals.size(), 3, self);
            },
            "(N, 3) float32 unit normals, a view: per position when normal_indices is None.")
        .def_property_readonly(
            "normal_indices",
            [](py::object self) -> py::object {
                MeshHandle& h = self.cast<MeshHandle&>();
                if (h.mesh.normalIndices.empty()) return py::none();
                if (h.mesh.normalIndexStart() == 0)
                    return view(h.mesh.normalIndices.data(), h.mesh.triangleCount(), 3, self);
                // Only the last triangles (a capped surface's caps) index
                // normals of their own: every corner's index, in a copy.
                py::array_t<std::uint32_t> all({static_cast<py::ssize_t>(h.mesh.triangleCount()), py::ssize_t(3)});
                std::uint32_t* out = all.mutable_data();
                for (std::size_t c = 0; c < h.mesh.indices.size(); ++c) out[c] = h.mesh.normalIndex(c);
                return std::move(all);
            },
            "(F, 3) uint32 indices into normals per corner (a view, or a copy where only some corners index "
            "normals of their own), or None when normals follow the positions.")
        .def_property_readonly(
            "uvs",
            [](py::object self) -> py::object {
                MeshHandle& h = self.cast<MeshHandle&>();
                if (h.mesh.uvs.empty()) return py::none();
                return view(reinterpret_cast<const float*>(h.mesh.uvs.data()), h.mesh.uvs.size(), 2, self);
            },
            "(T, 2) float32 texture coordinates, a view, or None.")
        .def_property_readonly(
            "uv_indices",
            [](py::object self) -> py::object {
                MeshHandle& h = self.cast<MeshHandle&>();
                if (h.mesh.uvIndices.empty()) return py::none();
                return view(h.mesh.uvIndices.data(), h.mesh.triangleCount(), 3, self);
            },
            "(F, 3) uint32 indices into uvs per corner, or None when uvs follow the positions.")
        .def(
            "per_vertex",
            [](const MeshHandle& h) {
                auto out = std::make_shared<MeshHandle>();
                out->mesh = perVertexAttributes(h.mesh).mesh;
                out->closed = h.closed;
                out->name = h.name;
                return out;
            },
            "A copy with one normal and uv per position (a vertex per distinct corner), as glTF and PLY store it.")
        .def(
            "check",
            [](const MeshHandle& h, bool intersections) {
                MeshReport r;
                {
                    py::gil_scoped_release release;
                    r.check = checkMesh(h.mesh);
                    r.verdict = judge(r.check, h.closed);
                    if (intersections && r.check.nonFinite == 0 && r.check.badIndices == 0) {
                        const MeshIntersections x = findSelfIntersections(h.mesh);
                        r.intersectingPairs = x.pairs;
                        judgeIntersections(x, h.closed, r.verdict);
                    }
                }
                return r;
            },
            py::arg("intersections") = false,
            "The checks of `swept build`: finite numbers, valid indices, unit normals, degenerate triangles, "
            "manifold and oriented edges, boundary edges, inverted faces, area and signed volume; with "
            "intersections=True also the triangles that pass through each other, as `swept check` looks for them "
            "(a failure for a closed mesh, a warning otherwise).")
        .def(
            "write",
            [](py::object self, const std::filesystem::path& path, std::optional<std::string> format, bool ascii,
               std::optional<std::string> up, const std::string& drawnUp, double scale,
               const std::string& unit) { writeMeshes(self, path, format, ascii, up, drawnUp, scale, unit); },
            py::arg("path"), py::arg("format") = py::none(), py::arg("ascii") = false, py::arg("up") = py::none(),
            py::arg("drawn_up") = "y", py::arg("scale") = 1.0, py::arg("unit") = "mm",
            "Writes the mesh to a file, whole or not at all, its format from the extension (.obj, .stl, .ply, .glb, "
            ".gltf, .3mf) or format=; up= the reading program's up axis (default z for STL and 3MF, y otherwise).")
        .def("__repr__", &reprOf);

    m.def("write_meshes", &writeMeshes, py::arg("meshes"), py::arg("path"), py::arg("format") = py::none(),
          py::arg("ascii") = false, py::arg("up") = py::none(), py::arg("drawn_up") = "y", py::arg("scale") = 1.0,
          py::arg("unit") = "mm",
          "Writes several meshes (a list, or a dict name -> Mesh) to one file: an object, solid, node or 3MF object "
          "each.");

    // write() of Model and Surface, added to the classes bindModel made.
    const py::object modelClass = m.attr("Model"), surfaceClass = m.attr("Surface");
    py::setattr(
        modelClass, "write",
        py::cpp_function(
            [](const std::shared_ptr<ModelHandle>& h, const std::filesystem::path& path,
               std::optional<std::string> format, bool ascii, std::optional<std::string> up, const std::string& drawnUp,
               double scale, const std::string& unit, std::optional<double> tolerance) {
                writeModel(*h, std::nullopt, path, format, ascii, up, drawnUp, scale, unit, tolerance);
            },
            py::name("write"), py::is_method(modelClass), py::arg("path"), py::arg("format") = py::none(),
            py::arg("ascii") = false, py::arg("up") = py::none(), py::arg("drawn_up") = "y", py::arg("scale") = 1.0,
            py::arg("unit") = "mm", py::arg("tolerance") = py::none(),
            "Builds the named surfaces and writes them to one file (as `swept build -o FILE`): a mesh format, or "
            ".step/.iges for their exact NURBS geometry."));
    py::setattr(surfaceClass, "write",
                py::cpp_function(
                    [](const SurfaceHandle& s, const std::filesystem::path& path, std::optional<std::string> format,
                       bool ascii, std::optional<std::string> up, const std::string& drawnUp, double scale,
                       const std::string& unit, std::optional<double> tolerance) {
                        writeModel(*s.model, s.index, path, format, ascii, up, drawnUp, scale, unit, tolerance);
                    },
                    py::name("write"), py::is_method(surfaceClass), py::arg("path"), py::arg("format") = py::none(),
                    py::arg("ascii") = false, py::arg("up") = py::none(), py::arg("drawn_up") = "y",
                    py::arg("scale") = 1.0, py::arg("unit") = "mm", py::arg("tolerance") = py::none(),
                    "Builds the surface and writes it: a mesh format, or .step/.iges for its exact NURBS geometry."));

    m.def(
        "write_svg",
        [](py::handle curves, const std::filesystem::path& path, bool controls, double width, double tolerance) {
            std::vector<SvgCurve> list;
            const auto add = [&](py::handle item) {
                if (!py::isinstance<CurveHandle>(item))
                    throw py::type_error("write_svg takes swept.Curve objects, not " +
                                         std::string(py::str(item.get_type().attr("__name__"))));
                const CurveHandle& c = item.cast<const CurveHandle&>();
                SvgCurve s;
                s.name = c.object.name;
                s.chain = c.chain;
                s.controlPolygon = c.object.points;
                list.push_back(std::move(s));
            };
            if (py::isinstance<CurveHandle>(curves))
                add(curves);
            else
                for (py::handle c : curves) add(c);
            if (list.empty()) throw py::value_error("no curve to write");
            if (!(width > 0.0) || !(tolerance > 0.0)) throw py::value_error("width and tolerance must be positive");
            SvgOptions options;
            options.controls = controls;
            options.widthPixels = width;
            options.tolerance = tolerance;
            const std::string text = writeSvg(list, options);
            writeAtomically(path.string(), [&](std::ostream& out, std::string&) {
                out << text;
                return static_cast<bool>(out);
            });
        },
        py::arg("curves"), py::arg("path"), py::arg("controls") = false, py::arg("width") = 800.0,
        py::arg("tolerance") = 1e-3,
        "Writes curves (of the xy-plane) as an SVG drawing, exactly where SVG has the command (cubic and lower), "
        "as polylines within `tolerance` otherwise; controls=True draws the control polygons.");
}

}  // namespace swept::python
