//! The SVG every figure of the report is written in: the frame (margins, page, title, x
//! label), a panel's box and clip path, its y label, a polyline, a legend row, and points
//! written in tenths of a pixel, thinned to what a pixel column shows. Owns the markup and
//! the pixel layout; knows nothing of axes, data ranges or what a line means.

use std::fmt::Write;

use crate::markup::escape;

// The frame every figure of the report shares (px): margins left of, right of (the legend),
// above and below the panels, and between stacked panels.
pub(super) const LEFT: f64 = 86.0;
pub(super) const LEGEND: f64 = 190.0;
pub(super) const TOP: f64 = 46.0;
pub(super) const GAP: f64 = 34.0;
pub(super) const BOTTOM: f64 = 54.0;

/// A figure's SVG opened: the white page of `w` × `h` px and its title above the panels.
pub(super) fn open_svg(w: f64, h: f64, plot_w: f64, title: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" \
         viewBox=\"0 0 {w} {h}\" font-family=\"Helvetica, Arial, sans-serif\" \
         font-size=\"12\">"
    );
    let _ = writeln!(s, "<title>{}</title>", escape(title));
    let _ = writeln!(s, "<rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>");
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"26\" text-anchor=\"middle\" font-size=\"16\" \
         font-weight=\"bold\">{}</text>",
        LEFT + plot_w / 2.0,
        escape(title)
    );
    s
}

/// The figure closed under its shared x label.
pub(super) fn close_svg(mut s: String, h: f64, plot_w: f64, x_label: &str) -> String {
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">{}</text>",
        LEFT + plot_w / 2.0,
        h - 12.0,
        escape(x_label)
    );
    s.push_str("</svg>\n");
    s
}

/// A panel's frame at `top` and the clip path of what is drawn in it (its id returned).
pub(super) fn panel_frame(s: &mut String, top: f64, plot_w: f64, ph: f64) -> String {
    let clip = format!("clip{}", (top as i64));
    let _ = writeln!(
        s,
        "<defs><clipPath id=\"{clip}\"><rect x=\"{LEFT}\" y=\"{top}\" width=\"{plot_w}\" \
         height=\"{ph}\"/></clipPath></defs>"
    );
    let _ = writeln!(
        s,
        "<rect x=\"{LEFT}\" y=\"{top}\" width=\"{plot_w}\" height=\"{ph}\" fill=\"#fcfcfc\" \
         stroke=\"#444\" stroke-width=\"1\"/>"
    );
    clip
}

/// A panel's y label, turned, left of its ticks.
pub(super) fn y_label(s: &mut String, top: f64, ph: f64, label: &str) {
    let _ = writeln!(
        s,
        "<text transform=\"translate({:.1},{:.1}) rotate(-90)\" text-anchor=\"middle\" \
         font-size=\"13\">{}</text>",
        18.0,
        top + ph / 2.0,
        escape(label)
    );
}

/// The dash pattern of a dashed line, as an attribute.
pub(super) fn dash(dashed: bool) -> &'static str {
    if dashed {
        " stroke-dasharray=\"6,4\""
    } else {
        ""
    }
}

/// A polyline through `points` (`x,y ` pairs, as [`push_point`] writes them), unfilled.
pub(super) fn polyline(s: &mut String, points: &str, color: &str, width: f64, dashed: bool) {
    let dash = dash(dashed);
    let _ = writeln!(
        s,
        "<polyline points=\"{}\" fill=\"none\" stroke=\"{color}\" \
         stroke-width=\"{width}\" stroke-linejoin=\"round\"{dash}/>",
        points.trim_end(),
    );
}

/// A line's row of a legend at (`lx`, `ly`): a short stroke of its colour and dash, its label.
pub(super) fn legend_line(
    s: &mut String,
    lx: f64,
    ly: f64,
    color: &str,
    dashed: bool,
    label: &str,
) {
    let dash = dash(dashed);
    let _ = writeln!(
        s,
        "<line x1=\"{lx}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{color}\" \
         stroke-width=\"2\"{dash}/><text x=\"{:.1}\" y=\"{:.1}\">{}</text>",
        ly - 4.0,
        lx + 22.0,
        ly - 4.0,
        lx + 28.0,
        ly,
        escape(label)
    );
}

/// `x,y ` in tenths of a pixel, as `{:.1}` writes them but without the general float
/// formatter: a plot has thousands of points.
pub(super) fn push_point(out: &mut String, x: f64, y: f64) {
    for (v, end) in [(x, ','), (y, ' ')] {
        let tenths = (v * 10.0).round();
        if tenths.abs() < 1e15 {
            let t = tenths as i64;
            let sign = if t < 0 { "-" } else { "" };
            let _ = write!(
                out,
                "{sign}{}.{}{end}",
                t.unsigned_abs() / 10,
                t.unsigned_abs() % 10
            );
        } else {
            let _ = write!(out, "{v:.1}{end}");
        }
    }
}

/// Screen points thinned to at most four per pixel column (the first, lowest, highest and
/// last, in their order): the same picture, with smooth curves down to two points a column.
pub(super) fn thin(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(points.len().min(4096));
    let mut i = 0;
    while i < points.len() {
        let column = points[i].0.floor();
        let mut j = i;
        let (mut lo, mut hi) = (i, i);
        while j < points.len() && points[j].0.floor() == column {
            if points[j].1 < points[lo].1 {
                lo = j;
            }
            if points[j].1 > points[hi].1 {
                hi = j;
            }
            j += 1;
        }
        let mut keep = [i, lo, hi, j - 1];
        keep.sort_unstable();
        let mut last = usize::MAX;
        for k in keep {
            if k != last {
                out.push(points[k]);
                last = k;
            }
        }
        i = j;
    }
    out
}

/// The runs of the points that `shows` keeps (on a linear axis: the finite ones).
pub(super) fn segments(
    x: &[f64],
    y: &[f64],
    shows: impl Fn(f64, f64) -> bool,
) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for (&a, &b) in x.iter().zip(y) {
        if shows(a, b) {
            out.last_mut().expect("one").push((a, b));
        } else if !out.last().expect("one").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_are_written_in_tenths() {
        let mut s = String::new();
        for (x, y) in [
            (0.0, 12.34),
            (-0.04, 479.96),
            (-3.25, -0.06),
            (605.25, 1e16),
        ] {
            push_point(&mut s, x, y);
        }
        assert_eq!(s, "0.0,12.3 0.0,480.0 -3.3,-0.1 605.3,10000000000000000.0 ");
    }

    #[test]
    fn thinning_keeps_the_extremes_of_each_pixel_column() {
        let p = [
            (0.1, 5.0),
            (0.2, 1.0),
            (0.5, 9.0),
            (0.7, 4.0),
            (0.9, 3.0),
            (1.2, 0.0),
        ];
        assert_eq!(
            thin(&p),
            [(0.1, 5.0), (0.2, 1.0), (0.5, 9.0), (0.9, 3.0), (1.2, 0.0)]
        );
        let line: Vec<(f64, f64)> = (0..100).map(|i| (i as f64 / 10.0, i as f64)).collect();
        assert_eq!(thin(&line).len(), 20);
    }

    #[test]
    fn segments_break_where_a_point_cannot_be_shown() {
        let finite = |a: f64, b: f64| a.is_finite() && b.is_finite();
        let x = [0.0, 1.0, 2.0, 3.0, 4.0];
        let y = [f64::NAN, 1.0, f64::NAN, f64::NAN, 4.0];
        assert_eq!(
            segments(&x, &y, finite),
            [vec![(1.0, 1.0)], vec![(4.0, 4.0)]]
        );
        assert!(segments(&x, &[f64::NAN; 5], finite).is_empty());
    }
}
