//! What a person looks at: the SVG figures and the HTML pages of a flight and of a batch.
//!
//! - [`plot`]: the SVG figures (panels, lines, bands, marks; linear or log10 axes);
//! - [`page`]: the parts of every page (style, head, figures) and numbers for people;
//! - [`flight`]: a flight's figures and page, with [`errors`] (its error figures) and
//!   [`track`] (where map and north/east lines break); [`batch`]: a batch's;
//! - [`allan`]: the Allan deviation figure (log-log).
//!
//! Draws [`crate::results`] only: knows nothing of FMUs, files or the command line.

pub mod allan;
pub mod batch;
pub mod errors;
pub mod flight;
pub mod page;
pub mod plot;
pub mod track;

pub use flight::{AIDED_PLOT_FILES, MOTION_PLOT_FILES, PLOT_FILES, figures, html};
pub use page::human;
