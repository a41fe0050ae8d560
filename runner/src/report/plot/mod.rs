//! Line plots as hand-written SVG: one or more panels stacked over a shared x axis, each
//! with its ticks, axis labels, a legend, lines, shaded bands and marks; the axes linear
//! (nice round ticks) or log10 (decades, as the Allan deviation is drawn), the same
//! [`Line`] on either. Knows nothing of flights or IMUs.
//!
//! - [`line`]: what a panel draws ([`Line`], [`Band`], [`Mark`]) and the [`PALETTE`];
//! - [`axis`]: the axes' numbers: linear ticks ([`Axis`]), decades ([`Decades`]), either as
//!   drawn ([`Scaled`]);
//! - [`figure`]: [`Figure`] and [`Panel`], the layout and the order things are drawn in;
//! - `svg`: the markup and the pixel frame every figure shares (private to the figures);
//! - [`shape`]: geometry worth drawing (the kσ [`ellipse`]).
//!
//! ```
//! use runner::report::plot::{Figure, Line, Panel};
//! let x: Vec<f64> = (0..=10).map(f64::from).collect();
//! let y: Vec<f64> = x.iter().map(|t| t * t).collect();
//! let svg = Figure::new("Square", "time (s)")
//!     .panel(Panel::new("y (m)").line(Line::new("t²", x, y)))
//!     .svg();
//! assert!(svg.starts_with("<svg"));
//!
//! let tau: Vec<f64> = (0..=30).map(|k| 10f64.powf(k as f64 / 10.0)).collect();
//! let adev: Vec<f64> = tau.iter().map(|t| 0.1 / t.sqrt()).collect();
//! let svg = Figure::new("Allan deviation", "τ (s)")
//!     .log_log()
//!     .panel(Panel::new("σ (deg/h)").line(Line::new("x", tau, adev)))
//!     .svg();
//! assert!(svg.starts_with("<svg"));
//! ```

pub mod axis;
pub mod figure;
pub mod line;
pub mod shape;
mod svg;

pub use axis::{Axis, Decades, Scale, Scaled, decade_label};
pub use figure::{Figure, Panel};
pub use line::{Band, Line, Mark, PALETTE};
pub use shape::ellipse;
