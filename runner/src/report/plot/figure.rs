//! A figure: one or more [`Panel`]s stacked over a shared x axis, each with its axes (linear
//! or log10, the figure's [`Scale`]), grid and labels, bands, lines and marks clipped to it, and
//! a legend beside it. Owns the layout (ranges from the data, the axes' pixels, the order
//! things are drawn in, the colours lines take in turn); the markup is `svg`'s, the
//! ticks [`super::axis`]'s. Knows nothing of flights or IMUs.

use std::fmt::Write;

use super::axis::{Axis, Decades, Scale, Scaled, finite_range};
use super::line::{Band, Line, Mark, PALETTE};
use super::svg::{
    BOTTOM, GAP, LEFT, LEGEND, TOP, close_svg, legend_line, open_svg, panel_frame, polyline,
    push_point, segments, thin, y_label,
};
use crate::markup::escape;

#[derive(Debug, Clone)]
pub struct Panel {
    pub y_label: String,
    pub lines: Vec<Line>,
    pub bands: Vec<Band>,
    pub marks: Vec<Mark>,
    /// Ticks on whole numbers only (counts); on a linear axis.
    pub integer_y: bool,
}

impl Panel {
    pub fn new(y_label: impl Into<String>) -> Panel {
        Panel {
            y_label: y_label.into(),
            lines: Vec::new(),
            bands: Vec::new(),
            marks: Vec::new(),
            integer_y: false,
        }
    }
    pub fn line(mut self, l: Line) -> Panel {
        self.lines.push(l);
        self
    }
    pub fn band(mut self, b: Band) -> Panel {
        self.bands.push(b);
        self
    }
    pub fn mark(mut self, m: Mark) -> Panel {
        self.marks.push(m);
        self
    }
    /// Ticks on whole numbers only: a count axis of a few runs shows 0, 1, 2, not 0.5.
    pub fn integer_y(mut self) -> Panel {
        self.integer_y = true;
        self
    }
}

#[derive(Debug, Clone)]
pub struct Figure {
    pub title: String,
    pub x_label: String,
    pub panels: Vec<Panel>,
    pub width: f64,
    pub panel_height: f64,
    /// One unit is as long on y as on x (a map of errors, where an ellipse must look like
    /// one); for a linear figure of one panel.
    pub equal_aspect: bool,
    /// The kind of both axes of every panel.
    pub scale: Scale,
}

/// The values that set a panel's y range: its lines' (those that set the range) and its
/// bands' bounds.
fn y_values(panel: &Panel) -> impl Iterator<Item = &f64> {
    panel
        .lines
        .iter()
        .filter(|l| l.sets_range)
        .flat_map(|l| l.y.iter())
        .chain(
            panel
                .bands
                .iter()
                .flat_map(|b| b.lo.iter().chain(b.hi.iter())),
        )
}

/// The range of a panel's finite y values (lines and bands), or [0, 1].
fn y_range(panel: &Panel) -> (f64, f64) {
    finite_range(y_values(panel)).unwrap_or((0.0, 1.0))
}

impl Figure {
    pub fn new(title: impl Into<String>, x_label: impl Into<String>) -> Figure {
        Figure {
            title: title.into(),
            x_label: x_label.into(),
            panels: Vec::new(),
            width: 860.0,
            panel_height: 250.0,
            equal_aspect: false,
            scale: Scale::Linear,
        }
    }

    pub fn panel(mut self, p: Panel) -> Figure {
        self.panels.push(p);
        self
    }

    /// Both axes log10, over whole decades.
    pub fn log_log(mut self) -> Figure {
        self.scale = Scale::Log10;
        self
    }

    pub fn height(&self) -> f64 {
        let n = self.panels.len().max(1) as f64;
        TOP + n * self.panel_height + (n - 1.0) * GAP + BOTTOM
    }

    /// The values that set the shared x range: every panel's lines' (those that set the
    /// range) and bands'.
    fn x_values(&self) -> impl Iterator<Item = &f64> {
        self.panels.iter().flat_map(|p| {
            p.lines
                .iter()
                .filter(|l| l.sets_range)
                .flat_map(|l| l.x.iter())
                .chain(p.bands.iter().flat_map(|b| b.x.iter()))
        })
    }

    /// The shared x axis and each panel's y axis.
    fn axes(&self, plot_w: f64) -> (Scaled, Vec<Scaled>) {
        if self.scale == Scale::Log10 {
            let y_axes = self.panels.iter().map(|p| Decades::around(y_values(p)));
            return (
                Scaled::Log10(Decades::around(self.x_values())),
                y_axes.map(Scaled::Log10).collect(),
            );
        }
        let (x0, x1) = finite_range(self.x_values()).unwrap_or((0.0, 1.0));
        let mut x_axis = Axis::new(x0, x1, 8, 0.0);
        let mut y_axes: Vec<Axis> = self
            .panels
            .iter()
            .map(|p| {
                let (y0, y1) = y_range(p);
                if p.integer_y {
                    Axis::integer(y0, y1, 6, 0.05)
                } else {
                    Axis::new(y0, y1, 6, 0.05)
                }
            })
            .collect();
        if self.equal_aspect && self.panels.len() == 1 {
            // The same units per pixel on both axes, the data centred with 5 % to spare.
            let (y0, y1) = y_range(&self.panels[0]);
            let ph = self.panel_height;
            let per_px = (1.1 * (x1 - x0) / plot_w)
                .max(1.1 * (y1 - y0) / ph)
                .max(1e-300);
            let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
            let half = |c: f64, px: f64| (c - 0.5 * per_px * px, c + 0.5 * per_px * px);
            let (a, b) = half(cx, plot_w);
            x_axis = Axis::new(a, b, 8, 0.0);
            let (a, b) = half(cy, ph);
            y_axes[0] = Axis::new(a, b, 6, 0.0);
        }
        (
            Scaled::Linear(x_axis),
            y_axes.into_iter().map(Scaled::Linear).collect(),
        )
    }

    pub fn svg(&self) -> String {
        let (w, h) = (self.width, self.height());
        let plot_w = w - LEFT - LEGEND;
        let mut s = open_svg(w, h, plot_w, &self.title);
        let (x_axis, y_axes) = self.axes(plot_w);
        let mut color_at = 0;
        for (i, (panel, y_axis)) in self.panels.iter().zip(&y_axes).enumerate() {
            let top = TOP + i as f64 * (self.panel_height + GAP);
            let last = i + 1 == self.panels.len();
            let axes = (&x_axis, y_axis);
            self.draw_panel(&mut s, panel, top, plot_w, axes, last, &mut color_at);
        }
        close_svg(s, h, plot_w, &self.x_label)
    }

    #[allow(clippy::too_many_arguments)]
    fn draw_panel(
        &self,
        s: &mut String,
        panel: &Panel,
        top: f64,
        plot_w: f64,
        axes: (&Scaled, &Scaled),
        last: bool,
        color_at: &mut usize,
    ) {
        let ph = self.panel_height;
        let (x_axis, y_axis) = axes;
        let sx = |x: f64| LEFT + x_axis.fraction(x) * plot_w;
        let sy = |y: f64| top + ph - y_axis.fraction(y) * ph;
        let shows = |x: f64, y: f64| x_axis.shows(x) && y_axis.shows(y);
        let clip = panel_frame(s, top, plot_w, ph);
        // Grid and ticks. A linear axis writes a tick's line and label as one row, a log
        // axis (whose grid has unlabelled lines too) a row each.
        let rows_apart = self.scale == Scale::Log10;
        for t in y_axis.grid() {
            let y = sy(t.at);
            let _ = write!(
                s,
                "<line x1=\"{LEFT}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"{}\"/>",
                LEFT + plot_w,
                t.stroke
            );
            if let Some(label) = &t.label {
                if rows_apart {
                    s.push('\n');
                }
                let _ = write!(
                    s,
                    "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
                    LEFT - 6.0,
                    y + 4.0,
                    escape(label)
                );
            }
            s.push('\n');
        }
        for t in x_axis.grid() {
            let x = sx(t.at);
            let _ = writeln!(
                s,
                "<line x1=\"{x:.1}\" y1=\"{top}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"{}\"/>",
                top + ph,
                t.stroke
            );
            if last && let Some(label) = &t.label {
                let _ = writeln!(
                    s,
                    "<text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>",
                    top + ph + 16.0,
                    escape(label)
                );
            }
        }
        if last && !x_axis.note().is_empty() {
            let _ = writeln!(
                s,
                "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\" fill=\"#555\">{}</text>",
                LEFT + plot_w,
                top + ph + 30.0,
                escape(x_axis.note())
            );
        }
        if !y_axis.note().is_empty() {
            let _ = writeln!(
                s,
                "<text x=\"{LEFT}\" y=\"{:.1}\" fill=\"#555\">{}</text>",
                top - 5.0,
                escape(y_axis.note())
            );
        }
        y_label(s, top, ph, &panel.y_label);

        // Bands, then lines, then marks, clipped to the panel.
        let _ = writeln!(s, "<g clip-path=\"url(#{clip})\">");
        for b in &panel.bands {
            let mut pts = String::new();
            let n = b.x.len().min(b.lo.len()).min(b.hi.len());
            let ok: Vec<usize> = (0..n)
                .filter(|&i| b.x[i].is_finite() && b.lo[i].is_finite() && b.hi[i].is_finite())
                .collect();
            let upper: Vec<(f64, f64)> = ok.iter().map(|&i| (sx(b.x[i]), sy(b.hi[i]))).collect();
            let lower: Vec<(f64, f64)> = ok.iter().map(|&i| (sx(b.x[i]), sy(b.lo[i]))).collect();
            for (x, y) in thin(&upper) {
                push_point(&mut pts, x, y);
            }
            for (x, y) in thin(&lower).into_iter().rev() {
                push_point(&mut pts, x, y);
            }
            let _ = writeln!(
                s,
                "<polygon points=\"{}\" fill=\"{}\" fill-opacity=\"{}\" stroke=\"none\"/>",
                pts.trim_end(),
                b.color,
                b.opacity
            );
        }
        let mut colors = Vec::new();
        for l in &panel.lines {
            let color = l.color.clone().unwrap_or_else(|| {
                let c = PALETTE[*color_at % PALETTE.len()].to_owned();
                *color_at += 1;
                c
            });
            if l.markers {
                // One path of dots (zero-length round-capped segments): small, and every point
                // kept.
                let mut d = String::new();
                for (&x, &y) in l.x.iter().zip(&l.y) {
                    if shows(x, y) {
                        d.push('M');
                        push_point(&mut d, sx(x), sy(y));
                        d.push_str("h0 ");
                    }
                }
                let _ = writeln!(
                    s,
                    "<path d=\"{}\" stroke=\"{color}\" stroke-width=\"{}\" \
                     stroke-linecap=\"round\" fill=\"none\"/>",
                    d.trim_end(),
                    2.5 * l.width
                );
                colors.push(color);
                continue;
            }
            match self.scale {
                // Broken where a point cannot be shown, thinned to a pixel column's extremes.
                Scale::Linear => {
                    for segment in segments(&l.x, &l.y, shows) {
                        let mut pts = String::new();
                        let screen: Vec<(f64, f64)> =
                            segment.iter().map(|&(x, y)| (sx(x), sy(y))).collect();
                        for (x, y) in thin(&screen) {
                            push_point(&mut pts, x, y);
                        }
                        polyline(s, &pts, &color, l.width, l.dashed);
                    }
                }
                // The few points of a log-log curve (cluster times) every one, joined over
                // those it cannot show, in the float formatter's tenths (which round a tie
                // to even, where `push_point` rounds it away from zero): as they always were.
                Scale::Log10 => {
                    let mut pts = String::new();
                    for (&x, &y) in l.x.iter().zip(&l.y) {
                        if shows(x, y) {
                            let _ = write!(pts, "{:.1},{:.1} ", sx(x), sy(y));
                        }
                    }
                    if !pts.is_empty() {
                        polyline(s, &pts, &color, l.width, l.dashed);
                    }
                }
            }
            colors.push(color);
        }
        for m in &panel.marks {
            if shows(m.x, m.y) {
                let (x, y) = (sx(m.x), sy(m.y));
                let _ = writeln!(
                    s,
                    "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3.5\" fill=\"white\" stroke=\"{}\" \
                     stroke-width=\"1.5\"/><text x=\"{:.1}\" y=\"{:.1}\" fill=\"{}\">{}</text>",
                    m.color,
                    x + 6.0,
                    y - 6.0,
                    m.color,
                    escape(&m.label)
                );
            }
        }
        s.push_str("</g>\n");

        // Legend, beside the panel.
        let lx = LEFT + plot_w + 14.0;
        let mut ly = top + 14.0;
        // A band without a label (a further outage of the same kind) has no legend row.
        for b in panel.bands.iter().filter(|b| !b.label.is_empty()) {
            let _ = writeln!(
                s,
                "<rect x=\"{lx}\" y=\"{:.1}\" width=\"22\" height=\"10\" fill=\"{}\" \
                 fill-opacity=\"{}\"/><text x=\"{:.1}\" y=\"{:.1}\">{}</text>",
                ly - 9.0,
                b.color,
                b.opacity,
                lx + 28.0,
                ly,
                escape(&b.label)
            );
            ly += 18.0;
        }
        // A line without a label (a further marker of the same kind) has no legend row either.
        for (l, color) in panel.lines.iter().zip(&colors) {
            if l.label.is_empty() {
                continue;
            }
            if l.markers {
                let _ = writeln!(
                    s,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" fill=\"{color}\"/>\
                     <text x=\"{:.1}\" y=\"{:.1}\">{}</text>",
                    lx + 11.0,
                    ly - 4.0,
                    1.25 * l.width,
                    lx + 28.0,
                    ly,
                    escape(&l.label)
                );
                ly += 18.0;
                continue;
            }
            legend_line(s, lx, ly, color, l.dashed, &l.label);
            ly += 18.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::plot::shape::ellipse;

    #[test]
    fn a_figure_is_well_formed_svg_and_skips_gaps() {
        let x = vec![0.0, 1.0, 2.0, 3.0];
        let svg = Figure::new("A <b> & c", "t (s)")
            .panel(
                Panel::new("y (m)")
                    .line(Line::new("one", x.clone(), vec![0.0, f64::NAN, 2.0, 3.0]))
                    .band(Band::new("±1σ", x.clone(), vec![-1.0; 4], vec![1.0; 4])),
            )
            .panel(Panel::new("z (m)").line(Line::new("two", x, vec![1.0; 4]).dashed()))
            .svg();
        assert!(svg.contains("A &lt;b&gt; &amp; c"));
        assert_eq!(svg.matches("<polyline").count(), 3);
        assert_eq!(svg.matches("<polygon").count(), 1);
        assert!(svg.trim_end().ends_with("</svg>"));
    }

    #[test]
    fn count_panels_tick_whole_numbers() {
        let svg = Figure::new("h", "x")
            .panel(Panel::new("runs").integer_y().line(Line::new(
                "runs",
                vec![0.0, 1.0, 2.0],
                vec![0.0, 2.0, 1.0],
            )))
            .svg();
        assert!(!svg.contains(">0.5<") && svg.contains(">2<"));
    }

    /// The points of a line drawn in pixels: (x, y) pairs of the `index`-th polyline.
    fn polyline(svg: &str, index: usize) -> Vec<(f64, f64)> {
        let at = svg
            .match_indices("<polyline points=\"")
            .nth(index)
            .unwrap()
            .0;
        let rest = &svg[at + 18..];
        rest[..rest.find('"').unwrap()]
            .split_whitespace()
            .map(|p| {
                let (a, b) = p.split_once(',').unwrap();
                (a.parse().unwrap(), b.parse().unwrap())
            })
            .collect()
    }

    /// A circle of radius 1 on an equal-aspect figure is as wide as high in pixels (to the
    /// 0.1-px rounding of the points, and one pixel column's thinning), though its panel is
    /// wider than high and the data are spread far wider on x.
    #[test]
    fn equal_aspect_keeps_circles_round_and_markers_are_dots() {
        let (x, y) = ellipse([1.0, 1.0, 0.0], 1.0, 720);
        let mut f = Figure::new("c", "x").panel(
            Panel::new("y")
                .line(Line::new("circle", x, y))
                .line(Line::new("dots", vec![-5.0, 5.0, 0.0], vec![0.0, 0.0, 0.5]).markers()),
        );
        f.equal_aspect = true;
        let svg = f.svg();
        let pts = polyline(&svg, 0);
        let ext = |f: fn(&(f64, f64)) -> f64| {
            let v: Vec<f64> = pts.iter().map(f).collect();
            v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
        };
        let (w, h) = (ext(|p| p.0), ext(|p| p.1));
        assert!((w - h).abs() <= 1.0 && w > 50.0, "{w} × {h}");
        // The dots: one path of three zero-length strokes, and no polyline for them.
        assert_eq!(svg.matches("<polyline").count(), 1);
        let path = &svg[svg.find("<path d=\"").unwrap()..];
        assert_eq!(path[..path.find("/>").unwrap()].matches("h0").count(), 3);
        assert!(svg.contains("<circle"));
    }

    /// The same figure twice is the same bytes (no map order, clock or address in it).
    #[test]
    fn the_same_figure_is_the_same_bytes() {
        let make = || {
            let x: Vec<f64> = (0..500).map(|i| f64::from(i) * 0.37).collect();
            let y: Vec<f64> = x.iter().map(|v| (v * 0.1).sin() * 1e-4).collect();
            let (ex, ey) = ellipse([2.0, 1.0, 0.3], 2.0, 90);
            Figure::new("t", "x")
                .panel(
                    Panel::new("a")
                        .line(Line::new("s", x.clone(), y.clone()))
                        .band(Band::new("b", x.clone(), vec![-1e-4; 500], vec![1e-4; 500])),
                )
                .panel(
                    Panel::new("b")
                        .integer_y()
                        .line(Line::new("e", ex, ey).markers()),
                )
                .svg()
        };
        assert_eq!(make(), make());
    }

    /// A log-log figure: well formed, the same bytes each time, a polyline for the curve and
    /// one for the guide, which does not widen the range (x stays 1 … 100, y 0.1 … 1).
    #[test]
    fn a_log_log_figure_is_well_formed_and_the_same_bytes_each_time() {
        let tau: Vec<f64> = (0..=20).map(|k| 10f64.powf(f64::from(k) / 10.0)).collect();
        let y: Vec<f64> = tau.iter().map(|t| 1.0 / t.sqrt()).collect();
        let make = || {
            Figure::new("A & b", "τ (s)")
                .log_log()
                .panel(
                    Panel::new("σ")
                        .line(Line::new("x", tau.clone(), y.clone()))
                        .line(
                            Line::new("", vec![0.1, 1000.0], vec![3.0, 0.01])
                                .dashed()
                                .width(1.2)
                                .guide(),
                        )
                        .mark(Mark {
                            x: 1.0,
                            y: 1.0,
                            color: "#000".into(),
                            label: "N".into(),
                        }),
                )
                .svg()
        };
        let svg = make();
        assert_eq!(svg, make());
        assert!(svg.contains("A &amp; b"));
        assert_eq!(svg.matches("<polyline").count(), 2);
        assert!(svg.contains("stroke-width=\"1.2\" stroke-linejoin=\"round\" stroke-dasharray"));
        assert_eq!(svg.matches("<circle").count(), 1);
        assert!(svg.contains(">100</text>") && !svg.contains(">1000</text>"));
        // Nine grid lines a decade on each axis, the decades' labels on rows of their own.
        assert_eq!(svg.matches("stroke=\"#efefef\"").count(), 8 + 2 * 8);
        assert!(svg.contains("stroke=\"#d8d8d8\"/>\n<text"));
        assert!(svg.trim_end().ends_with("</svg>"));
    }

    /// A guide on a linear panel is drawn but leaves the range to the other lines.
    #[test]
    fn a_guide_does_not_set_a_linear_range() {
        let figure = |guide: bool| {
            let l = Line::new("g", vec![-100.0, 100.0], vec![-100.0, 100.0]);
            Figure::new("g", "x")
                .panel(
                    Panel::new("y")
                        .line(Line::new("a", vec![0.0, 1.0], vec![0.0, 1.0]))
                        .line(if guide { l.guide() } else { l }),
                )
                .svg()
        };
        let (with, without) = (figure(true), figure(false));
        assert_eq!(with.matches("<polyline").count(), 2);
        assert!(with.contains(">1.0</text>") && !with.contains(">100</text>"));
        assert!(without.contains(">100</text>"));
    }
}
