//! Library errors as Python exceptions: bad input (exit code 2 at the CLI) →
//! [`InvalidArgument`] (a `ValueError`), a numerical failure → [`ConvergenceError`], with the
//! CLI's flag syntax turned into keywords.

use fvk_sce::error::Param;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyType;

pyo3::create_exception!(
    fvk_sce,
    InvalidArgument,
    PyValueError,
    "An argument outside its valid range (what the CLI refuses with exit code 2). A ValueError \
     whose message reads \"invalid PARAM = VALUE: VALID\"; `.param` is the keyword argument's \
     name, `.value` the offending value as the message writes it, `.valid` what would have been \
     valid."
);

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

/// The three parts of an [`InvalidArgument`] beside its message.
struct Parts {
    param: Option<String>,
    value: Option<String>,
    valid: Option<String>,
}

impl Parts {
    /// From a message "invalid PARAM = VALUE: VALID" (the form of every bad-input message).
    fn of_message(msg: &str) -> Self {
        let parsed = msg.strip_prefix("invalid ").and_then(|rest| {
            let (param, rest) = rest.split_once(" = ")?;
            let (value, valid) = rest.split_once(": ")?;
            Some((param.to_string(), value.to_string(), valid.to_string()))
        });
        match parsed {
            Some((param, value, valid)) => Parts {
                param: Some(param),
                value: Some(value),
                valid: Some(valid),
            },
            None => Parts {
                param: None,
                value: None,
                valid: None,
            },
        }
    }

    /// From the library's structured error where it has one, else from its message.
    fn of_error(e: &fvk_sce::Error, msg: &str) -> Self {
        match e {
            fvk_sce::Error::Invalid {
                param,
                value,
                valid,
            } => Parts {
                param: Some(param.name().to_string()),
                value: Some(value.clone()),
                valid: Some(python_words(
                    &valid.describe(param.name(), &|p: Param| p.name().to_string()),
                )),
            },
            _ => Parts::of_message(msg),
        }
    }

    /// An [`InvalidArgument`] with `msg` and these parts as attributes.
    fn into_err(self, msg: String) -> PyErr {
        Python::with_gil(|py| {
            let err = InvalidArgument::new_err(msg);
            let v = err.value(py);
            // Setting attributes on a fresh exception instance cannot fail in practice.
            let _ = v.setattr("param", self.param);
            let _ = v.setattr("value", self.value);
            let _ = v.setattr("valid", self.valid);
            err
        })
    }
}

/// The exception types with their attributes' class-level defaults (None), so that an instance
/// made in Python without them still has them.
pub fn add_exceptions(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    let defaults = |t: &Bound<'_, PyType>, names: &[&str]| -> PyResult<()> {
        for n in names {
            t.setattr(*n, py.None())?;
        }
        Ok(())
    };
    let t = py.get_type::<InvalidArgument>();
    defaults(&t, &["param", "value", "valid"])?;
    m.add("InvalidArgument", t)?;
    let t = py.get_type::<ConvergenceError>();
    defaults(&t, &["message", "exit_code", "method", "reached"])?;
    m.add("ConvergenceError", t)?;
    Ok(())
}

/// Exit code 2 (bad input) → [`InvalidArgument`]; everything else → `ConvergenceError` with
/// `.message` and `.exit_code`. Written against `exit_code()` and `Display` (and the fields of
/// `Error::Invalid` where they are there), so that it survives changes of the error's variants.
/// No advice naming a keyword: [`to_pyerr_in`] adds the advice the raising function can take.
pub fn to_pyerr(e: fvk_sce::Error) -> PyErr {
    to_pyerr_in(e, &[])
}

/// [`to_pyerr`] for a function with the keywords `keywords`: a numerical failure's message
/// ends with the advice the CLI gives, worded for Python, where it names only keywords the
/// function has ("use tol >= 6e-14" for `lattice`, not for the screened `continuum`).
pub fn to_pyerr_in(e: fvk_sce::Error, keywords: &[&str]) -> PyErr {
    let code = e.exit_code();
    let mut msg = python_words(&e.to_string());
    if code == 2 {
        return Parts::of_error(&e, &msg).into_err(msg);
    }
    let (method, reached) = match &e {
        fvk_sce::Error::NotConverged { method, reached } => {
            if let Some(a) = advice(reached, keywords) {
                msg = format!("{msg}; {a}");
            }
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

/// What a Python user can change after `reached`, as the CLI advises it (src/app/words.rs)
/// with keywords for flags; `None` where the advice would name a keyword not in `keywords`.
fn advice(reached: &fvk_sce::error::Reached, keywords: &[&str]) -> Option<String> {
    use fvk_sce::error::Reached;
    let has = |k: &str| keywords.contains(&k);
    let (text, needs): (String, &[&str]) = match reached {
        Reached::Stalled { tol, min_tol, .. } => (
            format!("tol = {tol:e} is below what rounding allows here; use tol >= {min_tol:.0e}"),
            &["tol"],
        ),
        Reached::Residual { .. } | Reached::Integrator { .. } => ("loosen tol".into(), &["tol"]),
        Reached::NonFinite { .. } => ("use iteration=\"baseline\"".into(), &["iteration"]),
        Reached::RoundingFloor { .. } => (
            "the amplitude collapses for white noise at g = 0 with several components (the \
             SCSA's, as in the continuum); use g > 0"
                .into(),
            &["g"],
        ),
        Reached::Bracket { tol, min_tol, .. } => (
            format!(
                "a tolerance of {tol:e} is below what the shooting function resolves; use \
                 tol >= {min_tol:e}"
            ),
            &["tol"],
        ),
        Reached::Precision { min_tol, .. } => (format!("use tol >= {min_tol:e}"), &["tol"]),
        Reached::NoSignChange { .. } => ("check g and the cut-off".into(), &["g", "cutoff"]),
        Reached::TooFewPoints { .. } => ("use a larger n".into(), &["n"]),
        Reached::BlowUp {
            integrator, limit, ..
        } => (blow_up(integrator, limit), &["dt", "integrator"]),
        _ => return None,
    };
    needs.iter().all(|k| has(k)).then_some(text)
}

/// After a blow-up: the step limit and what to try, in keywords (src/app/words.rs's
/// `blow_up` for the CLI).
fn blow_up(name: &str, limit: &fvk_sce::langevin::advice::StepLimit) -> String {
    use fvk_sce::langevin::advice::StepLimit;
    match *limit {
        StepLimit::LinearExplicit {
            limit,
            suggested_dt,
        } => format!(
            "{name} is stable below 2/max(g|n|^4) = {limit:.2e} here: try dt={suggested_dt:.1e}, \
             or integrator=\"exp\" (exact for any dt)"
        ),
        StepLimit::LinearExact { g } => format!(
            "{name} is exact for the linear model at any dt, so the amplitude itself passed the \
             1e6 guard (g = {} is very small): increase g",
            fvk_sce::error::Short(g)
        ),
        StepLimit::Cubic {
            limit,
            gamma_max,
            suggested_dt,
            exp_lm_dt,
        } => {
            let (bound, tail) = match exp_lm_dt {
                None => ("0.8", String::new()),
                Some(e) => ("0.55", format!(", or integrator=\"exp-lm\", dt={e:.1e}")),
            };
            format!(
                "{name} is stable below about {bound}/max(Gamma_n) = {limit:.1e} here (max \
                 Gamma_n = {gamma_max:.3e}): try dt={suggested_dt:.1e}{tail}"
            )
        }
        StepLimit::Stabilised {
            limit,
            suggested_dt,
            exp_lm_dt,
            ..
        } => format!(
            "{name} is at the cubic term's own limit (blow-ups seen from about {limit:.1e} \
             here): try dt={suggested_dt:.1e}, or integrator=\"exp-lm\", dt={exp_lm_dt:.1e}"
        ),
        StepLimit::Unknown { suggested_dt } => format!("try dt={suggested_dt:.1e}"),
    }
}

/// [`to_pyerr`] for a library check whose message names the argument `from` where the Python
/// keyword is `to` (the library says "order" for the continuum's series order).
pub fn to_pyerr_as(e: fvk_sce::Error, from: &str, to: &str) -> PyErr {
    if e.exit_code() == 2 {
        let msg = python_words(&e.to_string());
        let mut parts = Parts::of_error(&e, &msg);
        let head = format!("invalid {from} = ");
        if let Some(rest) = msg.strip_prefix(&head) {
            let (a, b) = (format!(" {from} "), format!(" {to} "));
            parts.param = Some(to.to_string());
            parts.valid = parts.valid.map(|v| v.replace(&a, &b));
            return parts.into_err(format!("invalid {to} = {}", rest.replace(&a, &b)));
        }
        return parts.into_err(msg);
    }
    to_pyerr(e)
}

/// An [`InvalidArgument`] for a check made here: "invalid NAME = VALUE: RANGE".
pub fn invalid(name: &str, value: impl std::fmt::Display, range: &str) -> PyErr {
    let value = value.to_string();
    let msg = format!("invalid {name} = {value}: {range}");
    Parts {
        param: Some(name.to_string()),
        value: Some(value),
        valid: Some(range.to_string()),
    }
    .into_err(msg)
}
