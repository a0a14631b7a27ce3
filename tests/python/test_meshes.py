"""Meshes in NumPy: the arrays are views of the mesh's own memory (no copy,
checked through their base), copies only where documented, meshes made from
arrays, the checks' closed forms, and files read back by their formats'
rules."""

import gc
import struct
import zipfile

import numpy as np
import pytest

import swept


def capped_cylinder(steps):
    r, h = 0.5, 2.0
    return swept.Extrusion(swept.Circle(r, steps=steps), h, steps=steps).build(), r, h


def tube():
    square = swept.Bezier([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], degree=1, steps=1)
    return swept.Extrusion(square, 2.0, steps=1).build()


def test_arrays_are_views_without_copy():
    mesh = tube()
    positions = mesh.positions
    assert positions.dtype == np.float32 and positions.shape == (mesh.vertex_count, 3)
    assert positions.base is mesh
    assert mesh.triangles.dtype == np.uint32 and mesh.triangles.base is mesh
    assert mesh.normals.base is mesh
    assert np.shares_memory(positions, mesh.positions)
    # Writing into the view changes the mesh.
    before = mesh.check().volume
    positions *= 2
    assert mesh.check().volume == pytest.approx(8 * before, rel=1e-6)
    # The view keeps the mesh alive.
    triangles = mesh.triangles
    del mesh, positions
    gc.collect()
    assert triangles.max() < 1 << 20 and triangles.base is not None


def test_per_vertex_is_a_copy_with_attributes_per_position():
    profile = swept.BSpline([[0.2, 0], [0.9, 0.1], [0.5, 0.8], [0.6, 1.8]], steps=8)
    mesh = swept.Revolution(profile, steps=16).build()
    assert mesh.uvs is not None and mesh.uv_indices is not None  # the seam: uvs indexed apart
    flat = mesh.per_vertex()
    assert flat.normal_indices is None and flat.uv_indices is None
    assert len(flat.normals) == flat.vertex_count == len(flat.uvs)
    assert not np.shares_memory(flat.positions, mesh.positions)
    assert flat.check().area == pytest.approx(mesh.check().area, rel=1e-6)


def test_mesh_from_arrays():
    positions = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    triangles = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int64)
    tet = swept.Mesh(positions, triangles, closed=True, name="tet")
    # Normals from the faces: the corner at the origin points away from the solid.
    np.testing.assert_allclose(tet.normals[0], -np.ones(3) / np.sqrt(3), atol=1e-6)
    report = tet.check()
    assert report.watertight and report.triangles == 4
    assert report.volume == pytest.approx(1 / 6, rel=1e-7)
    assert tet.positions.base is tet  # a copy of the input, viewed
    assert not np.shares_memory(tet.positions, positions)
    with pytest.raises(ValueError, match="index below 4"):
        swept.Mesh(positions, np.array([[0, 1, 4]]))
    with pytest.raises(ValueError):
        swept.Mesh(positions, np.array([[0, 1, -1]]))
    with pytest.raises(ValueError):
        swept.Mesh(positions[:, :2], triangles)
    with pytest.raises(ValueError):
        swept.Mesh(positions, triangles, normals=np.ones((3, 3)))


def test_volume_of_a_capped_cylinder_converges():
    errors = []
    for steps in (16, 32, 64, 128):
        mesh, r, h = capped_cylinder(steps)
        report = mesh.check()
        assert report.watertight and report.ok, report.failures
        errors.append(abs(report.volume - np.pi * r * r * h))
    # A polygon of n sides misses the circle's area by O(1/n^2).
    for coarse, fine in zip(errors, errors[1:]):
        assert fine < coarse / 3.5


def test_files_follow_their_formats(tmp_path):
    mesh = tube()
    f = mesh.triangle_count
    mesh.write(tmp_path / "t.stl")
    data = (tmp_path / "t.stl").read_bytes()
    assert len(data) == 84 + 50 * f and struct.unpack("<I", data[80:84])[0] == f
    mesh.write(tmp_path / "a.stl", ascii=True)
    assert (tmp_path / "a.stl").read_text().count("facet normal") == f
    mesh.write(tmp_path / "t.ply")
    header = (tmp_path / "t.ply").read_bytes().split(b"end_header\n")[0].decode()
    assert "format binary_little_endian 1.0" in header and f"element face {f}" in header
    mesh.write(tmp_path / "t.glb")
    glb = (tmp_path / "t.glb").read_bytes()
    assert glb[:4] == b"glTF" and struct.unpack("<I", glb[8:12])[0] == len(glb)
    mesh.write(tmp_path / "t.3mf", unit="cm")
    with zipfile.ZipFile(tmp_path / "t.3mf") as z:
        model = z.read("3D/3dmodel.model").decode()
    assert 'unit="centimeter"' in model and model.count("<triangle ") == f
    mesh.write(tmp_path / "t.obj")
    text = (tmp_path / "t.obj").read_text()
    assert sum(line.startswith("f ") for line in text.splitlines()) == f
    swept.write_meshes({"one": mesh, "two": mesh}, tmp_path / "two.obj")
    objects = [line for line in (tmp_path / "two.obj").read_text().splitlines() if line.startswith("o ")]
    assert objects == ["o one", "o two"]
    with pytest.raises(ValueError):
        swept.write_meshes([], tmp_path / "none.obj")
    with pytest.raises(TypeError):
        swept.write_meshes(["mesh"], tmp_path / "none.obj")


def test_up_and_scale_turn_the_written_mesh(tmp_path):
    mesh = tube()
    mesh.write(tmp_path / "z.obj", up="z", scale=10)
    first = next(line for line in (tmp_path / "z.obj").read_text().splitlines() if line.startswith("v "))
    x, y, z = (float(v) for v in first.split()[1:4])
    px, py, pz = mesh.positions[0]
    assert (x, y, z) == pytest.approx((10 * px, -10 * pz, 10 * py), rel=1e-6)


def test_svg_of_curves(tmp_path):
    curves = [swept.Circle(1.0, name="ring"), swept.CatmullRom([[0, 0], [1, 2], [2, 0]], name="wave")]
    swept.write_svg(curves, tmp_path / "c.svg", controls=True)
    text = (tmp_path / "c.svg").read_text()
    assert text.startswith("<?xml") or text.startswith("<svg")
    assert 'id="ring"' in text and 'id="wave"' in text
    with pytest.raises(TypeError):
        swept.write_svg([tube()], tmp_path / "bad.svg")


def test_normal_indices_of_a_capped_tube_cover_every_corner():
    # The tube's side takes its normals by position and only the caps index
    # theirs; Python sees an index for every corner, in a copy.
    ring = swept.Circle(0.3, steps=24)
    path = swept.BSpline([[0, 0, 0], [1, 0, 0], [1, 1, 0], [2, 1, 1]], steps=10)
    capped = swept.Sweep(ring, path, caps=True).build()
    side = swept.Sweep(ring, path, caps=False).build()
    assert side.normal_indices is None
    indices = capped.normal_indices
    assert indices.shape == (capped.triangle_count, 3) and indices.dtype == np.uint32
    assert not np.shares_memory(indices, capped.triangles)
    n = side.triangle_count
    np.testing.assert_array_equal(indices[:n], capped.triangles[:n])
    np.testing.assert_array_equal(capped.normals[indices[:n]], side.normals[side.triangles])
    assert indices[n:].min() >= side.vertex_count
    assert capped.check().watertight and capped.check().inverted_faces == 0
