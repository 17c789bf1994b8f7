//! A bounded run of the parser fuzzing (see `tests/fuzz_support/mod.rs`; long runs:
//! `cargo run --release -p fcgrasp-io --example fuzz_parsers -- --inputs 100000`), and the
//! inputs earlier runs found, kept in `tests/fuzz-regressions/`.

mod fuzz_support;

use std::path::Path;

use fuzz_support::*;

#[global_allocator]
static ALLOCATOR: CountingAllocator = CountingAllocator;

/// Inputs per parser in CI.
const INPUTS: usize = 10_000;

#[test]
fn the_seeds_are_valid_files() {
    for target in TARGETS {
        for seed in target.seeds() {
            assert!(target.parse(&seed), "{}", target.name());
        }
    }
}

#[test]
fn every_parser_survives_random_and_mutated_input() {
    for target in TARGETS {
        let report = run(target, INPUTS, 1, |_| {});
        let name = target.name();
        assert_eq!(report.inputs, INPUTS);
        assert!(report.panics.is_empty(), "{name}: {:?}", report.panics);
        // Some mutations keep a file valid: the inputs reach the end of the parsers.
        assert!(report.accepted > 0, "{name}: no input accepted");
        assert!(report.accepted < INPUTS, "{name}: every input accepted");
        let (memory, len, k) = report.worst_memory;
        assert!(
            memory <= memory_bound(len),
            "{name}: input {k} of {len} bytes took {memory} bytes"
        );
    }
}

#[test]
fn the_inputs_earlier_runs_found_are_errors() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fuzz-regressions");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e != "md"))
        .collect();
    files.sort();
    assert!(files.len() >= 4, "{files:?}");
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let target = Target::of_file(&name).unwrap_or_else(|| panic!("{name}: no target"));
        let bytes = std::fs::read(&path).unwrap();
        let base = reset_peak();
        assert!(!target.parse(&bytes), "{name} is accepted");
        let memory = peak_above(base);
        assert!(
            memory <= memory_bound(bytes.len()),
            "{name}: {memory} bytes"
        );
    }
}
