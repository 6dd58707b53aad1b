//! The size guard's estimate of what a simulation's runs hold, against the bytes they really
//! allocate, counted by a global allocator (exact and the same on every machine, unlike resident
//! memory, which sees only the pages a run has touched and which some kernels and sandboxes
//! report late or not at all for short runs).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use fvk_sce::langevin::config::run_memory_bytes;
use fvk_sce::langevin::sim::{simulate, Integrator, Quiet, SimConfig};
use fvk_sce::modes::ModeKind;

/// The system allocator, counting the bytes live now and the most ever live.
struct Counting;

static LIVE: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        let p = unsafe { System.alloc_zeroed(layout) };
        if !p.is_null() {
            let now = LIVE.fetch_add(layout.size(), Ordering::SeqCst) + layout.size();
            PEAK.fetch_max(now, Ordering::SeqCst);
        }
        p
    }
    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        unsafe { System.dealloc(p, layout) };
        LIVE.fetch_sub(layout.size(), Ordering::SeqCst);
    }
    unsafe fn realloc(&self, p: *mut u8, layout: Layout, new: usize) -> *mut u8 {
        let q = unsafe { System.realloc(p, layout, new) };
        if !q.is_null() {
            if new >= layout.size() {
                let now =
                    LIVE.fetch_add(new - layout.size(), Ordering::SeqCst) + new - layout.size();
                PEAK.fetch_max(now, Ordering::SeqCst);
            } else {
                LIVE.fetch_sub(layout.size() - new, Ordering::SeqCst);
            }
        }
        q
    }
}

#[global_allocator]
static ALLOC: Counting = Counting;

/// The most bytes live above the start while `runs` runs of half-width `n` take two steps
/// and their checkpoint is serialised, as `simulate --out` does.
fn peak_above_start(n: usize, runs: usize) -> usize {
    let cfg = SimConfig {
        g: 0.1,
        n,
        modes: ModeKind::Square,
        dt: 1e-5,
        steps: 2,
        burn_in: 1,
        runs,
        seed: 1,
        integrator: Integrator::ExpLm,
        linear: false,
        first_run: 0,
        sce_start: false,
        corr_lags: None,
        precision: Default::default(),
        noise: Default::default(),
    };
    let start = LIVE.load(Ordering::SeqCst);
    PEAK.store(start, Ordering::SeqCst);
    let (ck, _) = simulate(&cfg, None, 1, &Quiet, &mut |ck| {
        let bytes = serde_json::to_vec(ck).unwrap();
        drop(bytes);
        Ok(())
    })
    .unwrap();
    drop(ck);
    PEAK.load(Ordering::SeqCst) - start
}

// One test in this binary, so that no other test's allocations enter the counts.
#[test]
fn the_estimate_bounds_the_bytes_runs_allocate_and_is_not_loose() {
    for n in [4usize, 32, 128] {
        let runs = 16;
        // Warm rayon's pool and the FFT planner's caches, which a first call allocates once.
        peak_above_start(n, 1);
        let per_run =
            (peak_above_start(n, runs) - peak_above_start(n, 1)) as f64 / (runs - 1) as f64;
        let est = run_memory_bytes(n) as f64;
        assert!(
            per_run <= est && est <= 1.5 * per_run,
            "N = {n}: a run allocates {per_run:.0} B, the estimate is {est:.0} B"
        );
    }
}
