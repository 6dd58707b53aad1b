//! What the CLI tests share: the binary, its JSON output, and the contract for bad input (exit
//! code 2, one stderr line naming the argument). Each test file that says `mod common;` compiles
//! its own copy, so a helper one file does not use is not dead code there.
#![allow(dead_code)]

use assert_cmd::Command;
use serde_json::Value;

/// The `fvk-sce` binary of this build.
pub fn fvk() -> Command {
    Command::cargo_bin("fvk-sce").unwrap()
}

/// Runs the command, expects success, and parses stdout as one JSON document.
pub fn json_of(args: &[&str]) -> Value {
    let out = fvk().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

/// Runs the command, expects exit code 2 and exactly one stderr line containing every needle.
pub fn refuses(args: &[&str], needles: &[&str]) {
    let out = fvk().args(args).output().unwrap();
    assert_eq!(out.status.code(), Some(2), "{args:?} exit code");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        err.trim_end().lines().count(),
        1,
        "{args:?}: stderr is not one line: {err}"
    );
    for n in needles {
        assert!(err.contains(n), "{args:?}: stderr {err:?} lacks {n:?}");
    }
}

/// A directory of this test's own under the system's temporary directory (`name` and the
/// process id), so that tests running side by side never share files.
pub fn temp_dir(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("fvk-{name}-{}", std::process::id()))
}

/// Runs `fvk-sce args… file` (the command writes `file`, its last argument), expects success,
/// and returns what it wrote.
pub fn written(args: &[&str], file: &std::path::Path) -> String {
    fvk().args(args).arg(file).assert().success();
    std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{args:?} wrote no {file:?}: {e}"))
}

/// [`written`] for a figure: also checks that it is one SVG document, and that every label is in
/// it.
pub fn svg_with(args: &[&str], file: &std::path::Path, labels: &[&str]) -> String {
    let body = written(args, file);
    assert!(
        body.starts_with("<svg") && body.trim_end().ends_with("</svg>"),
        "{file:?} is not one SVG document"
    );
    for label in labels {
        assert!(body.contains(label), "no {label:?} in {file:?}");
    }
    body
}

/// `fvk-sce merge inputs… --json --out out`, expected to succeed: its JSON.
pub fn merged(inputs: &[std::path::PathBuf], out: &std::path::Path) -> Value {
    let o = fvk()
        .arg("merge")
        .args(inputs)
        .args(["--json", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "merge: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("stdout is one JSON document")
}
