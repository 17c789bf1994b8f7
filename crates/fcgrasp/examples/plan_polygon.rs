//! Plans the best grasps of an L-shaped part with a hole and prints them.
//!
//! Run with `cargo run -p fcgrasp --example plan_polygon`.

use fcgrasp::planar::{plan, verify_grasp, Friction, PlanOptions, Polygon};
use fcgrasp::DVec2;

fn main() -> Result<(), fcgrasp::planar::PolygonError> {
    let outer = [
        [0.0, 0.0],
        [6.0, 0.0],
        [6.0, 2.0],
        [2.0, 2.0],
        [2.0, 5.0],
        [0.0, 5.0],
    ];
    let hole = [[0.5, 0.5], [0.5, 1.5], [1.5, 1.5], [1.5, 0.5]];
    let pts = |r: &[[f64; 2]]| r.iter().map(|&[x, y]| DVec2::new(x, y)).collect::<Vec<_>>();
    let part = Polygon::try_new(pts(&outer), vec![pts(&hole)], Friction::Uniform(0.4))?;

    let result = plan(
        &part,
        &PlanOptions {
            top_k: 5,
            ..PlanOptions::default()
        },
    );
    for (rank, g) in result.grasps.iter().enumerate() {
        let [p, q] = g.points();
        println!(
            "#{} {:7} widths {:.3}/{:.3}  fingers at ({:.3}, {:.3}) and ({:.3}, {:.3})",
            rank + 1,
            g.kind,
            g.min_width(),
            g.max_width(),
            p.x,
            p.y,
            q.x,
            q.y
        );
        assert!(verify_grasp(&part, g).is_ok());
    }
    println!(
        "{} of {} edge pairs evaluated",
        result.stats.pairs_evaluated, result.stats.edge_pairs
    );
    Ok(())
}
