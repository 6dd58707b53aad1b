//! What the machine offers: its physical memory, read once per call from /proc/meminfo, so
//! that solvers can refuse sizes that would not fit before allocating them; and the process's
//! CPU time, the measure of cost on a shared machine.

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
