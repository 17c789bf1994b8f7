//! The spanning search's two methods against each other, every grasp re-checked by the
//! certificate and by the dense sampler of `support::span`.

use fcgrasp::planar::{plan_spans, verify_spans, PlanOptions, Polygon, Span, SpanGrasp};

use super::span::{dense_check, ring_of, Arc};

/// The arc of the tests' own terms for a library span.
pub fn to_arc(polygon: &Polygon, s: &Span) -> Arc {
    let (ring, pos) = ring_of(polygon, s.first);
    let last = ring.iter().position(|e| e.index == s.last).unwrap();
    Arc {
        first: s.first,
        start: s.start,
        more: (last + ring.len() - pos) % ring.len(),
        end: s.end,
    }
}

/// The branch and bound against the exhaustive staircase over every pair of first edges: the
/// same number of grasps, and at every rank the same smaller and larger widths to 10⁻⁹ of the
/// scale (ties within the staircase's 10⁻¹⁰ tie may pick other, equally wide regions).
pub fn pruned_matches_exhaustive(
    polygon: &Polygon,
    top_k: usize,
) -> Result<Vec<SpanGrasp>, String> {
    let run = |method| {
        let options = PlanOptions {
            top_k,
            method,
            ..PlanOptions::default()
        };
        plan_spans(polygon, &options)
    };
    let pruned = run(fcgrasp::SearchMethod::Pruned);
    let exhaustive = run(fcgrasp::SearchMethod::Exhaustive);
    let tol = 1e-9 * polygon.scale();
    if pruned.grasps.len() != exhaustive.grasps.len() {
        return Err(format!(
            "{} pruned vs {} exhaustive grasps",
            pruned.grasps.len(),
            exhaustive.grasps.len()
        ));
    }
    for (k, (p, e)) in pruned.grasps.iter().zip(&exhaustive.grasps).enumerate() {
        if (p.min_width() - e.min_width()).abs() > tol
            || (p.max_width() - e.max_width()).abs() > tol
        {
            return Err(format!("rank {k}: {p:?} vs {e:?}"));
        }
        verify_spans(polygon, p.kind, [&p.spans[0], &p.spans[1]])
            .map_err(|f| format!("rank {k} not certified: {f:?}"))?;
        // And by the dense sampler, independently of the certificate.
        sampled(polygon, p).map_err(|e| format!("rank {k}: {e}"))?;
    }
    Ok(pruned.grasps)
}

/// The dense sampler's check of a reported grasp (9 samples an edge, the verifier's slack).
pub fn sampled(polygon: &Polygon, g: &SpanGrasp) -> Result<(), String> {
    let arcs = g.spans.map(|s| to_arc(polygon, &s));
    dense_check(
        polygon,
        g.kind,
        [&arcs[0], &arcs[1]],
        9,
        2e-9,
        1e-12 * polygon.scale(),
    )
}
