"""Ctrl-C during a long build raises KeyboardInterrupt soon, between
surfaces, and the module is usable afterwards; other threads run while a
long call runs (the GIL is released)."""

import _thread
import threading
import time

import numpy as np
import pytest

import swept

MANY = "".join(f"circ c{i} 64 {1 + i % 7}\nsrev s{i} 2000 c{i}\n" for i in range(60))


def test_keyboard_interrupt_stops_a_long_build():
    m = swept.Model.parse(MANY)
    started = time.monotonic()
    timer = threading.Timer(0.1, _thread.interrupt_main)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        m.build()
    elapsed = time.monotonic() - started
    timer.join()
    # One surface of 64 x 2000 quads takes a few hundredths of a second here,
    # the whole model (15 M triangles) about two seconds: the interrupt at
    # 0.1 s stops it after the surface being built.
    assert elapsed < 1.0
    assert swept.Circle(1.0).arc_length() == pytest.approx(2 * np.pi)


def test_long_calls_release_the_gil():
    c = swept.BSpline(np.random.default_rng(1).uniform(-1, 1, (200, 3)))
    t = np.linspace(*c.domain, 3_000_000)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    time.sleep(0.01)
    before = len(ticks)
    c.evaluate(t, derivatives=1)
    during = len(ticks) - before
    stop.set()
    counter.join()
    assert during > 5
