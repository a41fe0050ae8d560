//! A scenario's wiring ([`wire`]): its own connections, then the default wiring
//! ([`crate::scenario::builtin`]) for what they leave unfed, or theirs alone with `wiring =
//! "replace"`; and the check that nothing the navigation reads is left unfed ([`check_fed`],
//! by the flight contract's [`contract::ins_needs`]), before the first step.
//!
//! Knows the engine's [`System`], the flight contract and [`crate::scenario::spec`]; a step
//! of [`crate::scenario::prepare`].

use anyhow::{Result, bail};
use cosim::model_description::Causality;
use cosim::{ErrorKind, Kind, System, Value, VarRef};

use crate::contract::{self, GNSS, INS};
use crate::scenario::builtin::{default_connections, gnss_connections, motion_connections};
use crate::scenario::spec::{ConnectionSpec, FlyScenario, Location, ParamValue, Wiring, located};

/// Checks that `instance.var` exists, with suggestions, for a located error.
fn check_variable(system: &System, r: &str, at: &Option<Location>, what: &str) -> Result<()> {
    let v = VarRef::parse(r).map_err(|e| located(at, format!("{what}: {e}")))?;
    let fmu = system
        .fmu(&v.fmu)
        .map_err(|e| located(at, format!("{what}: {e}")))?;
    fmu.variable(&v.var)
        .map_err(|e| located(at, format!("{what}: {v}: {e}")))?;
    Ok(())
}

/// The connections: the scenario's first, then the default wiring (the truth → INS set, the
/// motion platform's when it flies, the receiver's when aided) for whatever they leave
/// unfed; with `wiring = "replace"` only the scenario's (and the receiver's when aided, unless
/// the scenario feeds `ins.gnss_fix_count` itself). Within each, one by one first, then by
/// name (which skips the targets already taken).
pub(crate) fn wire(s: &FlyScenario, system: &mut System, gnss: bool, motion: bool) -> Result<()> {
    let rates = s.parameters.iter().any(|p| {
        p.instance == INS
            && p.var == "imu_input"
            && matches!(&p.value, ParamValue::Str(v) if v == "rates")
    }) || s
        .sets
        .iter()
        .any(|set| set.target == VarRef::new(INS, "imu_input") && set.text == "rates");
    let own = s.connections.clone().unwrap_or_default();
    let add = s.wiring == Wiring::Add || s.connections.is_none();
    let mut defaults = Vec::new();
    if add {
        defaults = default_connections(rates);
        if motion {
            defaults.extend(motion_connections());
        }
    }
    if gnss && (add || !own.iter().any(|c| c.to == "ins.gnss_fix_count")) {
        defaults.extend(gnss_connections(gnss_lever_arm(s)));
    }
    connect(system, &own, false)?;
    connect(system, &defaults, true)
}

/// Makes `connections`, one by one first, then by name; `defaults` (the default wiring) leave
/// out a target already taken, and a by-name connection that finds none left.
fn connect(system: &mut System, connections: &[ConnectionSpec], defaults: bool) -> Result<()> {
    let (single, by_name): (Vec<_>, Vec<_>) = connections
        .iter()
        .partition(|c| c.from.contains('.') || c.to.contains('.'));
    for c in single {
        let what = format!("connection {} -> {}", c.from, c.to);
        check_variable(system, &c.from, &c.at, &what)?;
        check_variable(system, &c.to, &c.at, &what)?;
        let to = VarRef::parse(&c.to)?;
        if defaults && system.connections.iter().any(|k| k.to == to) {
            continue;
        }
        match c.kind {
            Kind::Input => system.connect(&c.from, &c.to),
            Kind::Parameter => system.connect_parameter(&c.from, &c.to),
        }
        .map_err(|e| located(&c.at, format!("{what}: {e}")))?;
    }
    for c in by_name {
        match system.connect_by_name(&c.from, &c.to, c.kind, &c.suffix) {
            Ok(_) => {}
            Err(e) if defaults && matches!(e.kind(), ErrorKind::NothingToConnect { .. }) => {}
            Err(e) => bail!(located(
                &c.at,
                format!("connection {} -> {}: {e}", c.from, c.to)
            )),
        }
    }
    Ok(())
}

/// Every input the navigation reads ([`contract::ins_needs`], by the INS's `imu_input`,
/// `altitude_aiding` and `gnss_aiding` as set or their start values) is connected or set:
/// refused before the first step otherwise, naming them, as an INS flying on its inputs'
/// start values is not navigating.
pub(crate) fn check_fed(s: &FlyScenario, system: &System) -> Result<()> {
    let text = |var: &str, default: &str| match value(system, INS, var) {
        Some(Value::String(v)) => v,
        _ => default.to_owned(),
    };
    let needs = contract::ins_needs(
        &text("imu_input", "increments"),
        &text("altitude_aiding", "baro"),
        &text("gnss_aiding", "none"),
    );
    let ins = system.fmu(INS)?;
    let unfed: Vec<String> = needs
        .iter()
        .filter(|n| {
            ins.variable(n)
                .is_ok_and(|v| v.causality == Causality::Input)
        })
        .filter(|n| {
            let r = VarRef::new(INS, n.as_str());
            !system.connections.iter().any(|c| c.to == r) && system.setting(&r).is_none()
        })
        .map(|n| format!("{INS}.{n}"))
        .collect();
    if unfed.is_empty() {
        return Ok(());
    }
    let mut remedies = vec!["connect them with [[connection]]s".to_owned()];
    if s.wiring == Wiring::Replace {
        remedies.push("drop wiring = \"replace\", so that the default wiring feeds them".into());
    }
    if unfed.iter().any(|n| n.starts_with("ins.gnss_")) && !s.gnss_aided() {
        remedies.push("fly with aiding = \"gnss\", which wires the receiver to them".into());
    }
    bail!(
        "{}the navigation reads inputs that nothing feeds: {} (neither connected nor set, they \
         would stay at their start values for the whole flight); {}",
        s.file
            .as_ref()
            .map_or(String::new(), |f| format!("{}: ", f.display())),
        unfed.join(", "),
        remedies.join(", or ")
    )
}

/// A variable's value as set, or else its FMU's start value.
pub(crate) fn value(system: &System, fmu: &str, var: &str) -> Option<Value> {
    system
        .setting(&VarRef::new(fmu, var))
        .cloned()
        .or_else(|| system.fmu(fmu).ok()?.start(var))
}

/// Whether the scenario or the command line gives the receiver a lever arm other than 0.
fn gnss_lever_arm(s: &FlyScenario) -> bool {
    let axis = |var: &str| var.starts_with("lever_arm_");
    let nonzero = |v: &ParamValue| match v {
        ParamValue::Float(x) => *x != 0.0,
        ParamValue::Integer(i) => *i != 0,
        _ => true,
    };
    s.parameters
        .iter()
        .any(|p| p.instance == GNSS && axis(&p.var) && nonzero(&p.value))
        || s.sets.iter().any(|set| {
            set.target.fmu == GNSS && axis(&set.target.var) && set.text.parse() != Ok(0.0)
        })
}
