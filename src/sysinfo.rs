//! What the machine offers: its physical memory, read once per call from /proc/meminfo, so
//! that solvers can refuse sizes that would not fit before allocating them ([`check_fits`], the
//! one size guard every size-driven allocation goes through); and the process's CPU time, the
//! measure of cost on a shared machine.

use crate::error::{Error, Param, Range, Result};

/// Physical memory of this machine in bytes (MemTotal of /proc/meminfo; 24 GiB if unreadable,
/// the size of the machine this crate was developed on).
pub fn machine_memory() -> u128 {
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal:"))
                .and_then(|l| {
                    l.split_whitespace()
                        .nth(1)
                        .and_then(|v| v.parse::<u128>().ok())
                })
        })
        .map(|kib| kib * 1024)
        .unwrap_or(24 << 30)
}

/// Bytes a job may use: 80 % of [`machine_memory`], leaving room for the rest of the system.
pub fn memory_budget() -> u128 {
    machine_memory() * 8 / 10
}

/// Bytes one point of a grid or curve costs in a result: the point itself and one serialised
/// copy of it (the JSON of `--json`, or the Python objects the bindings build). Measured as the
/// peak resident memory at 10⁶ points, over that at 2: `continuum --json` 0.35 KiB per point
/// (shooting included), Python's `continuum` 0.92 KiB and `zero_d` 0.77 KiB; this rounds the
/// largest up.
pub const BYTES_PER_POINT: u128 = 1024;

/// Refuse a size before allocating it: `Err` naming `param` = `value` when `bytes(value)`, the
/// memory the size needs, exceeds [`memory_budget`], with the largest value that fits
/// ([`largest_fitting`]).
///
/// # Errors
/// [`Error::Invalid`] with [`Range::Memory`].
pub fn check_fits(param: Param, value: usize, bytes: impl Fn(usize) -> u128) -> Result<()> {
    let need = bytes(value);
    if need <= memory_budget() {
        return Ok(());
    }
    Err(Error::bad(
        param,
        value,
        Range::Memory {
            need_gib: gib(need),
            have_gib: gib(machine_memory()),
            max: largest_fitting(value, bytes),
        },
    ))
}

/// The largest x <= `value` with `bytes(x)` within [`memory_budget`] (0 if none), by bisection:
/// `bytes` must not decrease with x.
pub fn largest_fitting(value: usize, bytes: impl Fn(usize) -> u128) -> usize {
    let have = memory_budget();
    if bytes(value) <= have {
        return value;
    }
    // bytes(lo) fits (or lo = 0), bytes(hi) does not.
    let (mut lo, mut hi) = (0usize, value);
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if bytes(mid) <= have {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// Bytes as GiB, for messages.
pub fn gib(bytes: u128) -> f64 {
    bytes as f64 / (1u64 << 30) as f64
}

/// CPU time of this process so far, user + system, summed over its threads (getrusage
/// RUSAGE_SELF), in seconds: the cost of a computation on a machine shared with other work,
/// where wall time would count the others' load too. NaN if the call fails.
pub fn cpu_seconds() -> f64 {
    // SAFETY: getrusage only writes the struct it is given, which is zero-initialised plain data.
    let mut u: libc::rusage = unsafe { std::mem::zeroed() };
    if unsafe { libc::getrusage(libc::RUSAGE_SELF, &mut u) } != 0 {
        return f64::NAN;
    }
    let t = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
    t(u.ru_utime) + t(u.ru_stime)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_largest_fitting_size_is_the_last_one_within_the_budget() {
        let have = memory_budget();
        let per = 1000u128;
        let want = (have / per) as usize;
        assert_eq!(largest_fitting(usize::MAX / 2, |x| x as u128 * per), want);
        assert_eq!(largest_fitting(want, |x| x as u128 * per), want);
        assert_eq!(largest_fitting(10, |_| have + 1), 0);
        let e = check_fits(Param::Runs, want + 1, |x| x as u128 * per).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(
            e.to_string().ends_with(&format!("runs <= {want} fits")),
            "{e}"
        );
        assert!(check_fits(Param::Runs, want, |x| x as u128 * per).is_ok());
    }
}
