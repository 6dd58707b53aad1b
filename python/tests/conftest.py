"""Shared helpers: the CLI of the repository root, run with --json, for comparisons."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = pathlib.Path(os.environ.get("FVK_SCE_BIN", ROOT / "target" / "release" / "fvk-sce"))


def cli_json(*args):
    """`fvk-sce ARGS --json`, parsed (the library's numbers printed shortest-round-trip, so the
    comparison can be exact)."""
    if not CLI.exists():
        pytest.fail(f"{CLI} not found: run `cargo build --release` in {ROOT} (or set FVK_SCE_BIN)")
    out = subprocess.run(
        [str(CLI), *map(str, args), "--json"], capture_output=True, text=True, check=True
    )
    return json.loads(out.stdout)


def nan_none(x):
    """The CLI writes NaN as null: map None to nan for comparisons."""
    return float("nan") if x is None else x
