//! A bounded run of the planner fuzzer (support/fuzz.rs; the long runs use
//! `examples/fuzz_planners.rs`): a few hundred random and perturbed inputs per planner under
//! random options, in debug too. Run: `cargo test -p fcgrasp --test fuzz_planners`.

mod support;

#[test]
fn planners_survive_random_and_perturbed_inputs() {
    let report = support::fuzz::run(150, 0x5eed);
    assert_eq!(report.planar, 150);
    assert_eq!(report.spatial, 150);
    assert!(report.grasps > 300, "{report:?}");
    assert!(report.failures.is_empty(), "{:#?}", report.failures);
}

/// Inputs the fuzzer failed on, kept (planner, input seed). The four meshes failed pruned =
/// exhaustive under the μ ranking while the spatial search's normal windows had 1e-9 rad of
/// slack, below the resolution of angles near 0 from dot products (56 of 10,000 meshes of
/// `--seed 7`); with 1e-7 rad, none.
const REGRESSIONS: [(usize, u64); 4] = [
    (1, 0x83da_92fe_76c8_4d11),
    (1, 0x7381_87a4_ca1c_d63d),
    (1, 0xdd4f_b4ae_5b80_7309),
    (1, 0x3e4c_b34c_761b_c2c3),
];

#[test]
fn inputs_the_fuzzer_failed_on_pass() {
    for (dim, seed) in REGRESSIONS {
        if let Err(e) = support::fuzz::check_input(seed, dim) {
            panic!("input {seed:#x}: {e}");
        }
    }
}
