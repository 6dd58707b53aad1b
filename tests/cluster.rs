//! Beyond one machine (issue 22): the array scripts of docs/slurm run as M concurrent local
//! processes, with the array variables Slurm would set, give the single-process results bit for
//! bit; concurrent writers never corrupt a file; a shard killed mid-cell resumes from its last
//! saved chunk; `validity --shard` and `--status` keep their contracts.

use std::path::PathBuf;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fvk-cluster-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    d
}

#[test]
fn concurrent_writers_of_one_file_never_leave_a_mixed_or_partial_file() {
    // Eight writers rewrite the same file with contents of different lengths while a reader
    // reads it: every read must be one writer's whole text (a shared temporary name would let
    // one writer rename another's half-written file into place).
    let dir = tmp("atomic");
    let path = dir.join("cell.json");
    fvk_sce::output::write_file(&path, &"x".repeat(10)).unwrap();
    let texts: Vec<String> = (0..8)
        .map(|w| {
            format!(
                "{{\"writer\": {w}, \"pad\": \"{}\"}}",
                "y".repeat(20_000 * (w + 1))
            )
        })
        .collect();
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (bad_reads, reads, failed_writes) = std::thread::scope(|s| {
        let reader = s.spawn(|| {
            let (mut bad, mut reads) = (0, 0);
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                match std::fs::read_to_string(&path) {
                    Ok(got) if got == "x".repeat(10) || texts.contains(&got) => {}
                    _ => bad += 1,
                }
                reads += 1;
            }
            (bad, reads)
        });
        let writers: Vec<_> = texts
            .iter()
            .map(|t| {
                s.spawn(|| {
                    (0..40)
                        .filter(|_| fvk_sce::output::write_file(&path, t).is_err())
                        .count()
                })
            })
            .collect();
        let failed: usize = writers.into_iter().map(|w| w.join().unwrap()).sum();
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        let (bad, reads) = reader.join().unwrap();
        (bad, reads, failed)
    });
    assert_eq!(failed_writes, 0, "writes that failed");
    assert_eq!(bad_reads, 0, "reads of a file no writer wrote, of {reads}");
    assert!(reads > 0);
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("cell.json")],
        "temporaries left"
    );
    std::fs::remove_dir_all(&dir).ok();
}
