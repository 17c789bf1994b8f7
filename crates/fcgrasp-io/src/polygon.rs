//! The JSON polygon file format.
//!
//! ```json
//! {
//!   "outer": [[0, 0], [4, 0], [4, 3], [0, 3]],
//!   "holes": [[[1, 1], [2, 1], [2, 2], [1, 2]]],
//!   "friction": 0.3
//! }
//! ```
//!
//! * `outer` (required): the outer ring, a list of `[x, y]` points in either orientation.
//! * `holes` (optional): a list of rings in the same form. Ring 0 is `outer`, ring r ≥ 1 is
//!   `holes[r − 1]`; error messages use these ring numbers.
//! * `friction` (optional): one coefficient μ ≥ 0 for every edge, or
//!   `{"outer": [μ per edge], "holes": [[μ per edge], …]}` where edge k of a ring runs from its
//!   vertex k to vertex k + 1 (wrapping around). Without it the caller's default
//!   ([`PolygonInput::into_polygon`]) applies.
//!
//! Other top-level fields are ignored, so files may carry names or comments. A key given twice
//! in one object is an error naming it. `null` counts as absent for the optional fields. Wrong
//! types are reported with the field, ring and vertex.

use std::collections::HashSet;

use fcgrasp::planar::{Friction, Polygon, PolygonError};
use fcgrasp::DVec2;
use serde::de::{Deserialize, Deserializer, Error as _, MapAccess, Visitor};
use serde_json::Value;

use crate::json::{
    as_number, check_duplicate_keys, describe, skip_value_checked, JsonError, KeySeed,
};

/// What is wrong with the contents of a polygon file. Rings are numbered as in the file
/// format (0 is `outer`, r ≥ 1 is `holes[r − 1]`), vertices and edges from 0; `found`
/// describes the JSON value found instead.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PolygonFileError {
    /// The file holds nothing but white space.
    #[error("the file is empty (expected a JSON object with an \"outer\" ring)")]
    Empty,
    /// The text is not JSON, or an object gives a key twice.
    #[error(transparent)]
    Json(#[from] JsonError),
    #[error("expected a JSON object with an \"outer\" ring, found {found}")]
    NotAnObject { found: String },
    #[error("missing field \"outer\" (the outer ring, a list of [x, y] points)")]
    MissingOuter,
    #[error("\"holes\": expected a list of rings (each a list of [x, y] points), found {found}")]
    Holes { found: String },
    #[error("{}: expected a list of [x, y] points, found {found}", ring_name(*ring))]
    Ring { ring: usize, found: String },
    #[error("{}, vertex {vertex}: expected a point [x, y], found {found}", ring_name(*ring))]
    Point {
        ring: usize,
        vertex: usize,
        found: String,
    },
    /// `axis` is `"x"` or `"y"`.
    #[error("{}, vertex {vertex}: {axis} coordinate must be a number, found {found}", ring_name(*ring))]
    Coordinate {
        ring: usize,
        vertex: usize,
        axis: &'static str,
        found: String,
    },
    #[error("\"friction\": expected {FRICTION_FORMS}, found {found}")]
    Friction { found: String },
    #[error(
        "\"friction\": the per-edge form needs \"outer\": [μ per edge] (expected {FRICTION_FORMS})"
    )]
    FrictionWithoutOuter,
    #[error("\"friction\".\"holes\": expected a list with one list of μ per hole, found {found}")]
    FrictionHoles { found: String },
    #[error("{}: expected a list with one friction coefficient per edge of ring {ring}, found {found}", mu_list_name(*ring))]
    FrictionList { ring: usize, found: String },
    #[error("friction of ring {ring}, edge {edge}: expected a number, found {found}")]
    FrictionValue {
        ring: usize,
        edge: usize,
        found: String,
    },
    /// The polygon itself was rejected by the library (ring, vertex or edge in the message).
    #[error("{0}")]
    Polygon(#[from] PolygonError),
}

/// The contents of a polygon file, before validation by [`Polygon::try_new`].
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonInput {
    pub outer: Vec<DVec2>,
    pub holes: Vec<Vec<DVec2>>,
    /// `None` when the file gives no friction.
    pub friction: Option<Friction>,
}

impl PolygonInput {
    /// Validates the polygon with `default_mu` where the file gives no friction.
    pub fn into_polygon(self, default_mu: f64) -> Result<Polygon, PolygonFileError> {
        let friction = self.friction.unwrap_or(Friction::Uniform(default_mu));
        Ok(Polygon::try_new(self.outer, self.holes, friction)?)
    }
}

/// The file format as plain types: the fast path for well-formed files without friction. Large
/// contours (10⁶ points) parse straight into vectors, without a tree of JSON values. A key given
/// twice (at any depth) fails it, and so does `friction` (serde_json's arbitrary-precision
/// numbers do not deserialize through its forms): the tree path then takes the file.
struct TypedInput {
    outer: Vec<[f64; 2]>,
    holes: Option<Vec<Vec<[f64; 2]>>>,
}

impl<'de> Deserialize<'de> for TypedInput {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<TypedInput, D::Error> {
        deserializer.deserialize_map(TypedVisitor)
    }
}

struct TypedVisitor;

impl<'de> Visitor<'de> for TypedVisitor {
    type Value = TypedInput;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("a polygon object")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<TypedInput, A::Error> {
        let (mut outer, mut holes) = (None, None);
        let mut keys = HashSet::new();
        while let Some(key) = map.next_key_seed(KeySeed)? {
            if !keys.insert(key.clone()) {
                return Err(A::Error::custom("a key given twice"));
            }
            match key.as_ref() {
                "outer" => outer = Some(map.next_value()?),
                "holes" => holes = map.next_value()?,
                "friction" => return Err(A::Error::custom("friction takes the tree path")),
                _ => skip_value_checked(&mut map)?,
            }
        }
        Ok(TypedInput {
            outer: outer.ok_or_else(|| A::Error::missing_field("outer"))?,
            holes,
        })
    }
}

impl From<TypedInput> for PolygonInput {
    fn from(t: TypedInput) -> PolygonInput {
        let ring = |r: Vec<[f64; 2]>| r.into_iter().map(|[x, y]| DVec2::new(x, y)).collect();
        PolygonInput {
            outer: ring(t.outer),
            holes: t.holes.unwrap_or_default().into_iter().map(ring).collect(),
            friction: None,
        }
    }
}

/// Parses the text of a polygon file.
///
/// A key given twice in one object is an error naming it (not the last value silently).
/// Well-formed files take a typed fast path; anything it rejects is parsed again as a JSON tree,
/// which says exactly what is wrong and where.
pub fn parse_polygon(text: &str) -> Result<PolygonInput, PolygonFileError> {
    if text.trim().is_empty() {
        return Err(PolygonFileError::Empty);
    }
    if let Ok(typed) = serde_json::from_str::<TypedInput>(text) {
        return Ok(typed.into());
    }
    check_duplicate_keys(text)?;
    let value: Value = serde_json::from_str(text).map_err(JsonError::from)?;
    let Value::Object(fields) = &value else {
        return Err(PolygonFileError::NotAnObject {
            found: describe(&value),
        });
    };
    let outer = match fields.get("outer") {
        None | Some(Value::Null) => return Err(PolygonFileError::MissingOuter),
        Some(v) => parse_ring(v, 0)?,
    };
    let holes = optional_list(fields.get("holes"), parse_ring, |found| {
        PolygonFileError::Holes { found }
    })?;
    let friction = match fields.get("friction") {
        None | Some(Value::Null) => None,
        Some(v) => Some(parse_friction(v)?),
    };
    Ok(PolygonInput {
        outer,
        holes,
        friction,
    })
}

/// An optional list of per-hole items (absent or `null`: none), item h parsed as ring h + 1.
fn optional_list<T>(
    value: Option<&Value>,
    item: impl Fn(&Value, usize) -> Result<T, PolygonFileError>,
    not_a_list: impl Fn(String) -> PolygonFileError,
) -> Result<Vec<T>, PolygonFileError> {
    match value {
        None | Some(Value::Null) => Ok(Vec::new()),
        Some(v) => parse_list(v, not_a_list, |h, v| item(v, h + 1)),
    }
}

/// The items of a JSON list, item k parsed by `item(k, value)`; anything else is `not_a_list`
/// of its description.
fn parse_list<T>(
    value: &Value,
    not_a_list: impl FnOnce(String) -> PolygonFileError,
    mut item: impl FnMut(usize, &Value) -> Result<T, PolygonFileError>,
) -> Result<Vec<T>, PolygonFileError> {
    let Value::Array(items) = value else {
        return Err(not_a_list(describe(value)));
    };
    items.iter().enumerate().map(|(k, v)| item(k, v)).collect()
}

/// `ring 0 ("outer")` or `ring 2 (holes[1])`.
fn ring_name(ring: usize) -> String {
    if ring == 0 {
        "ring 0 (\"outer\")".to_string()
    } else {
        format!("ring {ring} (holes[{}])", ring - 1)
    }
}

/// `"friction"."outer"` or `"friction"."holes"[1]`.
fn mu_list_name(ring: usize) -> String {
    if ring == 0 {
        "\"friction\".\"outer\"".to_string()
    } else {
        format!("\"friction\".\"holes\"[{}]", ring - 1)
    }
}

fn parse_ring(value: &Value, ring: usize) -> Result<Vec<DVec2>, PolygonFileError> {
    let not_a_ring = |found| PolygonFileError::Ring { ring, found };
    parse_list(value, not_a_ring, |vertex, point| {
        let coords = match point {
            Value::Array(c) if c.len() == 2 => c,
            other => {
                return Err(PolygonFileError::Point {
                    ring,
                    vertex,
                    found: describe(other),
                })
            }
        };
        let coord = |i: usize| {
            as_number(&coords[i]).ok_or_else(|| PolygonFileError::Coordinate {
                ring,
                vertex,
                axis: ["x", "y"][i],
                found: describe(&coords[i]),
            })
        };
        Ok(DVec2::new(coord(0)?, coord(1)?))
    })
}

const FRICTION_FORMS: &str =
    "a number or an object {\"outer\": [μ per edge], \"holes\": [[μ per edge], ...]}";

fn parse_friction(value: &Value) -> Result<Friction, PolygonFileError> {
    match value {
        // The range is checked by `Polygon::try_new` (`PolygonError::InvalidUniformFriction`),
        // with the same wording as for per-edge coefficients.
        Value::Number(_) => Ok(Friction::Uniform(as_number(value).unwrap_or(f64::NAN))),
        Value::Object(fields) => {
            let outer = match fields.get("outer") {
                Some(v) => parse_mu_list(v, 0)?,
                None => return Err(PolygonFileError::FrictionWithoutOuter),
            };
            let holes = optional_list(fields.get("holes"), parse_mu_list, |found| {
                PolygonFileError::FrictionHoles { found }
            })?;
            Ok(Friction::PerEdge { outer, holes })
        }
        other => Err(PolygonFileError::Friction {
            found: describe(other),
        }),
    }
}

fn parse_mu_list(value: &Value, ring: usize) -> Result<Vec<f64>, PolygonFileError> {
    let not_a_list = |found| PolygonFileError::FrictionList { ring, found };
    parse_list(value, not_a_list, |edge, item| {
        as_number(item).ok_or_else(|| PolygonFileError::FrictionValue {
            ring,
            edge,
            found: describe(item),
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::json::error_text;

    #[test]
    fn full_file_with_per_edge_friction() {
        let text = r#"{"name": "plate", "outer": [[0,0],[4,0],[4,3],[0,3]],
            "holes": [[[1,1],[1,2],[2,2]]],
            "friction": {"outer": [0.1, 0.2, 0.3, 0.4], "holes": [[0.5, 0.6, 0.7]]}}"#;
        let input = parse_polygon(text).unwrap();
        assert_eq!(input.outer.len(), 4);
        assert_eq!(input.outer[2], DVec2::new(4.0, 3.0));
        assert_eq!(
            input.holes,
            vec![vec![
                DVec2::new(1.0, 1.0),
                DVec2::new(1.0, 2.0),
                DVec2::new(2.0, 2.0)
            ]]
        );
        assert_eq!(
            input.friction,
            Some(Friction::PerEdge {
                outer: vec![0.1, 0.2, 0.3, 0.4],
                holes: vec![vec![0.5, 0.6, 0.7]]
            })
        );
        let polygon = input.into_polygon(0.9).unwrap();
        assert_eq!(polygon.rings().len(), 2);
    }

    #[test]
    fn optional_fields_may_be_absent_or_null() {
        let input =
            parse_polygon(r#"{"outer": [[0,0],[1,0],[0,1]], "holes": null, "friction": null}"#)
                .unwrap();
        assert!(input.holes.is_empty());
        assert_eq!(input.friction, None);
        let polygon = input.into_polygon(0.25).unwrap();
        assert!(polygon.edges().iter().all(|e| e.friction == 0.25));
    }

    #[test]
    fn shape_errors_name_the_place() {
        assert_eq!(
            error_text(parse_polygon, "  \n"),
            "the file is empty (expected a JSON object with an \"outer\" ring)"
        );
        assert!(error_text(parse_polygon, "[1, 2]").contains("expected a JSON object"));
        assert!(
            error_text(parse_polygon, r#"{"holes": []}"#).starts_with("missing field \"outer\"")
        );
        assert_eq!(
            error_text(parse_polygon, r#"{"outer": "square"}"#),
            "ring 0 (\"outer\"): expected a list of [x, y] points, found the string \"square\""
        );
        assert_eq!(
            error_text(parse_polygon, r#"{"outer": [[0,0],[1,0,2],[0,1]]}"#),
            "ring 0 (\"outer\"), vertex 1: expected a point [x, y], found a list of 3 values"
        );
        assert_eq!(
            error_text(
                parse_polygon,
                r#"{"outer": [[0,0],[1,0],[0,1]], "holes": [[[0,0],[1,"a"]]]}"#
            ),
            "ring 1 (holes[0]), vertex 1: y coordinate must be a number, found the string \"a\""
        );
        assert!(error_text(
            parse_polygon,
            r#"{"outer": [[0,0],[1,0],[0,1]], "holes": {}}"#
        )
        .starts_with("\"holes\": expected a list of rings"));
        assert!(error_text(
            parse_polygon,
            r#"{"outer": [[0,0],[1,0],[0,1]], "friction": "high"}"#
        )
        .starts_with("\"friction\": expected a number or an object"));
        assert_eq!(
            error_text(
                parse_polygon,
                r#"{"outer": [[0,0],[1,0],[0,1]], "friction": {"outer": [0.1, true, 0.1]}}"#
            ),
            "friction of ring 0, edge 1: expected a number, found the boolean true"
        );
        assert!(error_text(
            parse_polygon,
            r#"{"outer": [[0,0],[1,0],[0,1]], "friction": {"holes": []}}"#
        )
        .contains("needs \"outer\""));
    }

    #[test]
    fn numbers_beyond_f64_become_infinite_and_are_rejected_by_the_polygon_check() {
        let input = parse_polygon(
            r#"{"outer": [[0,0],[1,0],[0,1]], "holes": [[[0.1,0.1],[0.2,0.1],[0.1,-1e999]]]}"#,
        )
        .unwrap();
        assert_eq!(input.holes[0][2].y, f64::NEG_INFINITY);
        assert_eq!(
            input.into_polygon(0.5).unwrap_err().to_string(),
            "ring 1, vertex 2: coordinate is not finite"
        );
        let polygon_err = |text: &str| {
            parse_polygon(text)
                .unwrap()
                .into_polygon(0.5)
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            polygon_err(r#"{"outer": [[0,0],[1,0],[0,1]], "friction": 1e999}"#),
            "friction coefficient inf must be finite and non-negative"
        );
        assert_eq!(
            polygon_err(r#"{"outer": [[0,0],[1,0],[0,1]], "friction": -0.5}"#),
            "friction coefficient -0.5 must be finite and non-negative"
        );
    }

    #[test]
    fn json_syntax_errors_carry_line_and_column() {
        let msg = error_text(parse_polygon, "{\"outer\": [[0,0],\n [1,0]");
        assert!(msg.starts_with("invalid JSON: "), "{msg}");
        assert!(msg.contains("line 2 column"), "{msg}");
    }

    #[test]
    fn a_key_given_twice_is_an_error_naming_it() {
        for (text, key, line) in [
            (
                "{\"outer\": [[0,0],[1,0],[0,1]],\n \"outer\": [[0,0],[2,0],[0,2]]}",
                "outer",
                2,
            ),
            (
                r#"{"outer": [[0,0],[1,0],[0,1]], "friction": {"outer": [1,1,1], "outer": [2]}}"#,
                "outer",
                1,
            ),
            (
                r#"{"name": "a", "outer": [[0,0],[1,0],[0,1]], "name": "b"}"#,
                "name",
                1,
            ),
            (
                r#"{"outer": [[0,0],[1,0],[0,1]], "o\u0075ter": []}"#,
                "outer",
                1,
            ),
            (
                r#"{"outer": [[0,0],[1,0],[0,1]], "meta": [{"a": 1, "a": 2}]}"#,
                "a",
                1,
            ),
        ] {
            match parse_polygon(text) {
                Err(PolygonFileError::Json(JsonError::DuplicateKey(e))) => {
                    assert_eq!((e.key.as_str(), e.line), (key, line), "{text}");
                    let start = format!(
                        "the key \"{key}\" is given twice in one object (at line {line} column"
                    );
                    assert!(e.to_string().starts_with(&start), "{e}");
                }
                other => panic!("{text}: {other:?}"),
            }
        }
        // The same key in different objects, and numbers beyond f64, are fine.
        let input =
            parse_polygon(r#"{"outer": [[0,0],[1,0],[0,1e999]], "meta": {"outer": 1}}"#).unwrap();
        assert_eq!(input.outer[2].y, f64::INFINITY);
    }

    #[test]
    fn the_fast_path_and_the_tree_read_the_same() {
        // `"friction": null` sends a file down the tree path; without it, the typed one.
        let text = r#"{"name": {"n": 1}, "outer": [[0,0],[4,0],[4,3.5e-9],[0,3]], "holes": [[[1,1],[1,2],[2,2]]]}"#;
        let tree = text.replacen('{', r#"{"friction": null, "#, 1);
        assert!(serde_json::from_str::<TypedInput>(text).is_ok());
        assert!(serde_json::from_str::<TypedInput>(&tree).is_err());
        assert_eq!(parse_polygon(text).unwrap(), parse_polygon(&tree).unwrap());
    }

    #[test]
    fn polygon_errors_pass_through() {
        let input = parse_polygon(r#"{"outer": [[0,0],[1,1],[2,2]]}"#).unwrap();
        assert_eq!(
            input.into_polygon(0.5).unwrap_err().to_string(),
            "ring 0: zero area (all vertices are collinear)"
        );
    }
}
