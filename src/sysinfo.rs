//! What the machine offers: its physical memory, read once per call from /proc/meminfo, so
//! that solvers can refuse sizes that would not fit before allocating them.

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
