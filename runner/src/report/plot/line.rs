//! What a panel draws: [`Line`]s (polylines, or dots for a scatter), shaded [`Band`]s and
//! labelled [`Mark`]s, with their builders, and the [`PALETTE`] lines take their colours
//! from. The same types on linear and on log axes; plain data, knowing nothing of axes or SVG.

/// Colours that stay apart for the colour-blind too (Okabe–Ito and friends).
pub const PALETTE: &[&str] = &[
    "#0072b2", "#d55e00", "#009e73", "#cc79a7", "#e69f00", "#56b4e9", "#000000",
];

#[derive(Debug, Clone)]
pub struct Line {
    /// Empty: no row in the legend.
    pub label: String,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    /// `None`: the next colour of the palette.
    pub color: Option<String>,
    pub dashed: bool,
    pub width: f64,
    /// Points as dots, unjoined and unthinned (a scatter), instead of a polyline.
    pub markers: bool,
    /// Whether the line's points set the axes' ranges (a fitted line drawn across the panel
    /// does not).
    pub sets_range: bool,
}

impl Line {
    pub fn new(label: impl Into<String>, x: Vec<f64>, y: Vec<f64>) -> Line {
        Line {
            label: label.into(),
            x,
            y,
            color: None,
            dashed: false,
            width: 1.6,
            markers: false,
            sets_range: true,
        }
    }
    pub fn color(mut self, c: &str) -> Line {
        self.color = Some(c.to_owned());
        self
    }
    pub fn dashed(mut self) -> Line {
        self.dashed = true;
        self
    }
    /// The stroke's width (px); 1.6 unless set.
    pub fn width(mut self, w: f64) -> Line {
        self.width = w;
        self
    }
    /// Dots at the points (a scatter).
    pub fn markers(mut self) -> Line {
        self.markers = true;
        self
    }
    /// Drawn inside the range the other lines set, clipped to it.
    pub fn guide(mut self) -> Line {
        self.sets_range = false;
        self
    }
}

/// A shaded region between two curves (an envelope).
#[derive(Debug, Clone)]
pub struct Band {
    pub label: String,
    pub x: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
    pub color: String,
    pub opacity: f64,
}

impl Band {
    pub fn new(label: impl Into<String>, x: Vec<f64>, lo: Vec<f64>, hi: Vec<f64>) -> Band {
        Band {
            label: label.into(),
            x,
            lo,
            hi,
            color: "#808080".into(),
            opacity: 0.2,
        }
    }
    pub fn color(mut self, c: &str, opacity: f64) -> Band {
        self.color = c.to_owned();
        self.opacity = opacity;
        self
    }
}

/// A round mark at a point, with a label beside it.
#[derive(Debug, Clone)]
pub struct Mark {
    pub x: f64,
    pub y: f64,
    pub color: String,
    pub label: String,
}
