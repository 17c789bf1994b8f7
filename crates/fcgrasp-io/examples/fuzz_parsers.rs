//! Long fuzz runs of every parser (the bounded CI run is `tests/fuzz.rs`):
//!
//! ```text
//! cargo run --release -p fcgrasp-io --example fuzz_parsers -- --inputs 100000 --seed 1
//!     [--target polygon|gripper|obj|stl-ascii|stl-binary|off|ply-ascii|ply-binary]
//!     [--trace FILE] [--save DIR]
//! ```
//!
//! Per parser: inputs, accepted, panics, the largest memory peak over its input's length, the
//! slowest input, the time. `--trace FILE` writes each input to FILE before parsing it, so that
//! an abort leaves the input that caused it; `--save DIR` writes each input that panicked to
//! `DIR/TARGET-seed-S-input-K` (for `tests/fuzz-regressions/`). Exit status 1 when a parser panicked or exceeded
//! the memory bound, or an input took more than a second.

#[path = "../tests/fuzz_support/mod.rs"]
mod fuzz_support;

use fuzz_support::*;

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

fn main() {
    let mut inputs = 10_000;
    let mut seed = 1;
    let mut only: Option<String> = None;
    let mut trace: Option<String> = None;
    let mut save: Option<String> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().unwrap_or_else(|| panic!("{a} needs a value"));
        match a.as_str() {
            "--inputs" => inputs = value().parse().expect("--inputs N"),
            "--seed" => seed = value().parse().expect("--seed S"),
            "--target" => only = Some(value()),
            "--trace" => trace = Some(value()),
            "--save" => save = Some(value()),
            other => panic!("unknown argument {other}"),
        }
    }
    // Panics are counted and reported below, not printed one by one.
    std::panic::set_hook(Box::new(|_| {}));
    let mut failed = false;
    println!("parser      inputs  accepted  panics  worst memory (bytes / input bytes)  slowest (ms)  time (s)");
    for target in TARGETS {
        if only.as_deref().is_some_and(|o| o != target.name()) {
            continue;
        }
        let start = std::time::Instant::now();
        let report = run(target, inputs, seed, |bytes| {
            if let Some(path) = &trace {
                std::fs::write(path, bytes).expect("--trace file");
            }
        });
        let (memory, len, k) = report.worst_memory;
        let over = memory > memory_bound(len);
        let slow = report.slowest.0 > 1.0;
        println!(
            "{:<10} {:>7} {:>9} {:>7}  {:>12} / {:<8} (input {k}){}  {:>10.3}{}  {:>8.2}",
            target.name(),
            report.inputs,
            report.accepted,
            report.panics.len(),
            memory,
            len,
            if over { " OVER" } else { "" },
            report.slowest.0 * 1e3,
            if slow { " SLOW" } else { "" },
            start.elapsed().as_secs_f64()
        );
        for (k, message, bytes) in &report.panics {
            println!("  panic on input {k}: {message}");
            if let Some(dir) = &save {
                let path = format!("{dir}/{}-seed-{seed}-input-{k}", target.name());
                std::fs::write(&path, bytes).expect("--save directory");
            }
        }
        failed |= !report.panics.is_empty() || over || slow;
    }
    std::process::exit(i32::from(failed));
}
