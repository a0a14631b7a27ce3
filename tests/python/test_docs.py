"""docs/python.md runs: every ```python block of it, in order and in one
namespace (a block uses the names of those before it), in a temporary
folder holding teapot.bpt; a ```text block right after a python block is
what that block prints, compared line by line.

A block that imports matplotlib is skipped where matplotlib is missing, and
one that renders (swept.render, swept.render_png) where the module was built
without the renderer; the doc keeps the names later blocks use out of them.
"""

import contextlib
import io
import os
import pathlib
import re
import shutil

import pytest

import swept

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = pathlib.Path(os.environ.get("SWEPT_SOURCE_DIR", HERE.parent.parent))
DATA = pathlib.Path(os.environ.get("SWEPT_DEFAULT_DATA_DIR", SOURCE.parent / "shared" / "data"))
DOC = SOURCE / "docs" / "python.md"

FENCE = re.compile(r"^( *)```(.*)$")


def fenced_blocks(text):
    """(info string, line of the first code line, code) of every fenced block."""
    blocks = []
    inside = False
    for number, line in enumerate(text.splitlines(), 1):
        fence = FENCE.match(line)
        if not inside and fence:
            inside, indent, info, first, lines = True, fence.group(1), fence.group(2).strip(), number + 1, []
        elif inside and fence:
            inside = False
            blocks.append((info, first, "".join(l + "\n" for l in lines)))
        elif inside:
            lines.append(line[len(indent):] if line.startswith(indent) else line)
    assert not inside, f"{DOC}: a fenced block is not closed"
    return blocks


def doc_blocks(doc=None):
    """Each python block as (first line, code, expected output or None)."""
    blocks = fenced_blocks((doc or DOC).read_text(encoding="utf-8"))
    out = []
    for k, (info, first, code) in enumerate(blocks):
        if info != "python":
            continue
        expected = None
        if k + 1 < len(blocks) and blocks[k + 1][0] == "text":
            expected = blocks[k + 1][2]
        out.append((first, code, expected))
    return out


BLOCKS = doc_blocks() if DOC.exists() else []


def why_skipped(code):
    """Why a block cannot run here, or None."""
    if re.search(r"^\s*(import|from) matplotlib", code, re.M):
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            return "matplotlib is not installed"
    if re.search(r"\bswept\.render(_png)?\(", code) and not swept.HAVE_RENDER:
        return "swept was built without the renderer (swept.HAVE_RENDER is False)"
    return None


def lines_of(text):
    return [line.rstrip() for line in text.rstrip("\n").splitlines()]


class Runner:
    """Runs the blocks in order in one namespace, each once, in `folder`."""

    def __init__(self, folder):
        self.folder = folder
        self.namespace = {"__name__": "docs_python"}
        self.results = []  # per block run (or skipped) so far: (skip reason or None, printed, expected)
        self.failed = None  # the line of the first block that failed

    def run_through(self, index):
        """Runs the blocks up to `index` not run yet: the result of that one,
        as (skip reason or None, printed text, expected text or None)."""
        while len(self.results) <= index:
            if self.failed is not None:
                pytest.fail(f"the block at docs/python.md:{self.failed} failed; the later ones need its names")
            first, code, expected = BLOCKS[len(self.results)]
            reason = why_skipped(code)
            if reason:
                self.results.append((reason, "", expected))
                continue
            printed = io.StringIO()
            cwd = os.getcwd()
            os.chdir(self.folder)
            try:
                with contextlib.redirect_stdout(printed):
                    exec(compile(code, f"docs/python.md:{first}", "exec"), self.namespace)
            except BaseException:
                self.failed = first
                raise
            finally:
                os.chdir(cwd)
            self.results.append((None, printed.getvalue(), expected))
        return self.results[index]


@pytest.fixture(scope="module")
def runner(tmp_path_factory):
    folder = tmp_path_factory.mktemp("docs_python")
    teapot = DATA / "teapot.bpt"
    if not teapot.exists():
        teapot = SOURCE / "examples" / "teapot.bpt"  # the same file, in the repository
    assert teapot.exists(), f"no teapot.bpt in {DATA} (SWEPT_DEFAULT_DATA_DIR) nor in examples/"
    shutil.copyfile(teapot, folder / "teapot.bpt")
    r = Runner(folder)
    r.before = {place: set(os.listdir(place)) for place in (os.getcwd(), SOURCE)}
    return r


def test_the_doc_has_python_blocks():
    assert DOC.exists(), f"{DOC} is missing"
    assert BLOCKS, f"{DOC} has no ```python block"


@pytest.mark.parametrize("index", range(len(BLOCKS)), ids=[f"line{b[0]}" for b in BLOCKS])
def test_block(runner, index):
    reason, printed, expected = runner.run_through(index)
    if reason:
        pytest.skip(reason)
    if expected is not None:
        assert lines_of(printed) == lines_of(expected), (
            f"docs/python.md:{BLOCKS[index][0]}: the block printed\n{printed}\nnot what the doc shows\n{expected}")


def test_blocks_write_only_in_their_folder(runner):
    """After every block: the files they wrote are in the temporary folder,
    and neither the folder pytest runs in nor the repository gained one."""
    if not BLOCKS:
        pytest.fail(f"{DOC} has no ```python block")
    runner.run_through(len(BLOCKS) - 1)
    written = set(os.listdir(runner.folder)) - {"teapot.bpt"}
    assert {"vase.stl", "vase.glb"} <= written, sorted(written)
    # Only the names the blocks wrote are looked for elsewhere: other tests
    # may write into the same folders at the same time.
    for place, before in runner.before.items():
        strays = sorted(name for name in written - before if os.path.exists(os.path.join(place, name)))
        assert not strays, f"the blocks wrote {strays} into {place}"


README = SOURCE / "README.md"


def test_readme_python_blocks(tmp_path, monkeypatch):
    """The README's python blocks, on their own, in an empty folder."""
    blocks = doc_blocks(README)
    assert blocks, "README.md has no ```python block"
    monkeypatch.chdir(tmp_path)
    namespace = {"__name__": "readme"}
    for first, code, expected in blocks:
        if why_skipped(code):
            pytest.skip(why_skipped(code))
        printed = io.StringIO()
        with contextlib.redirect_stdout(printed):
            exec(compile(code, f"README.md:{first}", "exec"), namespace)
        if expected is not None:
            assert lines_of(printed.getvalue()) == lines_of(expected), f"README.md:{first} printed {printed.getvalue()}"
