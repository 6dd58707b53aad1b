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
