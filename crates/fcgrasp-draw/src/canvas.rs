//! The canvas both pictures are drawn on: the frame from world (or projected) coordinates to
//! the picture's, numbers and points as SVG writes them, the document's head, the colours of
//! the grasps, and the marks that polygons and meshes share (approach bands, finger circles,
//! region ticks, rank numbers, obstacle crosses, the legend's lines).

use std::fmt::Write as _;

use fcgrasp::DVec2;

/// World (y up) to picture coordinates (y down): uniform scale.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    pub lo: DVec2,
    pub hi: DVec2,
    pub scale: f64,
}

impl Frame {
    /// The frame that fits the box `lo`–`hi` into a drawing of at most `draw_max` picture units,
    /// with a margin of `margin_px` on every side.
    pub fn fit(lo: DVec2, hi: DVec2, draw_max: f64, margin_px: f64) -> Frame {
        let size = (hi - lo).max(DVec2::splat((hi - lo).max_element().max(1e-300) * 0.05));
        let inner = draw_max - 2.0 * margin_px;
        let scale = (inner / size.x).min(inner / size.y);
        let margin = margin_px / scale;
        Frame {
            lo: lo - DVec2::splat(margin),
            hi: hi + DVec2::splat(margin),
            scale,
        }
    }

    /// The size of the drawing in picture units.
    pub fn size(&self) -> DVec2 {
        (self.hi - self.lo) * self.scale
    }

    pub fn px(&self, p: DVec2) -> DVec2 {
        DVec2::new(
            (p.x - self.lo.x) * self.scale,
            (self.hi.y - p.y) * self.scale,
        )
    }

    /// A world direction as a picture direction (unit length kept).
    pub fn dir(&self, d: DVec2) -> DVec2 {
        DVec2::new(d.x, -d.y)
    }
}

/// A bounding box that grows.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Bounds {
    pub lo: DVec2,
    pub hi: DVec2,
}

impl Bounds {
    pub fn of(points: impl IntoIterator<Item = DVec2>) -> Bounds {
        let mut b = Bounds {
            lo: DVec2::splat(f64::INFINITY),
            hi: DVec2::splat(f64::NEG_INFINITY),
        };
        for p in points {
            b.lo = b.lo.min(p);
            b.hi = b.hi.max(p);
        }
        b
    }

    /// Grows the box to hold the disks of `radius` about `centres`, but by at most the box's
    /// size on each side (larger fingers are clipped, so that the object stays visible).
    pub fn with_disks(self, centres: impl IntoIterator<Item = DVec2>, radius: f64) -> Bounds {
        let room = DVec2::splat((self.hi - self.lo).max_element());
        let (box_lo, box_hi) = (self.lo - room, self.hi + room);
        let mut b = self;
        for c in centres {
            b.lo = b.lo.min((c - DVec2::splat(radius)).max(box_lo));
            b.hi = b.hi.max((c + DVec2::splat(radius)).min(box_hi));
        }
        b
    }
}

/// The colour of the best grasp.
pub(crate) const BEST: &str = "#d62728";
const OTHERS: [&str; 9] = [
    "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22",
];
/// The colour of an unreachable grasp.
pub(crate) const UNREACHABLE: &str = "#8a8a8a";

/// The colour of grasp `rank` (0 is the best).
pub(crate) fn color(rank: usize) -> &'static str {
    if rank == 0 {
        BEST
    } else {
        OTHERS[(rank - 1) % OTHERS.len()]
    }
}

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A number of the picture.
pub(crate) fn f(x: f64) -> String {
    format!("{x:.2}")
}

/// A point of the picture, `x,y`.
pub(crate) fn pt(p: DVec2) -> String {
    format!("{:.2},{:.2}", p.x, p.y)
}

/// The end points of a `<line>`: `x1="…" y1="…" x2="…" y2="…"`.
pub(crate) fn ends(a: DVec2, b: DVec2) -> String {
    format!(
        r#"x1="{}" y1="{}" x2="{}" y2="{}""#,
        f(a.x),
        f(a.y),
        f(b.x),
        f(b.y)
    )
}

/// The head of the document: the `<svg>` element, the title and a white background.
pub(crate) fn open_svg(s: &mut String, width: f64, height: f64, title: &str) {
    let _ = writeln!(
        s,
        r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" viewBox="0 0 {w} {h}" font-family="DejaVu Sans, Helvetica, Arial, sans-serif">"##,
        w = f(width),
        h = f(height)
    );
    let _ = writeln!(s, "<title>{}</title>", escape(title));
    let _ = writeln!(
        s,
        r##"<rect x="0" y="0" width="{}" height="{}" fill="white"/>"##,
        f(width),
        f(height)
    );
}

/// The approach of a finger from `a` to `b` (picture units): a translucent band of the finger's
/// width `2 r_px` (when at least a unit wide) and a dotted line along the centre, with the
/// opacities `[band, centre]`.
pub(crate) fn approach(
    s: &mut String,
    (a, b): (DVec2, DVec2),
    col: &str,
    r_px: f64,
    opacity: [&str; 2],
) {
    if r_px >= 1.0 {
        let _ = writeln!(
            s,
            r##"<line class="sweep" {} stroke="{col}" stroke-opacity="{}" stroke-width="{}" stroke-linecap="round"/>"##,
            ends(a, b),
            opacity[0],
            f(2.0 * r_px)
        );
    }
    let _ = writeln!(
        s,
        r##"<line class="sweep-centre" {} stroke="{col}" stroke-opacity="{}" stroke-width="1.5" stroke-dasharray="0.5 4" stroke-linecap="round"/>"##,
        ends(a, b),
        opacity[1]
    );
}

/// How a finger circle is drawn.
pub(crate) struct FingerStyle<'a> {
    pub class: &'a str,
    pub col: &'a str,
    pub fill_opacity: &'a str,
    pub stroke_opacity: &'a str,
    pub stroke_width: &'a str,
    /// Extra attributes (a dash pattern), with a leading space.
    pub dash: &'a str,
}

/// A finger (disk or sphere outline) of radius `r_px` at `c`.
pub(crate) fn finger_circle(s: &mut String, c: DVec2, r_px: f64, st: &FingerStyle) {
    let _ = writeln!(
        s,
        r##"<circle class="{}" cx="{}" cy="{}" r="{}" fill="{col}" fill-opacity="{}" stroke="{col}" stroke-opacity="{}" stroke-width="{}"{}/>"##,
        st.class,
        f(c.x),
        f(c.y),
        f(r_px),
        st.fill_opacity,
        st.stroke_opacity,
        st.stroke_width,
        st.dash,
        col = st.col,
    );
}

/// A tick across a region's end, from `a` to `b`.
pub(crate) fn region_tick(s: &mut String, a: DVec2, b: DVec2, col: &str) {
    let _ = writeln!(
        s,
        r##"<line class="region-end" {} stroke="{col}" stroke-width="1.6"/>"##,
        ends(a, b)
    );
}

/// The number of grasp `rank` (shown from 1) at `at`.
pub(crate) fn rank_number(s: &mut String, at: DVec2, size: u32, col: &str, rank: usize) {
    let _ = writeln!(
        s,
        r##"<text class="rank" x="{}" y="{}" font-size="{size}" font-weight="bold" fill="{col}" text-anchor="middle" dominant-baseline="central" stroke="white" stroke-width="3" paint-order="stroke">{}</text>"##,
        f(at.x),
        f(at.y),
        rank + 1
    );
}

/// A ✗ (on a white halo) at the obstacle `c` of grasp `rank`, in `stroke`, with a tooltip
/// `grasp N unreachable: {why}`.
pub(crate) fn obstacle_cross(s: &mut String, c: DVec2, rank: usize, stroke: &str, why: &str) {
    let h = if rank == 0 { 7.0 } else { 5.5 };
    let d = format!(
        "M{} L{} M{} L{}",
        pt(c + DVec2::new(-h, -h)),
        pt(c + DVec2::new(h, h)),
        pt(c + DVec2::new(-h, h)),
        pt(c + DVec2::new(h, -h))
    );
    let _ = writeln!(
        s,
        r##"<path class="obstacle-halo" d="{d}" stroke="white" stroke-width="5.5" stroke-linecap="round"/>"##
    );
    let _ = writeln!(
        s,
        r##"<path class="obstacle" d="{d}" stroke="{stroke}" stroke-width="2.6" stroke-linecap="round"><title>grasp {} unreachable: {why}</title></path>"##,
        rank + 1
    );
}

/// Splits `text` into lines of at most `width` characters, at spaces where possible.
pub(crate) fn wrap_words(text: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut current = String::new();
    for word in text.split(' ') {
        let mut word: Vec<char> = word.chars().collect();
        while word.len() > width {
            if !current.is_empty() {
                lines.push(std::mem::take(&mut current));
            }
            lines.push(word.drain(..width).collect());
        }
        let word: String = word.into_iter().collect();
        if !current.is_empty() && current.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut current));
        }
        if !current.is_empty() {
            current.push(' ');
        }
        current.push_str(&word);
    }
    if !current.is_empty() || lines.is_empty() {
        lines.push(current);
    }
    lines
}

/// The legend, written down from the top at x = `x0`, `y` the baseline of the next line.
pub(crate) struct Legend<'a> {
    pub s: &'a mut String,
    pub x0: f64,
    pub y: f64,
    /// The line height.
    pub line: f64,
}

impl<'a> Legend<'a> {
    /// Opens the legend's group.
    pub fn open(s: &'a mut String, x0: f64) -> Legend<'a> {
        let _ = writeln!(s, r##"<g class="legend">"##);
        Legend {
            s,
            x0,
            y: 30.0,
            line: 21.0,
        }
    }

    /// One line of text at (x, current y).
    pub fn text_at(&mut self, x: f64, size: u32, weight: &str, fill: &str, body: &str) {
        let _ = writeln!(
            self.s,
            r##"<text x="{}" y="{}" font-size="{size}" font-weight="{weight}" fill="{fill}">{}</text>"##,
            f(x),
            f(self.y),
            escape(body)
        );
    }

    /// One line of text at the left edge, then a line down.
    pub fn line_of(&mut self, size: u32, weight: &str, fill: &str, body: &str) {
        self.text_at(self.x0, size, weight, fill, body);
        self.y += self.line;
    }

    /// `text` wrapped at `width` characters, a line each.
    pub fn wrapped(&mut self, text: &str, width: usize, size: u32, weight: &str, fill: &str) {
        for part in wrap_words(text, width) {
            self.line_of(size, weight, fill, &part);
        }
    }

    /// The swatch of grasp `rank` in the list of grasps: a line of its colour.
    pub fn swatch(&mut self, col: &str, rank: usize) {
        let (x0, y) = (self.x0, self.y);
        let _ = writeln!(
            self.s,
            r##"<line {} stroke="{col}" stroke-width="{}"/>"##,
            ends(DVec2::new(x0, y - 5.0), DVec2::new(x0 + 22.0, y - 5.0)),
            if rank == 0 { 8 } else { 5 }
        );
    }

    /// The entry of grasp `rank` in the list: its swatch and `body`.
    pub fn grasp_entry(&mut self, col: &str, rank: usize, body: &str) {
        self.swatch(col, rank);
        let weight = if rank == 0 { "bold" } else { "normal" };
        self.text_at(self.x0 + 30.0, 13, weight, "#111", body);
    }

    /// Closes the legend's group.
    pub fn close(self) {
        let _ = writeln!(self.s, "</g>");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn legend_lines_wrap() {
        assert_eq!(wrap_words("a bb ccc", 4), vec!["a bb", "ccc"]);
        assert_eq!(wrap_words("abcdefghij", 4), vec!["abcd", "efgh", "ij"]);
        assert_eq!(wrap_words("", 4), vec![""]);
        assert_eq!(wrap_words("μμμ μ", 5), vec!["μμμ μ"]);
    }

    #[test]
    fn y_axis_points_up() {
        let frame = Frame {
            lo: DVec2::ZERO,
            hi: DVec2::new(2.0, 2.0),
            scale: 10.0,
        };
        assert_eq!(frame.px(DVec2::new(0.0, 2.0)), DVec2::new(0.0, 0.0));
        assert_eq!(frame.px(DVec2::new(2.0, 0.0)), DVec2::new(20.0, 20.0));
        assert_eq!(frame.size(), DVec2::new(20.0, 20.0));
    }
}
