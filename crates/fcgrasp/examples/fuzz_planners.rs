//! Fuzzes both planners on random and perturbed valid inputs under random options:
//! `cargo run --release -p fcgrasp --example fuzz_planners -- --inputs 10000 --seed 1`.
//! Checks that nothing panics, every grasp verifies and pruned = exhaustive; prints the
//! slowest input and exits 1 on any failure (each failure names the input's seed).

#[allow(dead_code)]
#[path = "../src/test_rng.rs"]
mod rng;

#[allow(dead_code)]
#[path = "../tests/support/mesh.rs"]
mod mesh;

#[path = "../tests/support/fuzz.rs"]
mod fuzz;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let value = |flag: &str, default: u64| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map_or(default, |v| v.parse().expect("a whole number"))
    };
    let (inputs, seed) = (value("--inputs", 1000) as usize, value("--seed", 1));
    let start = std::time::Instant::now();
    let report = fuzz::run(inputs, seed);
    println!(
        "{} planar and {} spatial inputs, {} grasps verified, {} failures, in {:.1} s; slowest {:.3} s ({})",
        report.planar,
        report.spatial,
        report.grasps,
        report.failures.len(),
        start.elapsed().as_secs_f64(),
        report.slowest.0.as_secs_f64(),
        report.slowest.1
    );
    for f in &report.failures {
        println!("FAIL {f}");
    }
    if !report.failures.is_empty() {
        std::process::exit(1);
    }
}
