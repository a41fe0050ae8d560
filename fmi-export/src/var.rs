//! The variable table: one `static` slice per model, read by get/set, by the start values and by
//! the `modelDescription.xml` writer alike. A variable's value reference is its index in the table.
//!
//! It owns the row type ([`Var`], whose `Debug` text the GUID hashes), the constructors a model
//! writes its table with, the layout of a table written in [`Group`]s, and the compile-time
//! lookups of value references by name ([`vr_of`], [`vrs_of`], [`run_of`]). It must not know
//! values, instances or any FMI version's calls.

pub use model_description::VarType;
use model_description::{Causality, Initial, Variability};

/// Type, start value and limits of a variable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    Real {
        start: Option<f64>,
        min: f64,
        max: f64,
        unit: Option<&'static str>,
        display_unit: Option<&'static str>,
    },
    Integer {
        start: Option<i32>,
        min: i32,
        max: i32,
    },
    Boolean {
        start: Option<bool>,
    },
    String {
        start: Option<&'static str>,
    },
}

impl Kind {
    pub const fn var_type(&self) -> VarType {
        match self {
            Kind::Real { .. } => VarType::Real,
            Kind::Integer { .. } => VarType::Integer,
            Kind::Boolean { .. } => VarType::Boolean,
            Kind::String { .. } => VarType::String,
        }
    }

    pub const fn type_name(&self) -> &'static str {
        self.var_type().name()
    }
}

/// One row of a model's variable table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Var {
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` means the FMI default for the causality/variability pair.
    pub initial: Option<Initial>,
    pub kind: Kind,
}

const fn real(start: Option<f64>) -> Kind {
    Kind::Real {
        start,
        min: f64::NEG_INFINITY,
        max: f64::INFINITY,
        unit: None,
        display_unit: None,
    }
}

impl Var {
    const fn new(name: &'static str, c: Causality, v: Variability, kind: Kind) -> Var {
        Var {
            name,
            description: "",
            causality: c,
            variability: v,
            initial: None,
            kind,
        }
    }

    /// A fixed Real parameter.
    pub const fn param(name: &'static str, start: f64) -> Var {
        Var::new(
            name,
            Causality::Parameter,
            Variability::Fixed,
            real(Some(start)),
        )
    }
    pub const fn param_int(name: &'static str, start: i32) -> Var {
        let kind = Kind::Integer {
            start: Some(start),
            min: i32::MIN,
            max: i32::MAX,
        };
        Var::new(name, Causality::Parameter, Variability::Fixed, kind)
    }
    pub const fn param_bool(name: &'static str, start: bool) -> Var {
        let kind = Kind::Boolean { start: Some(start) };
        Var::new(name, Causality::Parameter, Variability::Fixed, kind)
    }
    pub const fn param_string(name: &'static str, start: &'static str) -> Var {
        let kind = Kind::String { start: Some(start) };
        Var::new(name, Causality::Parameter, Variability::Fixed, kind)
    }
    /// A continuous Real input.
    pub const fn input(name: &'static str, start: f64) -> Var {
        Var::new(
            name,
            Causality::Input,
            Variability::Continuous,
            real(Some(start)),
        )
    }
    /// A discrete Integer input (a counter another FMU increments).
    pub const fn input_int(name: &'static str, start: i32) -> Var {
        let kind = Kind::Integer {
            start: Some(start),
            min: i32::MIN,
            max: i32::MAX,
        };
        Var::new(name, Causality::Input, Variability::Discrete, kind)
    }
    /// A discrete Boolean output, calculated by the model.
    pub const fn output_bool(name: &'static str) -> Var {
        let kind = Kind::Boolean { start: None };
        Var::new(name, Causality::Output, Variability::Discrete, kind)
    }
    /// A continuous Real output, calculated by the model.
    pub const fn output(name: &'static str) -> Var {
        Var::new(name, Causality::Output, Variability::Continuous, real(None))
    }

    /// A Real the model computes once, at initialization, from its parameters
    /// (`calculatedParameter`, fixed, initial calculated): readable from initialization on.
    pub const fn calculated(name: &'static str) -> Var {
        Var::new(
            name,
            Causality::CalculatedParameter,
            Variability::Fixed,
            real(None),
        )
    }

    /// A discrete Integer output, calculated by the model.
    pub const fn output_int(name: &'static str) -> Var {
        let kind = Kind::Integer {
            start: None,
            min: i32::MIN,
            max: i32::MAX,
        };
        Var::new(name, Causality::Output, Variability::Discrete, kind)
    }

    pub const fn describe(mut self, description: &'static str) -> Var {
        self.description = description;
        self
    }
    /// Parameters that may also change between steps.
    pub const fn tunable(mut self) -> Var {
        self.variability = Variability::Tunable;
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Var {
        if let Kind::Real { unit: u, .. } = &mut self.kind {
            *u = Some(unit);
        }
        self
    }
    pub const fn display_unit(mut self, display: &'static str) -> Var {
        if let Kind::Real {
            display_unit: d, ..
        } = &mut self.kind
        {
            *d = Some(display);
        }
        self
    }
    /// Radians shown in degrees.
    pub const fn angle(self) -> Var {
        self.unit("rad").display_unit("deg")
    }
    pub const fn range(mut self, lo: f64, hi: f64) -> Var {
        if let Kind::Real { min, max, .. } = &mut self.kind {
            *min = lo;
            *max = hi;
        }
        self
    }
    pub const fn range_int(mut self, lo: i32, hi: i32) -> Var {
        if let Kind::Integer { min, max, .. } = &mut self.kind {
            *min = lo;
            *max = hi;
        }
        self
    }

    /// FMI 2.0.4 §4.2.4: which variables `fmi2SetXXX` may write in a state.
    #[inline]
    pub(crate) fn settable_before_init(&self) -> bool {
        let initial = self.initial.or(model_description::default_initial(
            self.causality,
            self.variability,
        ));
        self.variability != Variability::Constant
            && (matches!(initial, Some(Initial::Exact | Initial::Approx))
                || self.causality == Causality::Input)
    }
    #[inline]
    pub(crate) fn settable_after_init(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// A group of a variable table written in parts: single variables, or triads laid out row by
/// row.
pub enum Group {
    Singles(&'static [Var]),
    Triads(&'static [[Var; 3]]),
}

impl Group {
    const fn len(&self) -> usize {
        match self {
            Group::Singles(s) => s.len(),
            Group::Triads(t) => 3 * t.len(),
        }
    }

    const fn get(&self, i: usize) -> Var {
        match self {
            Group::Singles(s) => s[i],
            Group::Triads(t) => t[i / 3][i % 3],
        }
    }
}

/// The number of variables in `groups`: the length of their [`concat_tables`].
pub const fn table_len(groups: &[Group]) -> usize {
    let (mut n, mut g) = (0, 0);
    while g < groups.len() {
        n += groups[g].len();
        g += 1;
    }
    n
}

/// Lays the groups out one after another, in value-reference order; `N` is their
/// [`table_len`].
pub const fn concat_tables<const N: usize>(groups: &[Group]) -> [Var; N] {
    let mut out = [Var::output(""); N];
    let (mut n, mut g) = (0, 0);
    while g < groups.len() {
        let mut i = 0;
        while i < groups[g].len() {
            out[n] = groups[g].get(i);
            n += 1;
            i += 1;
        }
        g += 1;
    }
    assert!(n == N, "N is not the table_len of the groups");
    out
}

/// Finds a variable's value reference by name; for models reading their own table. In a
/// `const` a name not in the table is a compile error.
pub const fn vr_of(table: &[Var], name: &str) -> u32 {
    let mut i = 0;
    while i < table.len() {
        if const_str_eq(table[i].name, name) {
            return i as u32;
        }
        i += 1;
    }
    panic!("variable not in table")
}

/// The value references of `names`, in their order: a triad (`["f_x", "f_y", "f_z"]`) or any
/// group a model reads together. In a `const` a name not in the table is a compile error.
pub const fn vrs_of<const N: usize>(table: &[Var], names: [&str; N]) -> [u32; N] {
    let mut out = [0; N];
    let mut i = 0;
    while i < N {
        out[i] = vr_of(table, names[i]);
        i += 1;
    }
    out
}

/// The first value reference of a run: `names` must follow each other in the table in this
/// order (in a `const`, a compile error if they do not), so that [`crate::Values::real_run`]
/// and [`crate::Values::set_real_run`] reach them all from it.
pub const fn run_of<const N: usize>(table: &[Var], names: [&str; N]) -> u32 {
    let vrs = vrs_of(table, names);
    let mut i = 1;
    while i < N {
        assert!(
            vrs[i] == vrs[0] + i as u32,
            "variables not consecutive in the table"
        );
        i += 1;
    }
    vrs[0]
}

const fn const_str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}
