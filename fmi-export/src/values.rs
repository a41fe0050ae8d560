//! The current value of every variable, indexed by value reference. It must not know the
//! state machine or which variable may be set when: that is the instance's.

use serde::{Deserialize, Serialize};

use crate::var::{Kind, Var};

/// Dense per-type stores sized to the whole table: a slot of another type is simply unused,
/// which keeps every access a plain index.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Values {
    real: Vec<f64>,
    integer: Vec<i32>,
    boolean: Vec<bool>,
    string: Vec<String>,
}

impl Values {
    /// The start values of the table.
    pub fn from_table(table: &[Var]) -> Values {
        let n = table.len();
        let mut v = Values {
            real: vec![0.0; n],
            integer: vec![0; n],
            boolean: vec![false; n],
            string: vec![String::new(); n],
        };
        for (i, var) in table.iter().enumerate() {
            match var.kind {
                Kind::Real { start, .. } => v.real[i] = start.unwrap_or(0.0),
                Kind::Integer { start, .. } => v.integer[i] = start.unwrap_or(0),
                Kind::Boolean { start } => v.boolean[i] = start.unwrap_or(false),
                Kind::String { start } => v.string[i] = start.unwrap_or("").to_owned(),
            }
        }
        v
    }

    /// Whether the stores have the shape of `table` (a deserialized state must).
    pub(crate) fn fits(&self, table: &[Var]) -> bool {
        let n = table.len();
        self.real.len() == n
            && self.integer.len() == n
            && self.boolean.len() == n
            && self.string.len() == n
    }

    #[inline]
    pub fn real(&self, vr: u32) -> f64 {
        self.real[vr as usize]
    }
    /// The `N` reals from `first` on, with one bounds check (a model's inputs read each step).
    #[inline]
    pub fn real_run<const N: usize>(&self, first: u32) -> [f64; N] {
        let run = &self.real[first as usize..first as usize + N];
        std::array::from_fn(|i| run[i])
    }
    #[inline]
    pub fn set_real(&mut self, vr: u32, value: f64) {
        self.real[vr as usize] = value;
    }
    /// Sets the reals from `first` on to `xs`, with one bounds check (a model's outputs
    /// written in groups).
    #[inline]
    pub fn set_real_run(&mut self, first: u32, xs: &[f64]) {
        self.real[first as usize..first as usize + xs.len()].copy_from_slice(xs);
    }
    #[inline]
    pub fn integer(&self, vr: u32) -> i32 {
        self.integer[vr as usize]
    }
    #[inline]
    pub fn set_integer(&mut self, vr: u32, value: i32) {
        self.integer[vr as usize] = value;
    }
    #[inline]
    pub fn boolean(&self, vr: u32) -> bool {
        self.boolean[vr as usize]
    }
    #[inline]
    pub fn set_boolean(&mut self, vr: u32, value: bool) {
        self.boolean[vr as usize] = value;
    }
    #[inline]
    pub fn string(&self, vr: u32) -> &str {
        &self.string[vr as usize]
    }
    pub fn set_string(&mut self, vr: u32, value: &str) {
        value.clone_into(&mut self.string[vr as usize]);
    }
}
