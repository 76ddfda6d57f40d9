"""Pixel and span arrays: int64 numpy arrays over the very list the library returned (no copy),
equal to the CLI's --json answer, owned by the array (they outlive the call and every other
object), freed with it, and made by several threads at once."""
import gc
import os
import threading
import tracemalloc

import numpy as np
import pytest

import softgfx
from softgfx import _core
from conftest import cli_json

POLYGON = [(0, 0), (10, 0), (10, 6), (5, 2), (0, 6)]

# Each function, the CLI words for the same input, the key of its --json list and the columns.
CASES = [
    (lambda: softgfx.draw_line(-5, -3, 40, 12), ["draw", "line", -5, -3, 40, 12], "pixels", 2),
    (lambda: softgfx.draw_line(0, 0, 7, 30, algo="dda"), ["draw", "line", 0, 0, 7, 30, "--algo", "dda"], "pixels", 2),
    (lambda: softgfx.draw_circle(3, -2, 17), ["draw", "circle", 3, -2, 17], "pixels", 2),
    (lambda: softgfx.draw_circle(0, 0, 9, algo="polygon", segments=7),
     ["draw", "circle", 0, 0, 9, "--algo", "polygon", "--segments", 7], "pixels", 2),
    (lambda: softgfx.draw_ellipse(1, 2, 12, 5), ["draw", "ellipse", 1, 2, 12, 5], "pixels", 2),
    (lambda: softgfx.fill_polygon(POLYGON, rule="nonzero"),
     ["fill", "polygon", "0,0 10,0 10,6 5,2 0,6", "--rule", "nonzero"], "spans", 3),
]


def _address(a):
    return a.__array_interface__["data"][0]


@pytest.mark.parametrize("call,words,key,columns", CASES)
def test_the_array_is_the_librarys_list_and_the_clis_answer(call, words, key, columns):
    a = call()
    assert a.dtype == np.int64 and a.ndim == 2 and a.shape[1] == columns and len(a) > 0
    # Not numpy's memory: the array's base is the capsule that owns the library's vector, and the
    # array starts at that vector's first element (a copy would have a buffer of its own).
    assert not a.flags.owndata
    assert type(a.base).__name__ == "PyCapsule"
    assert _address(a) == _core._rows_address(a.base)
    assert a.strides == (8 * columns, 8) and a.flags.c_contiguous
    np.testing.assert_array_equal(a, np.array(cli_json(*words)[key], dtype=np.int64))


def test_the_trace_comes_with_the_same_shared_pixels():
    pixels, trace = softgfx.draw_line(0, 0, 8, 3, trace=True)
    ref = cli_json("draw", "line", 0, 0, 8, 3, "--trace")
    assert _address(pixels) == _core._rows_address(pixels.base)
    np.testing.assert_array_equal(pixels, ref["pixels"])
    assert trace == ref["trace"]


def test_no_copy_is_made_of_a_long_list():
    # numpy reports its array allocations to tracemalloc: a copy of 2·10^6 pixels (32 MB), or a
    # list of Python ints on the way, would raise the traced peak by tens of megabytes.
    n = 2_000_001
    tracemalloc.start()
    try:
        tracemalloc.reset_peak()
        a = softgfx.draw_line(-1_000_000, 0, 1_000_000, 1)
        _, peak = tracemalloc.get_traced_memory()
        assert a.shape == (n, 2) and a.nbytes == 16 * n
        assert peak < 1_000_000, peak
        # (and the measure does see a copy: the same list copied by numpy)
        tracemalloc.reset_peak()
        b = a.copy()
        _, peak_copy = tracemalloc.get_traced_memory()
        assert peak_copy >= a.nbytes
    finally:
        tracemalloc.stop()
    # The line's own values: x runs from -10^6 to 10^6, y steps from 0 to 1 at the middle.
    assert a[0].tolist() == [-1_000_000, 0] and a[-1].tolist() == [1_000_000, 1]
    np.testing.assert_array_equal(a[:, 0], np.arange(-1_000_000, 1_000_001))
    np.testing.assert_array_equal(b, a)


def test_arrays_outlive_the_call_and_each_other():
    a = softgfx.draw_circle(0, 0, 50)
    spans = softgfx.fill_polygon(POLYGON)
    view, span_rows = a[::3], spans[1:]
    expected, expected_spans = a[::3].copy(), spans[1:].copy()
    del a, spans
    gc.collect()
    for _ in range(20):  # reuse of freed memory would show in the views
        softgfx.draw_circle(5, 5, 50)
        softgfx.fill_polygon([(0, 0), (30, 0), (0, 30)])
    np.testing.assert_array_equal(view, expected)
    np.testing.assert_array_equal(span_rows, expected_spans)
    # Each call's array is its own: writing into one changes no other.
    x = softgfx.draw_line(0, 0, 5, 2)
    y = softgfx.draw_line(0, 0, 5, 2)
    x[0] = (99, 99)
    assert y[0].tolist() == [0, 0] and not np.shares_memory(x, y)


def _rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def test_the_list_is_freed_with_its_last_array():
    for _ in range(3):
        softgfx.draw_line(0, 0, 1_000_000, 3)
    gc.collect()
    start = _rss_bytes()
    for _ in range(60):  # 16 MB a list: kept, 60 lists would be ~1 GB
        a = softgfx.draw_line(0, 0, 1_000_000, 3)
        view = a[10:]
        del a
        assert view[0].tolist() == [10, 0]
        del view
    gc.collect()
    grown = _rss_bytes() - start
    assert grown < 64 * 1024 * 1024, grown


def test_threads_draw_at_once():
    lines = [(i, -i, 300 + 7 * i, 100 - 3 * i) for i in range(8)]
    reference = [softgfx.draw_line(*l) for l in lines]
    results, errors = {}, []

    def work(k):
        try:
            for r in range(25):
                i = (k + r) % len(lines)
                got = softgfx.draw_line(*lines[i])
                if not np.array_equal(got, reference[i]):
                    errors.append((k, i))
            results[k] = softgfx.fill_polygon([(0, 0), (40 + k, 0), (0, 40)])
        except Exception as e:  # reported below
            errors.append(e)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors
    for k, spans in results.items():
        np.testing.assert_array_equal(spans, softgfx.fill_polygon([(0, 0), (40 + k, 0), (0, 40)]))
