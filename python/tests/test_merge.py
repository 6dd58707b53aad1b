"""merge: checkpoints of disjoint run ranges, from simulate(checkpoint=True) or files of
`fvk-sce simulate --out`, combine into one simulation bit for bit; the same as the CLI's merge."""

import pickle
import subprocess

import numpy as np
import pytest

import fvk_sce
from conftest import CLI, cli_json

KW = dict(g=0.1, n=3, dt=1e-3, steps=3000, integrator="exp-lm", seed=5, progress=False)


def same(a, b, skip=("steps_per_second", "checkpoint")):
    """Equal key by key, arrays exactly (nan equal to nan)."""
    assert set(a) == set(b)
    for k in a:
        if k in skip:
            continue
        x, y = a[k], b[k]
        if isinstance(x, np.ndarray):
            np.testing.assert_array_equal(x, y, err_msg=k)
        elif isinstance(x, dict):
            same(x, y, skip=())
        elif isinstance(x, list):
            assert len(x) == len(y), k
            for u, v in zip(x, y):
                same(u, v, skip=()) if isinstance(u, dict) else np.testing.assert_array_equal(u, v)
        else:
            assert x == y or (x != x and y != y), k


@pytest.mark.parametrize("split", [[4], [2, 2], [1, 2, 1]])
def test_merged_ranges_equal_one_simulation_bit_for_bit(split):
    whole = fvk_sce.simulate(**KW, runs=4, correlations=True, checkpoint=True)
    parts, first = [], 0
    for runs in split:
        parts.append(fvk_sce.simulate(**KW, runs=runs, first_run=first, correlations=True,
                                      checkpoint=True)["checkpoint"])
        first += runs
    m = fvk_sce.merge(parts[::-1])  # any order
    assert m["checkpoint"] == whole["checkpoint"]
    same(m, whole)
    assert m["runs"] == 4 and np.isnan(m["steps_per_second"]) and whole["steps_per_second"] > 0
    assert isinstance(whole["checkpoint"], bytes) and "correlations" in m


def test_checkpoint_is_only_there_when_asked_and_survives_pickling():
    assert "checkpoint" not in fvk_sce.simulate(**KW, runs=2)
    r = fvk_sce.simulate(**KW, runs=2, checkpoint=True)
    back = pickle.loads(pickle.dumps(r["checkpoint"]))
    same(fvk_sce.merge([back]), r)
    # The result dict itself is accepted too.
    same(fvk_sce.merge([r]), r)


def test_merge_equals_the_cli_merge_of_the_same_files(tmp_path):
    files = []
    for first in (0, 2):
        f = tmp_path / f"part{first}.json"
        subprocess.run([str(CLI), "simulate", "--g", "0.1", "--n", "3", "--dt", "1e-3",
                        "--steps", "3000", "--integrator", "exp-lm", "--seed", "5",
                        "--runs", "2", "--first-run", str(first), "--out", str(f)],
                       check=True, capture_output=True)
        files.append(f)
    doc = cli_json("merge", *files, "--out", tmp_path / "all.json")
    m = fvk_sce.merge([files[0], str(files[1])])  # PathLike and str
    assert m["checkpoint"] == (tmp_path / "all.json").read_bytes()
    for k in ["S", "S_err", "S_mode", "S_mode_err"]:
        np.testing.assert_array_equal(m[k], np.array(doc[k]), err_msg=k)
    for k in ["g", "n", "dt", "steps", "burn_in", "runs", "seed", "integrator", "stationarity_z"]:
        assert m[k] == doc[k], k
    assert doc["steps_per_second"] is None and np.isnan(m["steps_per_second"])
    for ray, cray in zip(m["angles"], doc["angles"]):
        assert list(ray["S"]) == cray["S"] and ray["fit"] == cray["fit"]
    # And Python's checkpoints are the CLI's: the same run from Python merges with the file.
    py = fvk_sce.simulate(**KW, runs=2, first_run=2, checkpoint=True)
    assert fvk_sce.merge([files[0], py])["checkpoint"] == m["checkpoint"]


def test_merge_refuses_what_does_not_combine(tmp_path):
    a = fvk_sce.simulate(**KW, runs=2, checkpoint=True)["checkpoint"]
    cases = [
        ([], "give at least one"),
        ([a, a], "overlapping run ranges at run 0"),
        ([a, fvk_sce.simulate(**{**KW, "seed": 6}, runs=2, first_run=2,
                              checkpoint=True)["checkpoint"]], "must share"),
        ([a, b"{not json"], "is not a valid checkpoint"),
        ([tmp_path / "missing.json"], "cannot be read"),
    ]
    for items, text in cases:
        with pytest.raises(fvk_sce.InvalidArgument, match=text) as e:
            fvk_sce.merge(items)
        assert e.value.param == "checkpoints", items
    with pytest.raises(TypeError, match="^checkpoints\\[1\\] must be checkpoint bytes.*not int$"):
        fvk_sce.merge([a, 3])
