#!/usr/bin/env python3
"""Regenerate the example outputs in the guide's chapters (docs/guide/*.md) with the current build.

Every ```text block that starts with `$ fvk-sce ...` is run (in a scratch directory, with the
release binary) and the lines after the command are replaced by what it printed (stdout, then
stderr, as a user at a terminal would see them once the run ends) and `[exit code N]`. Where the
old block elided lines (a line `...` or one starting with `…`), the new one keeps as many lines
before and after it; an old block cut without a mark is cut at its length and marked `…`; a line
the old block cut with `...` is cut after the same prefix. A block whose command takes longer
than --timeout seconds, or that is marked `<!-- keep -->` on the line before, is left as it is
and listed. Each file runs in a scratch directory of its own, its blocks in order (so a block may
read what an earlier one of the same file wrote).
Usage: python3 docs/regen_usage.py [--timeout 120] [--bin PATH] [FILE ...]
"""

import argparse
import glob
import os
import shlex
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def elide(new, old):
    """`new` cut like `old`: the head and tail around an old elision line (`...` or one that
    starts with `…`), and a line cut where the old one was cut (it ended in `...` after the
    same prefix)."""
    old = [l for l in old if not l.startswith("[exit code")]
    cuts = [l[:-3] for l in old if l.endswith("...") and len(l) > 3]
    out = []
    for l in new:
        c = next((c for c in cuts if l.startswith(c) and len(l) > len(c) + 3), None)
        out.append(c + "..." if c is not None else l)
    new = out
    marks = [k for k, l in enumerate(old) if l.strip() == "..." or l.startswith("…")]
    if len(marks) == 1:
        k = marks[0]
        tail = len(old) - k - 1
        if len(new) > k + tail + 1:
            new = new[:k] + [old[k]] + (new[len(new) - tail:] if tail else [])
    elif not marks and len(old) > 0 and len(new) > len(old) + 5:
        # The old block was cut without a mark: keep its length and mark the cut.
        new = new[:len(old)] + ["…"]
    return new


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "target", "release", "fvk-sce"))
    ap.add_argument("files", nargs="*", help="markdown files (default: every chapter of docs/guide)")
    a = ap.parse_args()
    files = a.files or sorted(glob.glob(os.path.join(HERE, "guide", "*.md")))
    for f in files:
        regen(f, a)


def regen(path, a):
    """Rerun every example block of `path` and write the file back."""
    text = open(path).read()
    lines = text.split("\n")
    out, i, kept = [], 0, []
    scratch = tempfile.mkdtemp(prefix="fvk-usage-")
    while i < len(lines):
        line = lines[i]
        out.append(line)
        starts = line.strip() == "```text" and i + 1 < len(lines)
        if not (starts and lines[i + 1].startswith("$ fvk-sce ")):
            i += 1
            continue
        j = i + 1
        while j < len(lines) and lines[j].strip() != "```":
            j += 1
        cmd = lines[i + 1][2:]
        keep = i > 0 and "<!-- keep -->" in lines[i - 1]
        new = None
        if not keep:
            argv = shlex.split(cmd)
            argv[0] = os.path.abspath(a.bin)
            try:
                p = subprocess.run(argv, cwd=scratch, capture_output=True, text=True,
                                   timeout=a.timeout)
                # Progress lines (carriage-return updates) are not part of the example.
                err = "\n".join(l.split("\r")[-1] for l in p.stderr.rstrip("\n").split("\n")
                                if l.strip())
                new = (p.stdout.rstrip("\n") + ("\n" + err if err else "")).strip("\n")
                new = elide(new.split("\n") if new else [], lines[i + 2:j])
                new.append(f"[exit code {p.returncode}]")
            except subprocess.TimeoutExpired:
                kept.append(f"timeout: {cmd}")
        else:
            kept.append(f"kept: {cmd}")
        out.append(lines[i + 1])
        if new is None:
            out.extend(lines[i + 2:j])
        else:
            out.extend(new)
        out.append(lines[j] if j < len(lines) else "```")
        i = j + 1
    open(path, "w").write("\n".join(out))
    for k in kept:
        print(f"{os.path.basename(path)}: {k}", file=sys.stderr)


if __name__ == "__main__":
    main()
