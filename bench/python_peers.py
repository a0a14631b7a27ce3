#!/usr/bin/python3
"""The Python module against the library, in one run (bench/README.md, "python_peers.py").

    /usr/bin/python3 bench/python_peers.py [--build BUILD_DIR] [--quick]

1. Runs BUILD_DIR/bench/swept-python-batch (the C++ figures: W1 through
   evaluateBatch, W3 through an SWP model) and reads its RESULT/CHECK lines.
2. In this process, with BUILD_DIR/python on sys.path:
   - W1: swept.BSpline(points, degree=3, knots=0..n+3) evaluated by
     curve.evaluate(u, derivatives=1) at the N = 10,000,000 parameters u_j + 3
     (u_j = (997 j) / (N - 1)), the NumPy array u made before the clock
     starts and the curve built before it too, as the C++ side does; the
     checksum sum(x+y+z+dx+dy+dz) in sample order must agree with the C++
     one (1e-12 relative; it is in fact bit for bit, same code); timed twice:
     into a new result array each call, and with out= into an array made
     once before, as the C++ baseline writes into its buffer (the goal's row);
   - W3: swept.Model.parse(text)["glass"].build() on the very SWP text the
     C++ program parsed (its `CHECK W3 swept-model swp` line), timed from
     the text to the finished Mesh; same triangle count and spot vertices.
   - a plain NumPy de Boor (The NURBS Book A2.1 FindSpan by searchsorted,
     then de Boor's triangle, position and first derivative), vectorized over
     the parameters in blocks, on the same W1 curve and parameters, checked
     against swept's result;
   - geomdl (NURBS-Python), when it can be imported; what Debian and npm
     say about it is printed either way.
3. Prints RESULT lines for the Python rows (the harness's format) and a table:
   workload, C++ rate, Python rate, Python/C++ time, goal (1.5x for W1, 1.2x
   for W3), pass/fail; NumPy de Boor's rate and swept's speed-up over it.

Timing rules of ../shared/bench/WORKLOADS.md: each workload 3 times in one
process, the median wall time (time.perf_counter) with all three, one thread,
set-up (data files, parameter arrays) outside the timed region; what the API
allocates is inside it. The result of the previous repetition is dropped
before the clock starts, so freeing it is never timed.

Exit status: 0 when every goal and check passes, 1 when a goal or a check
fails (with --quick only the checks count), 2 when something cannot be run.
"""

import argparse
import gc
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)

GOALS = {"W1": 1.5, "W3": 1.2}


def fail(message):
    print("python_peers: " + message, file=sys.stderr)
    sys.exit(2)


def note(message):
    print(message, file=sys.stderr, flush=True)


# ---------------------------------------------------------------------------
# Timing and output lines


def time_three(rep):
    """Runs rep() 3 times; each returns its own timed seconds."""
    return [rep() for _ in range(3)]


def result_line(w, peer, unit, work, times, how, quick):
    median = statistics.median(times)
    note_column = ("QUICK " + how) if quick else how
    line = "RESULT\t%s\t%s\t%s\t%.6f\t%.9f\t%s\t%.15g\t%s" % (
        w, peer, unit, work / median, median, ",".join("%.9f" % t for t in times), work, note_column)
    print(line, flush=True)
    return {"w": w, "peer": peer, "unit": unit, "rate": work / median, "median": median, "times": times,
            "work": work, "note": note_column}


def check_line(w, peer, key, values):
    print("CHECK\t%s\t%s\t%s\t%s" % (w, peer, key, "\t".join(repr(float(v)) for v in values)), flush=True)


class Checks:
    def __init__(self):
        self.failed = False

    def verdict(self, what, error, limit):
        ok = error <= limit
        if not ok:
            self.failed = True
        note("  check %-52s max error %.3g (limit %.3g) %s" % (what, error, limit, "ok" if ok else "FAIL"))
        return ok


# ---------------------------------------------------------------------------
# Data


def read_table(path, cols):
    """A workload data file: '#' lines, the row count, then rows of `cols` decimals (Python float: correctly rounded)."""
    rows = None
    values = []
    with open(path) as f:
        for line in f:
            s = line.strip()
            if not s or s.startswith("#"):
                continue
            if rows is None:
                rows = int(s)
                continue
            fields = s.split()
            if len(fields) != cols:
                fail("%s: expected %d numbers in %r" % (path, cols, line))
            values.append([float(x) for x in fields])
    if rows is None or len(values) != rows:
        fail("%s: expected %s rows, found %d" % (path, rows, len(values)))
    return values


def shortest(v):
    """The shortest decimal that reads back to v, as repr gives it (and swept's shortestText)."""
    text = repr(float(v))
    return text[:-2] if text.endswith(".0") else text


def w3_model_text(profile, steps, rings):
    """The text python_batch.cpp builds (w3ModelText), made here to confirm both sides agree."""
    count = len(profile)
    text = "bspline2 profile %d 3 %d" % (steps, count)
    for r, y in profile:
        text += " [%s %s]" % (shortest(r), shortest(y))
    inner = count - 4
    knots = [0] * 4 + list(range(1, inner + 1)) + [inner + 1] * 4
    text += " knots=" + ",".join(str(k) for k in knots)
    text += " srev glass %d profile axis=y" % rings
    return text


# ---------------------------------------------------------------------------
# The C++ side


def run_cpp(build, quick):
    exe = os.path.join(build, "bench", "swept-python-batch")
    if not os.access(exe, os.X_OK):
        fail("%s is not built (cmake --build %s --target swept-python-batch)" % (exe, build))
    cmd = [exe] + (["--quick"] if quick else [])
    note("running " + " ".join(cmd))
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    sys.stderr.write(proc.stderr)
    results, checks = {}, {}
    for line in proc.stdout.splitlines():
        fields = line.split("\t")
        if fields[0] == "RESULT":
            print(line, flush=True)
            results[(fields[1], fields[2])] = {
                "w": fields[1], "peer": fields[2], "unit": fields[3], "rate": float(fields[4]),
                "median": float(fields[5]), "times": [float(x) for x in fields[6].split(",")],
                "work": float(fields[7]), "note": fields[8]}
        elif fields[0] == "CHECK":
            print(line, flush=True)
            if fields[3] == "swp":
                checks[(fields[1], fields[2], fields[3])] = fields[4]
            else:
                checks[(fields[1], fields[2], fields[3])] = [float(x) for x in fields[4:]]
    if proc.returncode == 2:
        fail("swept-python-batch could not run (exit status 2)")
    return results, checks, proc.returncode


# ---------------------------------------------------------------------------
# W1 from Python


def w1_parameters(np, N, L):
    """u_j + 3 with u_j = (L j) / (N - 1): integer numerator (exact), one correctly rounded division."""
    j = np.arange(N, dtype=np.int64)
    return (j * L).astype(np.float64) / float(N - 1) + 3.0


def checksum_in_order(np, out):
    """sum(x+y+z+dx+dy+dz) in sample order, as the C++ loop adds: per sample left to right, then a running
    sum (np.cumsum adds sequentially, unlike np.sum's pairwise sum), so the result is the C++ one bit for bit."""
    p, d = out[0], out[1]
    per = p[:, 0] + p[:, 1]
    per += p[:, 2]
    per += d[:, 0]
    per += d[:, 1]
    per += d[:, 2]
    return float(np.cumsum(per)[-1])


def spot_samples(N):
    full = 10_000_000
    spots = [0, 1234567, 5000000, 8765432, 9999999]
    return spots if N == full else [j * (N - 1) // (full - 1) for j in spots]


def run_w1_python(np, swept, P, N, cpp_checks, checks, quick):
    n = len(P)
    L = n - 3
    points = np.array(P, dtype=np.float64)
    knots = np.arange(n + 4, dtype=np.float64)

    # The curve, outside the timed region as on the C++ side; its own time for the notes.
    build_times = []
    for _ in range(3):
        start = time.perf_counter()
        curve = swept.BSpline(points, degree=3, knots=knots)
        build_times.append(time.perf_counter() - start)
    note("W1 swept.BSpline(points, degree=3, knots=0..n+3): median %.6f s (not in the timed region)"
         % statistics.median(build_times))

    u = w1_parameters(np, N, L)
    out = None
    times = []
    faults = 0
    for _ in range(3):
        out = None  # the previous result is freed here, untimed
        gc.collect()
        before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        start = time.perf_counter()
        out = curve.evaluate(u, derivatives=1)
        times.append(time.perf_counter() - start)
        faults = max(faults, resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
    row = result_line("W1", "swept-python", "points/s", N, times,
                      "BSpline.evaluate(u+3,derivatives=1),knots=0..n+3,float64 array", quick)
    note("W1 swept-python: minor page faults of one evaluate call, at most: %d" % faults)

    # The same call writing into an array made once before (out=), as the C++
    # baseline writes into its buffer: warm after the first repetition.
    out = None
    gc.collect()
    reused = np.empty((2, N, 3))
    times = []
    for _ in range(3):
        start = time.perf_counter()
        result = curve.evaluate(u, derivatives=1, out=reused)
        times.append(time.perf_counter() - start)
        if result is not reused:
            checks.verdict("evaluate(out=) returns its out array", 1.0, 0.0)
    out_row = result_line("W1", "swept-python-out", "points/s", N, times,
                          "BSpline.evaluate(u+3,derivatives=1,out=reused),knots=0..n+3,float64 array", quick)
    del reused, result
    gc.collect()

    # What a fresh result array like evaluate's costs in NumPy: np.empty of (2, N, 3) and one write to every
    # element (its pages' first touch), median of 3.
    touch = []
    for _ in range(3):
        out = None
        gc.collect()
        start = time.perf_counter()
        out = np.empty((2, N, 3))
        out.fill(0.0)
        touch.append(time.perf_counter() - start)
    note("W1 numpy: np.empty((2, N, 3)) + fill (a fresh 2N x 3 float64 array, first touch): median %.4f s"
         % statistics.median(touch))
    out = curve.evaluate(u, derivatives=1)

    if out.shape != (2, N, 3):
        checks.verdict("evaluate's shape is (2, N, 3)", 1.0, 0.0)
    checksum = checksum_in_order(np, out)
    cpp = cpp_checks.get(("W1", "swept-batch", "checksum"))
    if cpp is not None:
        relative = abs(checksum - cpp[0]) / abs(cpp[0])
        check_line("W1", "swept-python", "checksum", [checksum, relative])
        checks.verdict("checksum vs C++ swept-batch (relative)", relative, 1e-12)
    worst = 0.0
    for j in spot_samples(N):
        values = list(out[0, j]) + list(out[1, j])
        check_line("W1", "swept-python", "s%d" % j, values)
        cpp = cpp_checks.get(("W1", "swept-batch", "s%d" % j))
        if cpp is not None:
            worst = max(worst, max(abs(a - b) for a, b in zip(values, cpp)))
    checks.verdict("spot samples vs C++ swept-batch (abs)", worst, 1e-12)

    # The call's fixed cost: 1000 calls on 16 parameters (below the GIL-release threshold).
    small = u[:16].copy()
    start = time.perf_counter()
    for _ in range(1000):
        curve.evaluate(small, derivatives=1)
    per_call = (time.perf_counter() - start) / 1000
    note("W1 swept-python: evaluate on 16 parameters: %.2f us a call (the binding's fixed cost)" % (per_call * 1e6))

    # A float32 array is converted (a copy) before evaluation: the cost of that path, for the notes.
    u32 = u.astype(np.float32)
    out = None
    gc.collect()
    start = time.perf_counter()
    out32 = curve.evaluate(u32, derivatives=1)
    t32 = time.perf_counter() - start
    del out32, u32
    note("W1 swept-python: the same call on a float32 copy of u (converted to float64 inside): %.4f s, one run"
         % t32)
    return row, out_row, curve, u, points, knots


def run_w1_deboor(np, points, knots, u, swept_out, checks, quick, block, stride):
    """De Boor's algorithm in NumPy, vectorized over a block of parameters at a time: the span by searchsorted
    (The NURBS Book A2.1 FindSpan: U[k] <= u < U[k+1], the last non-empty span at the end of the domain), the
    p + 1 points P[k-p..k], then p levels of d_j = (1 - a) d_{j-1} + a d_j, a = (u - U[i]) / (U[i+p+1-r] - U[i]).
    C(u) is the last point; C'(u) = p (d_p - d_{p-1}) / (U[k+1] - U[k]) with the two points of level p - 1."""
    p = 3
    n = len(points)
    U = knots
    N = len(u)
    sample = u[::stride] if stride > 1 else u
    M = len(sample)
    result = np.empty((2, M, 3))
    offsets = np.arange(p + 1)

    def evaluate_block(t, pos, der):
        k = np.searchsorted(U, t, side="right") - 1
        np.clip(k, p, n - 1, out=k)
        d = points[(k - p)[:, None] + offsets]  # (m, p+1, 3)
        tangent = None
        for r in range(1, p + 1):
            for j in range(p, r - 1, -1):
                i = j + k - p
                lo = U[i]
                a = ((t - lo) / (U[i + p + 1 - r] - lo))[:, None]
                d[:, j] = (1.0 - a) * d[:, j - 1] + a * d[:, j]
            if r == p - 1:
                tangent = (p / (U[k + 1] - U[k]))[:, None] * (d[:, p] - d[:, p - 1])
        pos[:] = d[:, p]
        der[:] = tangent

    def rep():
        start = time.perf_counter()
        for s in range(0, M, block):
            e = min(M, s + block)
            evaluate_block(sample[s:e], result[0, s:e], result[1, s:e])
        return time.perf_counter() - start

    times = time_three(rep)
    how = "searchsorted+deBoor triangle,blocks of %d" % block
    if stride > 1:
        how += ",SUBSAMPLED every %d-th of %d" % (stride, N)
    row = result_line("W1", "numpy-deboor", "points/s", M, times, how, quick)
    reference = swept_out[:, ::stride] if stride > 1 else swept_out
    error = float(np.max(np.abs(result - reference)))
    checks.verdict("NumPy de Boor vs swept, every evaluated sample (abs)", error, 1e-9)
    return row


def run_w1_geomdl(points, u, checks, quick, stride):
    """geomdl (NURBS-Python), where it imports: its BSpline.Curve.derivatives(u, 1) per parameter."""
    try:
        from geomdl import BSpline as GBSpline
    except ImportError as e:
        note("geomdl: cannot be imported (%s): no geomdl row" % e)
        return None
    curve = GBSpline.Curve()
    curve.degree = 3
    curve.ctrlpts = [list(map(float, q)) for q in points]
    curve.knotvector = [float(i) for i in range(len(points) + 4)]
    sample = [float(x) for x in u[::stride]]

    def rep():
        start = time.perf_counter()
        for t in sample:
            curve.derivatives(t, order=1)
        return time.perf_counter() - start

    times = time_three(rep)
    return result_line("W1", "geomdl", "points/s", len(sample), times,
                       "Curve.derivatives(u,order=1),SUBSAMPLED every %d-th" % stride, quick)


def geomdl_availability():
    """What Debian's package lists and the npm registry say about geomdl, and whether it imports here."""
    lines = []

    def ask(cmd, timeout=60):
        if shutil.which(cmd[0]) is None:
            lines.append("$ %s: %s is not installed" % (" ".join(cmd), cmd[0]))
            return
        try:
            proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=timeout)
            text = proc.stdout.strip().splitlines()
            summary = " | ".join(text[:4]) if text else "(no output)"
            summary = re.sub(r"(GET )?https?://\S+", "<registry>", summary)
            lines.append("$ %s  (exit %d): %s" % (" ".join(cmd), proc.returncode, summary))
        except subprocess.TimeoutExpired:
            lines.append("$ %s: no answer in %d s" % (" ".join(cmd), timeout))

    ask(["apt-cache", "policy", "python3-geomdl"])
    ask(["apt-cache", "search", "geomdl"])
    ask(["npm", "view", "geomdl", "name", "version"])
    try:
        import geomdl  # noqa: F401

        lines.append("import geomdl: ok (%s)" % getattr(geomdl, "__version__", "?"))
    except ImportError as e:
        lines.append("import geomdl: %s" % e)
    return lines


# ---------------------------------------------------------------------------
# W3 from Python


def run_w3_python(swept, text, cpp_checks, checks, quick):
    mesh = None
    times = []
    for _ in range(3):
        mesh = None  # the previous mesh is freed here, untimed
        gc.collect()
        start = time.perf_counter()
        mesh = swept.Model.parse(text)["glass"].build()
        times.append(time.perf_counter() - start)
    triangles = mesh.triangle_count
    row = result_line("W3", "swept-python", "triangles/s", triangles, times,
                      "Model.parse(text)['glass'].build();vertices=%d" % mesh.vertex_count, quick)

    # The same text parsed outside the clock: Surface.build alone.
    surface = swept.Model.parse(text)["glass"]
    build_times = []
    for _ in range(3):
        mesh = None
        gc.collect()
        start = time.perf_counter()
        mesh = surface.build()
        build_times.append(time.perf_counter() - start)
    result_line("W3", "swept-python-build", "triangles/s", triangles, build_times,
                "Surface.build() (model parsed before)", quick)

    cpp = cpp_checks.get(("W3", "swept-model", "counts"))
    if cpp is not None:
        checks.verdict("triangle count = C++ swept-model's", abs(triangles - cpp[0]), 0.0)
        checks.verdict("vertex count = C++ swept-model's", abs(mesh.vertex_count - cpp[1]), 0.0)
    positions, normals = mesh.positions, mesh.normals
    worst = 0.0
    for key, values in cpp_checks.items():
        if key[0] == "W3" and key[1] == "swept-model" and key[2].startswith("v"):
            v = int(key[2][1:])
            mine = list(map(float, positions[v])) + list(map(float, normals[v]))
            check_line("W3", "swept-python", key[2], mine)
            worst = max(worst, max(abs(a - b) for a, b in zip(mine, values)))
    checks.verdict("spot vertices and normals vs C++ swept-model (abs)", worst, 0.0)
    return row


# ---------------------------------------------------------------------------


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default=os.path.join(REPO, "build"),
                        help="the build folder with bench/swept-python-batch and python/swept (default: ./build)")
    parser.add_argument("--quick", action="store_true",
                        help="shrunken sizes for debugging (W1 100,000 samples, W3 STEPS 25 x 200 rings); tagged QUICK")
    parser.add_argument("--data", default=os.environ.get("SWEPT_BENCH_DATA") or
                        os.path.normpath(os.path.join(REPO, "..", "shared", "bench", "data")),
                        help="folder of the w*.txt workload files (default: $SWEPT_BENCH_DATA or ../shared/bench/data)")
    parser.add_argument("--deboor-stride", type=int, default=1,
                        help="time NumPy de Boor on every k-th W1 parameter only (default 1: all of them)")
    parser.add_argument("--geomdl-stride", type=int, default=1000,
                        help="geomdl (where it imports) on every k-th W1 parameter (default 1000)")
    args = parser.parse_args()
    build = os.path.abspath(args.build)
    os.environ.setdefault("SWEPT_BENCH_DATA", args.data)

    sys.path.insert(0, os.path.join(build, "python"))
    try:
        import numpy as np
    except ImportError:
        fail("numpy is needed: run this with /usr/bin/python3")
    try:
        import swept
    except ImportError as e:
        fail("cannot import swept from %s (%s): build the swept_python target" % (os.path.join(build, "python"), e))
    note("swept from %s, numpy %s, Python %s" % (os.path.dirname(swept.__file__), np.__version__,
                                                  sys.version.split()[0]))

    checks = Checks()
    cpp_results, cpp_checks, cpp_status = run_cpp(build, args.quick)
    if cpp_status != 0:
        checks.failed = True
        note("swept-python-batch: a check failed (exit status %d)" % cpp_status)

    quick = args.quick
    N = 100_000 if quick else 10_000_000
    P = read_table(os.path.join(args.data, "w1_bspline_ctrl.txt"), 3)
    profile = read_table(os.path.join(args.data, "w3_profile.txt"), 2)

    # W1
    w1, w1_out, curve, u, points, knots = run_w1_python(np, swept, P, N, cpp_checks, checks, quick)
    swept_out = curve.evaluate(u, derivatives=1)
    deboor = run_w1_deboor(np, points, knots, u, swept_out, checks, quick, block=1 << 18, stride=args.deboor_stride)
    availability = geomdl_availability()
    geomdl = run_w1_geomdl(points, u, checks, quick, args.geomdl_stride)
    del swept_out, u, curve
    gc.collect()

    # W3: the C++ program's text, which this side's own construction must equal.
    steps, rings = (25, 200) if quick else (250, 2000)
    text = cpp_checks.get(("W3", "swept-model", "swp"))
    mine = w3_model_text(profile, steps, rings)
    if text is None:
        note("W3: the C++ program printed no model text; using this script's")
        text = mine
    else:
        checks.verdict("W3 model text = the C++ program's (characters differing)", 0.0 if text == mine else 1.0, 0.0)
    note("W3 model: " + text)
    w3 = run_w3_python(swept, text, cpp_checks, checks, quick)

    # The table.
    print("", file=sys.stderr)
    note("geomdl (NURBS-Python):")
    for line in availability:
        note("  " + line)
    header = "%-28s %-26s %16s %16s %12s %6s %s" % ("workload", "C++ row", "C++ rate", "Python rate",
                                                   "Py/C++ time", "goal", "verdict")
    lines = [header, "-" * len(header)]
    goals_met = True
    rows = [("W1 B-spline 10 M, out=" if not quick else "W1 B-spline 100 k, out=", "W1", "swept-batch", w1_out, True),
            ("W1 new result array", "W1", "swept-batch", w1, False),
            ("W1 (C++ fresh output)", "W1", "swept-batch-fresh", w1, False),
            ("W1 (C++ fresh, huge pages)", "W1", "swept-batch-fresh-hugepage", w1, False),
            ("W3 revolution via model", "W3", "swept-model", w3, True)]
    for label, w, cpp_peer, py, judged in rows:
        cpp = cpp_results.get((w, cpp_peer))
        if cpp is None:
            lines.append("%-28s %-26s (no C++ figure)" % (label, cpp_peer))
            goals_met = False
            continue
        ratio = py["median"] / cpp["median"]
        goal = GOALS[w]
        ok = ratio <= goal
        if judged and not ok:
            goals_met = False
        unit = "M pts/s" if w == "W1" else "M tri/s"
        lines.append("%-28s %-26s %8.2f %-7s %8.2f %-7s %12.3f %5.1fx %s" % (
            label, cpp_peer, cpp["rate"] * 1e-6, unit, py["rate"] * 1e-6, unit, ratio, goal,
            ("PASS" if ok else "FAIL") if judged else ("(pass)" if ok else "(fail)") + " for reference"))
    for line in lines:
        print(line)
    base, checks_row = cpp_results.get(("W1", "swept-batch")), cpp_results.get(("W1", "swept-binding-checks"))
    huge = cpp_results.get(("W1", "swept-batch-fresh-hugepage"))
    if base and checks_row and huge:
        print("W1 Python - C++ (reused output): %+.3f s; of it the binding's two passes over u (C++ alone): %.3f s, "
              "a fresh output as NumPy allocates it (C++ fresh-hugepage - reused): %+.3f s"
              % (w1["median"] - base["median"], checks_row["median"], huge["median"] - base["median"]))
    print()
    print("NumPy de Boor (W1, same curve and parameters%s): %.3f M points/s; swept from Python is %.1fx faster"
          % (", " + deboor["note"].split(",", 2)[-1] if args.deboor_stride > 1 else "", deboor["rate"] * 1e-6,
             w1["rate"] / deboor["rate"]))
    if geomdl is not None:
        print("geomdl (W1, every %d-th parameter): %.4f M points/s; swept from Python is %.0fx faster"
              % (args.geomdl_stride, geomdl["rate"] * 1e-6, w1["rate"] / geomdl["rate"]))
    else:
        print("geomdl: not available here (Debian has no python3-geomdl, npm no geomdl; see the lines above)")
    if quick:
        print("QUICK sizes: not figures to report; the goals are not judged (the exit status follows the checks)")
    if checks.failed:
        print("a check FAILED (see stderr)")
    return 0 if (goals_met or quick) and not checks.failed else 1  # QUICK sizes judge the checks only


if __name__ == "__main__":
    sys.exit(main())
