//! Library errors as Python exceptions: bad input (exit code 2 at the CLI) → `ValueError`,
//! a numerical failure → [`ConvergenceError`], with the CLI's flag syntax turned into keywords.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

pyo3::create_exception!(
    fvk_sce,
    ConvergenceError,
    PyRuntimeError,
    "A numerical method of fvk-sce failed (no convergence, a blow-up of a Langevin run, an I/O \
     failure). `.message` holds the library's whole message; `.method` the solver and \
     `.reached` how far it got (None for I/O failures); `.exit_code` the CLI's exit code (1)."
);

/// The library's message with the CLI's flag syntax removed: "invalid --g = -1" becomes
/// "invalid g = -1", "must be < --steps = 10" becomes "must be < steps = 10".
pub fn python_words(msg: &str) -> String {
    let b = msg.as_bytes();
    let mut out = String::with_capacity(msg.len());
    let mut i = 0;
    while i < b.len() {
        let at_flag = b[i] == b'-'
            && i + 2 < b.len()
            && b[i + 1] == b'-'
            && b[i + 2].is_ascii_alphabetic()
            && (i == 0 || !b[i - 1].is_ascii_alphanumeric());
        if at_flag {
            // Copy the flag name with '-' spelled '_' (Python keywords), skipping the dashes.
            i += 2;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'-') {
                let c = if b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_alphabetic() {
                    '_'
                } else {
                    b[i] as char
                };
                out.push(c);
                i += 1;
            }
            continue;
        }
        let ch = msg[i..].chars().next().expect("in bounds");
        out.push(ch);
        i += ch.len_utf8();
    }
    // "invalid q-min = …" as a keyword: q_min.
    if let Some(rest) = out.strip_prefix("invalid ") {
        if let Some(eq) = rest.find(" = ") {
            let name = rest[..eq].replace('-', "_");
            return format!("invalid {name}{}", &rest[eq..]);
        }
    }
    out
}

/// Exit code 2 (bad input) → `ValueError`; everything else → `ConvergenceError` with
/// `.message` and `.exit_code`. Written against `exit_code()` and `Display` only, so that it
/// survives changes of the error's variants.
pub fn to_pyerr(e: fvk_sce::Error) -> PyErr {
    let code = e.exit_code();
    let msg = python_words(&e.to_string());
    if code == 2 {
        return PyValueError::new_err(msg);
    }
    let (method, reached) = match &e {
        fvk_sce::Error::NotConverged { method, reached } => {
            (Some(*method), Some(reached.to_string()))
        }
        _ => (None, None),
    };
    Python::with_gil(|py| {
        let err = ConvergenceError::new_err(msg.clone());
        let v = err.value(py);
        // Setting attributes on a fresh exception instance cannot fail in practice.
        let _ = v.setattr("message", msg);
        let _ = v.setattr("exit_code", code);
        let _ = v.setattr("method", method);
        let _ = v.setattr("reached", reached);
        err
    })
}

/// [`to_pyerr`] for a library check whose message names the argument `from` where the Python
/// keyword is `to` (the library says "order" for the continuum's series order).
pub fn to_pyerr_as(e: fvk_sce::Error, from: &str, to: &str) -> PyErr {
    if e.exit_code() == 2 {
        let msg = python_words(&e.to_string());
        let head = format!("invalid {from} = ");
        if let Some(rest) = msg.strip_prefix(&head) {
            let rest = rest.replace(&format!(" {from} "), &format!(" {to} "));
            return PyValueError::new_err(format!("invalid {to} = {rest}"));
        }
        return PyValueError::new_err(msg);
    }
    to_pyerr(e)
}

/// A `ValueError` for a check made here: "invalid NAME = VALUE: RANGE".
pub fn invalid(name: &str, value: impl std::fmt::Display, range: &str) -> PyErr {
    PyValueError::new_err(format!("invalid {name} = {value}: {range}"))
}
