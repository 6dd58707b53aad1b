"""fvk_sce.validity against the CLI's `validity --json` for the same grid (bit for bit, the same
Rust underneath), its cache (a second call reads every cell), bad input per keyword, and Ctrl-C
(a KeyboardInterrupt between saved chunks, finished work kept)."""

import _thread
import signal
import threading
import time

import numpy as np
import pytest

import fvk_sce
from conftest import cli_json

GRID = dict(g=[0.0, 1.0], n=[2], modes=["square"], budget=0.5, runs=2, seed=3)


def test_validity_matches_the_cli_bit_for_bit(tmp_path):
    py = fvk_sce.validity(**GRID, out=tmp_path / "py", progress=False)
    cli = cli_json(
        "validity", "--g", "0,1", "--n", "2", "--modes", "square", "--budget", "0.5",
        "--runs", "2", "--seed", "3", "--out", tmp_path / "cli",
    )
    assert py["cells"] == cli["cells"]
    for field in ("real", "complex"):
        z = py["zero_d"][field]
        want = cli["zero_d"][field]
        np.testing.assert_array_equal(z["excess"], [p["excess"] for p in want])
        np.testing.assert_array_equal(z["phi"], [p["phi"] for p in want])
    # The excess of the linear-dominated cell is small, the g = 0 one is not.
    e0, e1 = (c["excess_all"] for c in py["cells"])
    assert e0 > 0.05 and abs(e1) < 0.05


def test_the_advised_step_matches_the_cli_and_only_moves_the_linear_dominated_cells(tmp_path):
    grid = dict(GRID, g=[0.0, 3.0], n=[4])
    sweep = fvk_sce.validity(**grid, out=tmp_path / "sweep", progress=False)
    adv = fvk_sce.validity(**grid, out=tmp_path / "adv", progress=False, step="advised")
    cli = cli_json(
        "validity", "--g", "0,3", "--n", "4", "--modes", "square", "--budget", "0.5",
        "--runs", "2", "--seed", "3", "--step", "advised", "--out", tmp_path / "cli",
    )
    assert adv["cells"] == cli["cells"]
    (s0, s3), (a0, a3) = sweep["cells"], adv["cells"]
    # g = 0 has no linear part: the same step. g = 3 is linear-dominated: twice it, and with the
    # same budget twice the time.
    assert a0["dt"] == s0["dt"] and a3["dt"] == 2 * s3["dt"]
    assert a3["time_units"] == pytest.approx(2 * s3["time_units"], rel=1e-9)


def test_a_second_call_reads_the_cache(tmp_path):
    a = fvk_sce.validity(**GRID, out=tmp_path, progress=False)
    cache = tmp_path / "cache"
    before = {p.name: p.stat().st_mtime_ns for p in cache.iterdir()}
    b = fvk_sce.validity(**GRID, out=tmp_path, progress=False)
    assert a["cells"] == b["cells"]
    # Read, not rerun: no cache file was written again.
    assert {p.name: p.stat().st_mtime_ns for p in cache.iterdir()} == before


@pytest.mark.parametrize(
    "kw,value",
    [("g", [-1.0]), ("g", []), ("n", [1]), ("n", [65]), ("modes", ["cube"]), ("budget", 0.0),
     ("runs", 1), ("step", "fast")],
)
def test_validity_bad_input(tmp_path, kw, value):
    args = dict(GRID, out=tmp_path, progress=False)
    args[kw] = value
    with pytest.raises(ValueError, match=rf"^invalid {kw} = "):
        fvk_sce.validity(**args)


def test_keyboard_interrupt_stops_the_sweep_and_keeps_the_cache(tmp_path):
    old = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        threading.Timer(1.0, _thread.interrupt_main).start()
        t = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            fvk_sce.validity(g=[0.0], n=[12], modes=["square"], budget=100.0, runs=2,
                             out=tmp_path, progress=False)
        assert time.perf_counter() - t < 30.0
        assert any((tmp_path / "cache").iterdir()), "the finished chunk was not kept"
    finally:
        signal.signal(signal.SIGINT, old)


def test_progress_is_one_line_on_stderr_redrawn_and_cleared(tmp_path, capsys):
    fvk_sce.validity(**GRID, out=tmp_path, progress=True)
    err = capsys.readouterr().err
    assert "\rvalidity: cell 1/2 done (g = 0, N = 2)" in err
    assert "\rvalidity: cell 2/2 done (g = 1, N = 2)" in err
    assert err.endswith("\r\x1b[K") and "\n" not in err
    fvk_sce.validity(**GRID, out=tmp_path, progress=False)
    assert capsys.readouterr().err == ""


def test_the_table_is_the_clis_csv_as_columns(tmp_path):
    py = fvk_sce.validity(**GRID, out=tmp_path / "py", progress=False, csv=tmp_path / "py.csv")
    cli_csv = tmp_path / "cli.csv"
    cli_json(
        "validity", "--g", "0,1", "--n", "2", "--modes", "square", "--budget", "0.5",
        "--runs", "2", "--seed", "3", "--out", tmp_path / "cli", "--csv", cli_csv,
    )
    assert (tmp_path / "py.csv").read_text() == cli_csv.read_text()
    t = py["table"]
    lines = cli_csv.read_text().splitlines()
    header, rows = lines[0].split(","), [ln.split(",") for ln in lines[1:]]
    assert list(t) == header and all(len(t[k]) == len(rows) for k in t)
    for j, k in enumerate(header):
        col = [r[j] for r in rows]
        if k == "modes":
            assert list(t[k]) == col
        else:
            np.testing.assert_array_equal(t[k], [float(v) if v else np.nan for v in col], k)


def test_shards_fill_the_cache_the_map_then_reads_and_status_counts(tmp_path):
    out = tmp_path / "cache"
    st = fvk_sce.validity(**GRID, out=out, status=True)
    assert (st["cells_total"], st["cells_done"], st["cache_found"]) == (2, 0, False)
    s0 = fvk_sce.validity(**GRID, out=out, progress=False, shard="0/2")
    assert [c["index"] for c in s0["cells"]] == [0] and s0["plan_cells"] == 2
    assert fvk_sce.validity(**GRID, out=out, status=True)["cells_done"] == 1
    fvk_sce.validity(**GRID, out=out, progress=False, shard="1/2")
    st = fvk_sce.validity(**GRID, out=out, status=True)
    assert st["cells_done"] == 2 and st["steps_done"] == st["steps_total"]
    whole = fvk_sce.validity(**GRID, out=tmp_path / "whole", progress=False)
    merged = fvk_sce.validity(**GRID, out=out, progress=False)
    assert merged["cells"] == whole["cells"]
    cell = dict(s0["cells"][0])
    assert cell.pop("index") == 0 and cell == whole["cells"][0]
