"""Models from Python: parsed text and files, their errors as ModelError
with file, line and column, surfaces made from curves equal to the same
surfaces written in a model, and what is built and written equal to what
the command line builds and writes."""

import pathlib
import struct

import numpy as np
import pytest

import swept
from conftest import SOURCE, TEAPOT, run_cli

VASE = """\
bspline2 profile 12 3 6 [0.2 0] [0.9 0.1] [0.5 0.8] [0.35 1.2] [0.6 1.8] [0.65 2]
srev vase 24 profile
"""


def test_parse_gives_the_objects_by_name():
    m = swept.Model.parse(VASE, file="vase.swp")
    assert m.file == "vase.swp" and m.names == ["profile", "vase"] and len(m) == 2
    assert "vase" in m and "nothing" not in m
    assert isinstance(m["profile"], swept.BSpline) and isinstance(m["vase"], swept.Revolution)
    assert list(m.curves) == ["profile"] and list(m.surfaces) == ["vase"] and list(m) == m.names
    assert swept.Model.parse(m.to_swp()).to_swp() == m.to_swp()
    with pytest.raises(KeyError):
        m["nothing"]


def test_errors_carry_file_line_and_column(tmp_path):
    text = "bez2 p 8 3 [0 0] [1 0] [1 1]\nfoo x\nsrev s 16 q\n"
    with pytest.raises(swept.ModelError) as info:
        swept.Model.parse(text, file="bad.swp")
    e = info.value
    assert isinstance(e, ValueError)
    assert (e.file, e.line, e.column) == ("bad.swp", 1, 10)
    assert "3k+1" in e.message and str(e).startswith("bad.swp:1:10: error: ")
    assert [(d.line, d.column) for d in e.errors] == [(1, 10), (2, 1), (3, 11)]
    assert all(d.severity == "error" and d.file == "bad.swp" for d in e.errors)
    assert "did you mean 'p'" in e.errors[2].message
    # The command line reports the same errors at the same places.
    (tmp_path / "bad.swp").write_text(text)
    cli = run_cli("check", tmp_path / "bad.swp", "--color", "never", check=False)
    assert cli.returncode != 0
    for d in e.errors:
        assert f"bad.swp:{d.line}:{d.column}: error: {d.message}" in cli.stderr


def test_load_reads_the_file_and_its_patches(tmp_path):
    (tmp_path / "teapot.bpt").write_bytes(TEAPOT.read_bytes())
    (tmp_path / "pot.swp").write_text("bpt teapot 4 teapot.bpt\n")
    m = swept.Model.load(tmp_path / "pot.swp")
    assert m.file == str(tmp_path / "pot.swp")
    mesh = m.build()["teapot"]
    cli = tmp_path / "cli.obj"
    run_cli("build", tmp_path / "pot.swp", "-o", cli)
    py = tmp_path / "py.obj"
    m.write(py)
    assert lines_of(py, "v ") == lines_of(cli, "v ") and lines_of(py, "f ") == lines_of(cli, "f ")
    assert mesh.vertex_count == len(lines_of(cli, "v "))
    report = mesh.check()
    assert not report.watertight  # the classic teapot is open (its lid and body do not meet, no bottom)
    with pytest.raises(FileNotFoundError):
        swept.Model.load(tmp_path / "missing.swp")
    with pytest.raises(ValueError):
        swept.Model.load(tmp_path)
    (tmp_path / "broken.swp").write_text("bpt teapot 4 nowhere.bpt\n")
    with pytest.raises(swept.ModelError) as info:
        swept.Model.load(tmp_path / "broken.swp")
    assert info.value.line == 1 and "nowhere.bpt" in info.value.message


def glb_binary(data):
    """The BIN chunk of a GLB file."""
    json_length = struct.unpack("<I", data[12:16])[0]
    start = 20 + json_length
    length, kind = struct.unpack("<II", data[start:start + 8])
    assert kind == 0x004E4942
    return data[start + 8:start + 8 + length]


def lines_of(path, prefix):
    return [line for line in pathlib.Path(path).read_text().splitlines() if line.startswith(prefix)]


def same_mesh(a, b):
    np.testing.assert_array_equal(a.positions, b.positions)
    np.testing.assert_array_equal(a.triangles, b.triangles)
    np.testing.assert_array_equal(a.normals, b.normals)
    assert a.closed == b.closed


def test_surfaces_from_curves_equal_the_model_surfaces():
    profile = swept.BSpline([[0.2, 0], [0.9, 0.1], [0.5, 0.8], [0.35, 1.2], [0.6, 1.8], [0.65, 2]], steps=12)
    same_mesh(swept.Revolution(profile, steps=24, name="vase").build(), swept.Model.parse(VASE).build()["vase"])
    same_mesh(swept.Revolution(profile, steps=24, angle=270, pitch=0.5).build(),
              swept.Model.parse(VASE.replace("srev vase 24 profile", "srev vase 24 profile angle=270 pitch=0.5"))
              .build()["vase"])

    ring = swept.Circle(0.1, steps=16)
    path = swept.CatmullRom([[0, 0, 0], [1, 1, 0], [2, 0, 1], [3, 1, 1]], steps=12)
    text = ("circ ring 16 0.1\ncatmull3 path 12 4 [0 0 0] [1 1 0] [2 0 1] [3 1 1]\n"
            "gcyl tube ring path twist=90 scale=1,2,1\n")
    same_mesh(swept.Sweep(ring, path, twist=90, scale=[1, 2, 1], name="tube").build(),
              swept.Model.parse(text).build()["tube"])

    sections = [swept.Circle(r, steps=24) for r in (1.0, 0.5, 1.2)]
    lifted = ("circ s1 24 1\nbezier3 s2 24 1 5 [0.5 0 1] [0 0.5 1] [-0.5 0 1] [0 -0.5 1] [0.5 0 1]\n"
              "bezier3 s3 24 1 5 [0.9 0 2] [0 0.9 2] [-0.9 0 2] [0 -0.9 2] [0.9 0 2]\nloft vase 8 2 3 s1 s2 s3\n")
    m = swept.Model.parse(lifted)
    loft = swept.Loft([m["s1"], m["s2"], m["s3"]], degree=2, steps=8, name="vase")
    same_mesh(loft.build(), m.build()["vase"])
    assert sections[0].kind == "circ"

    washer = "circ rim 64 2\ncirc bore 64 1\nextrude washer 64 0.5 2 rim bore\n"
    m = swept.Model.parse(washer)
    e = swept.Extrusion([m["rim"], m["bore"]], 0.5, steps=64, name="washer").build()
    same_mesh(e, m.build()["washer"])
    assert e.check().volume == pytest.approx(0.5 * np.pi * 3, rel=2e-3)

    saddle = np.array([[[0, 0, 0], [1, 0, 1], [2, 0, 0]], [[0, 1, 1], [1, 1, 0], [2, 1, 1]],
                       [[0, 2, 0], [1, 2, 1], [2, 2, 0]]], dtype=float)
    text = "patch saddle 8 2 2 9 " + " ".join(f"[{x:g} {y:g} {z:g}]" for x, y, z in saddle.reshape(-1, 3)) + "\n"
    same_mesh(swept.BezierPatches(saddle, steps=8, name="saddle").build(), swept.Model.parse(text).build()["saddle"])

    net = np.array([[[i, j, 2.0 if 0 < i < 3 and 0 < j < 3 else 0.0] for j in range(4)] for i in range(4)])
    text = "nsurf hill 6 3 3 4 4 " + " ".join(f"[{x:g} {y:g} {z:g}]" for x, y, z in net.reshape(-1, 3)) + "\n"
    same_mesh(swept.SplineSurface(net, steps=6, name="hill").build(), swept.Model.parse(text).build()["hill"])


def test_teapot_from_its_patch_file():
    teapot = swept.PatchFile(TEAPOT, steps=6)
    mesh = teapot.build()
    report = mesh.check()
    assert report.non_finite == 0 and report.degenerate == 0 and report.bad_indices == 0
    assert report.triangles == mesh.triangle_count > 32 * 6 * 6


def test_text_and_svg_figures():
    text = swept.Text("Hi", size=2.0, name="hi")
    assert isinstance(text, swept.Figure) and text.kind == "text" and text.font_file
    assert len(text.paths) == 3 and all(text.closed)
    plate = swept.Extrusion(text, 0.3, name="plate").build()
    report = plate.check()
    assert report.ok and report.watertight and report.volume > 0
    logo = SOURCE / "examples" / "logo.svg"
    svg = swept.Svg(logo, scale=0.01)
    assert svg.kind == "svg" and len(svg.paths) > 0
    with pytest.raises(ValueError):
        swept.Svg(logo, id="no-such-id")
    with pytest.raises(ValueError):
        swept.Text("   ")


def test_errors_of_objects_made_from_python():
    with pytest.raises(ValueError, match="3k\\+1"):
        swept.CourseBezier([[0, 0], [1, 1], [2, 0]])
    with pytest.raises(ValueError, match="knot"):
        swept.BSpline([[0, 0], [1, 1], [2, 0], [3, 1]], knots=[0, 0, 0, 1, 0.5, 1, 1, 1])
    with pytest.raises(ValueError, match="weight"):
        swept.Nurbs([[0, 0], [1, 1], [2, 0], [3, 1]], [1, -1, 1, 1])
    with pytest.raises(ValueError):
        swept.Loft([swept.Circle(1.0)])  # one section
    with pytest.raises(TypeError):
        swept.Revolution("not a curve")
    with pytest.raises(ValueError):
        swept.Revolution(swept.BSpline([[0, 0, 0], [1, 1, 1], [2, 0, 0], [3, 1, 0]]))  # a 3D profile
    with pytest.raises(ValueError):
        swept.BSpline([[0, 0], [1, 1], [2, 0], [3, 1]], name="two words")


def test_written_files_equal_the_command_line(tmp_path):
    (tmp_path / "vase.swp").write_text(VASE)
    m = swept.Model.load(tmp_path / "vase.swp")
    for ext in ("stl", "ply", "glb", "obj", "3mf"):
        cli = tmp_path / f"cli.{ext}"
        run_cli("build", tmp_path / "vase.swp", "-o", cli, "-q")
        py = tmp_path / f"py.{ext}"
        m.write(py)
        a, b = cli.read_bytes(), py.read_bytes()
        if ext == "stl":
            assert a[80:] == b[80:]  # the header is a description
            assert struct.unpack("<I", b[80:84])[0] == m.build()["vase"].triangle_count
        elif ext == "obj":
            assert lines_of(py, "v") == lines_of(cli, "v") and lines_of(py, "f") == lines_of(cli, "f")
        elif ext == "ply":
            assert a[a.index(b"end_header"):] == b[b.index(b"end_header"):]
        elif ext == "glb":
            assert b[:4] == b"glTF"
            assert glb_binary(a) == glb_binary(b)  # the JSON differs only in the description
        else:
            assert b[:2] == b"PK"
    step_cli, step_py = tmp_path / "cli.step", tmp_path / "py.step"
    run_cli("build", tmp_path / "vase.swp", "-o", step_cli, "-q")
    m.write(step_py)
    data = lambda p: p.read_text().split("DATA;")[1]  # noqa: E731
    assert data(step_py) == data(step_cli)
    m["vase"].write(tmp_path / "vase.iges")
    assert (tmp_path / "vase.iges").stat().st_size > 0


def test_write_refuses_and_keeps_existing_files(tmp_path):
    m = swept.Model.parse(VASE)
    kept = tmp_path / "kept.stl"
    kept.write_bytes(b"old")
    with pytest.raises(ValueError, match="extension"):
        m.write(tmp_path / "model.xyz")
    assert not (tmp_path / "model.xyz").exists()
    with pytest.raises(OSError):
        m.write(tmp_path / "no" / "folder" / "x.stl")
    with pytest.raises(ValueError):
        m.build()["vase"].write(tmp_path / "x.step")  # STEP takes exact geometry, not a mesh
    with pytest.raises(ValueError):
        m.write(kept, up="w")
    assert kept.read_bytes() == b"old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["kept.stl"]


def test_build_takes_the_options_of_the_command_line(tmp_path):
    (tmp_path / "vase.swp").write_text(VASE)
    m = swept.Model.load(tmp_path / "vase.swp")
    fine = m.build(tolerance=1e-3)["vase"]
    assert fine.triangle_count > m.build()["vase"].triangle_count
    course = m.build(convention="mit6837")["vase"]
    cli = tmp_path / "course.obj"
    run_cli("build", tmp_path / "vase.swp", "--compat", "mit6837", "-o", cli, "-q")
    assert course.vertex_count == len(lines_of(cli, "v "))
    with pytest.raises(MemoryError):
        m.build(max_memory=1000)
    with pytest.raises(ValueError):
        m.build(convention="blender")


def test_the_thread_count_changes_no_number():
    big = VASE.replace("srev vase 24", "srev vase 3000").replace("profile 12", "profile 60")
    model = swept.Model.parse(big)
    before = swept.threads()
    try:
        built = []
        for threads in (1, 2, 7):
            swept.set_threads(threads)
            assert swept.threads() == threads
            mesh = model.build()["vase"]
            built.append((mesh.positions.copy(), mesh.normals.copy(), mesh.triangles.copy()))
        assert built[0][0].shape[0] > 100000
        for other in built[1:]:
            for a, b in zip(built[0], other):
                assert a.tobytes() == b.tobytes()
    finally:
        swept.set_threads(0)
    assert swept.threads() == before
