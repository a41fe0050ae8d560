//! From a [`FlyScenario`] to a [`Flight`] ([`Flight::prepare`]), in named steps: the numbers
//! checked (`Grid::check`), the FMUs opened (`open`: the shipped ones exported when absent or
//! stale), wired (`wire`), set (`set`), the grid fixed against the mission (`grid`) and what
//! is recorded chosen (`record`); everything that can be checked before running is.
//!
//! Knows the engine ([`cosim`]), the flight contract ([`crate::contract`]), the shipped FMUs
//! ([`crate::package`]) and [`crate::scenario::spec`]; not the file formats a scenario came
//! from, nor the result types.

use anyhow::{Result, bail};
use cosim::fmu::did_you_mean;
use cosim::model_description::{Causality, ScalarVariable};
use cosim::{FmiVersion, Fmu, Options, System, Value, VarRef, VarType};

use crate::contract::{
    self, GNSS, GnssAiding, IMU_GRADE, INS, MOTION, SEED, TRACK_FIT, TRUTH, TrackFit,
};
use crate::csv::number;
use crate::package;
use crate::places;
use crate::scenario::spec::{
    DEFAULT_OUTPUT_INTERVAL, DEFAULT_STEP, DEFAULT_STOP_TIME, FlyScenario, FmuSource, Location,
    ParamSpec, ParamValue, Set, located,
};
use crate::scenario::wiring::{check_fed, value, wire};

/// A scenario with its FMUs open and its system checked, ready to fly.
pub struct Flight {
    pub name: String,
    pub description: Option<String>,
    pub system: System,
    pub options: Options,
    /// The INS's IMU grade and seed as they will be set (given, or the FMU's start values).
    pub grade: String,
    pub seed: i64,
    /// The truth's recorded track's fit residual, when it flies one.
    pub track_fit: Option<TrackFit>,
    /// When the INS filters GNSS fixes: the receiver's outages and the degrees of freedom of
    /// an update, derived once ([`gnss_aiding`]).
    pub gnss: Option<GnssAiding>,
}

impl Flight {
    /// Opens the FMUs (exporting the shipped ones when needed), wires and sets them, and
    /// checks what can be checked before running: variables, types, the IMU grade, the grid.
    pub fn prepare(scenario: &FlyScenario) -> Result<Flight> {
        Flight::prepare_as(scenario, FmiVersion::V2)
    }

    /// [`Flight::prepare`] with the shipped FMUs of that FMI version (the files a scenario
    /// names are opened as what they are).
    pub fn prepare_as(scenario: &FlyScenario, fmi: FmiVersion) -> Result<Flight> {
        let s = scenario;
        // The numbers first: they need no FMU.
        let numbers = Grid::check(s)?;
        let parameters = parameters(s);
        let mut system = open(s, fmi, numbers.gnss)?;
        let motion = system.fmu(MOTION).is_ok();
        wire(s, &mut system, numbers.gnss, motion)?;
        set(s, &mut system, &parameters, numbers.gnss)?;
        check_fed(s, &system)?;
        let (grade, seed) = ins_setup(&system, &parameters)?;
        let (options, track_fit) = grid(s, &mut system, &numbers, motion)?;
        record(&mut system);
        let gnss = gnss_aiding(&system).map_err(|e| outages_located(s, &parameters, e))?;
        Ok(Flight {
            name: s.name.clone(),
            description: s.description.clone(),
            system,
            options,
            grade,
            seed,
            track_fit,
            gnss,
        })
    }
}

/// What is checked of a scenario's numbers before any FMU is opened: the step and output
/// interval (given or the defaults), and whether it flies with GNSS aiding.
struct Grid {
    step: f64,
    output_interval: f64,
    gnss: bool,
}

impl Grid {
    /// The step, stop time and output interval are positive, the IMU grade is one the INS
    /// knows, the seed fits the INS's Integer, the aiding is known.
    fn check(s: &FlyScenario) -> Result<Grid> {
        let step = match &s.step {
            Some(h) => check_positive("step", h)?,
            None => DEFAULT_STEP,
        };
        if let Some(t) = &s.stop_time {
            check_positive("stop_time", t)?;
        }
        let output_interval = match &s.output_interval {
            Some(dt) => check_positive("output_interval", dt)?,
            // The first multiple of the step at or after one second.
            None => ((DEFAULT_OUTPUT_INTERVAL / step) - 1e-9).ceil().max(1.0) * step,
        };
        check_grade(s)?;
        if let Some((seed, at)) = &s.seed
            && i32::try_from(*seed).is_err()
        {
            bail!(located(
                at,
                format!(
                    "seed {seed} is outside the Integer range of the INS, {} … {}",
                    i32::MIN,
                    i32::MAX
                )
            ));
        }
        let gnss = match &s.aiding {
            None => false,
            Some((a, _)) if a == "none" => false,
            Some((a, _)) if a == "gnss" => true,
            Some((a, at)) => bail!(located(at, format!("aiding \"{a}\": valid are none, gnss"))),
        };
        Ok(Grid {
            step,
            output_interval,
            gnss,
        })
    }
}

fn check_positive(what: &str, (x, at): &(f64, Option<Location>)) -> Result<f64> {
    if *x > 0.0 && x.is_finite() {
        Ok(*x)
    } else if x.is_nan() || x.is_infinite() {
        Err(located(
            at,
            format!(
                "{what} must be a finite number of seconds, got {}",
                number(*x)
            ),
        ))
    } else {
        Err(located(
            at,
            format!("{what} must be > 0, got {}", number(*x)),
        ))
    }
}

/// The IMU grade, checked once, where it is given (the shortcut `imu`, `--imu` or `[ins]
/// imu_grade`): one the INS knows ([`contract::grades`]).
fn check_grade(s: &FlyScenario) -> Result<()> {
    let given = s.imu.iter().map(|(g, at)| (g, at)).chain(
        s.parameters
            .iter()
            .filter(|p| p.instance == INS && p.var == IMU_GRADE)
            .filter_map(|p| match &p.value {
                ParamValue::Str(g) => Some((g, &p.at)),
                _ => None,
            }),
    );
    for (g, at) in given {
        if contract::is_grade(g) {
            continue;
        }
        let names = contract::grades();
        let hint = did_you_mean(g, names.iter().copied());
        bail!(located(
            at,
            format!(
                "unknown IMU grade \"{g}\" ({hint}valid: {})",
                names.join(", ")
            ),
        ));
    }
    Ok(())
}

/// The parameters as set: the scenario's, then its shortcuts `imu` and `seed`.
fn parameters(s: &FlyScenario) -> Vec<ParamSpec> {
    let mut parameters = s.parameters.clone();
    if let Some((g, at)) = &s.imu {
        parameters.push(ParamSpec {
            instance: INS.into(),
            var: IMU_GRADE.into(),
            value: ParamValue::Str(g.clone()),
            at: at.clone(),
        });
    }
    if let Some((seed, at)) = &s.seed {
        parameters.push(ParamSpec {
            instance: INS.into(),
            var: SEED.into(),
            value: ParamValue::Integer(*seed),
            at: at.clone(),
        });
    }
    parameters
}

/// The system of the scenario's FMUs (and the receiver, when aided and not named), each
/// opened from where it comes; a flight needs a `truth` and an `ins`.
fn open(s: &FlyScenario, fmi: FmiVersion, gnss: bool) -> Result<System> {
    let mut fmus = s.fmus.clone();
    if gnss && !fmus.iter().any(|(n, _, _)| n == GNSS) {
        fmus.push((GNSS.into(), FmuSource::Shipped(GNSS.into()), None));
    }
    let mut system = System::new();
    let mut shipped_places = None;
    for (instance, source, at) in &fmus {
        let path = match source {
            FmuSource::Shipped(id) => {
                let places = match &mut shipped_places {
                    Some(p) => p,
                    None => shipped_places.insert(places::fmu_places(s.fmu_dir.as_deref())?),
                };
                package::find_shipped(fmi, id, places)
                    .map_err(|e| located(at, format!("FMU {instance}: {e:#}")))?
            }
            FmuSource::File(p) => {
                if !p.is_file() {
                    bail!(located(
                        at,
                        format!("FMU {instance}: file {} not found", p.display())
                    ));
                }
                p.clone()
            }
            FmuSource::Archive { archive, entry } => {
                let fmu = package::open_archived(archive, entry)
                    .map_err(|e| located(at, format!("FMU {instance}: {e:#}")))?;
                system
                    .add_fmu(instance.clone(), fmu)
                    .map_err(|e| located(at, e))?;
                continue;
            }
        };
        let fmu = Fmu::open(&path).map_err(|e| located(at, format!("FMU {instance}: {e:#}")))?;
        system
            .add_fmu(instance.clone(), fmu)
            .map_err(|e| located(at, e))?;
    }
    for needed in [TRUTH, INS] {
        if system.fmu(needed).is_err() {
            let names: Vec<&str> = system.fmus.iter().map(|(n, _)| n.as_str()).collect();
            bail!(
                "{}fly needs FMU instances named truth and ins; this scenario has {}",
                s.file
                    .as_ref()
                    .map_or(String::new(), |f| format!("{}: ", f.display())),
                names.join(", ")
            );
        }
    }
    Ok(system)
}

/// The parameters (typed by each variable, a Real's unit converted with its FMU's own
/// declared units; outputs refused), the receiver's defaults when aided, then every `--set`.
fn set(s: &FlyScenario, system: &mut System, parameters: &[ParamSpec], gnss: bool) -> Result<()> {
    for p in parameters {
        let target = format!("{}.{}", p.instance, p.var);
        let fmu = system.fmu(&p.instance).map_err(|e| {
            located(
                &p.at,
                format!(
                    "[{}]: {}",
                    p.instance,
                    e.to_string().replace("FMU instance", "instance")
                ),
            )
        })?;
        let v = fmu
            .variable(&p.var)
            .map_err(|e| located(&p.at, format!("{target}: {e}")))?;
        let ty = v.kind.var_type();
        let value = match &p.value {
            // A Real in a unit ("25 ug"), converted with the FMU's own declared units.
            ParamValue::Str(text) if ty == VarType::Real => {
                Value::parse_for(text, v, fmu.description())
                    .map_err(|e| located(&p.at, format!("{target}: {e}")))?
            }
            given => given
                .to_value(ty)
                .map_err(|e| located(&p.at, format!("{target} is {ty}, {e}")))?,
        };
        if matches!(v.causality, Causality::Output | Causality::Independent) {
            bail!(located(
                &p.at,
                format!("{target} cannot be set (causality {})", v.causality)
            ));
        }
        check_value(&target, v, &value).map_err(|e| located(&p.at, e))?;
        system.set(&target, value).map_err(|e| located(&p.at, e))?;
    }
    if gnss {
        prepare_gnss(s, system, parameters)?;
    }
    for set in &s.sets {
        apply_set(system, set)?;
    }
    Ok(())
}

/// `--set FMU.NAME=VALUE`: typed by the variable, refused for outputs.
fn apply_set(system: &mut System, set: &Set) -> Result<()> {
    let (s, r) = (&set.given, &set.target);
    let v = system
        .variable(r)
        .map_err(|e| anyhow::anyhow!("--set {s}: {e}"))?
        .1
        .clone();
    if matches!(v.causality, Causality::Output | Causality::Independent) {
        bail!("--set {s}: {r} cannot be set (causality {})", v.causality);
    }
    system
        .set_text(&r.to_string(), &set.text)
        .map_err(|e| anyhow::anyhow!("--set {s}: {e}"))?;
    if let Some(value) = system.setting(r) {
        check_value(&r.to_string(), &v, value).map_err(|e| anyhow::anyhow!("--set {s}: {e}"))?;
    }
    Ok(())
}

/// A value given for `target` (variable `v`) is one its FMU can take: a Real finite, a Real or
/// Integer inside the `min`/`max` the model description declares, in its unit, numbers as
/// written (so that the refusal is where the value was written, not at the FMU's first call).
fn check_value(target: &str, v: &ScalarVariable, value: &Value) -> Result<(), String> {
    let x = match value {
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        _ => return Ok(()),
    };
    if !x.is_finite() {
        return Err(format!("{target} = {}: not a finite number", number(x)));
    }
    let (lo, hi) = (v.kind.min(), v.kind.max());
    if lo.is_some_and(|lo| x < lo) || hi.is_some_and(|hi| x > hi) {
        let unit = v.unit().map(|u| format!(" {u}")).unwrap_or_default();
        let bound = |b: Option<f64>, inf: &str| b.map_or(inf.to_owned(), number);
        return Err(format!(
            "{target} = {}{unit} is outside its valid range [{}, {}]{unit}",
            number(x),
            bound(lo, "-inf"),
            bound(hi, "inf")
        ));
    }
    Ok(())
}

/// `aiding = "gnss"`: the INS filters the fixes (`gnss_aiding = position` unless given),
/// assumes the receiver's own noise and lever arm unless given (parameter connections
/// `gnss.sigma_horizontal` → `ins.gnss_sigma_horizontal` …), and the receiver gets a seed the
/// batch varies ([`step_at_rate`] checks the fix interval, once everything is set).
fn prepare_gnss(s: &FlyScenario, system: &mut System, parameters: &[ParamSpec]) -> Result<()> {
    let given = |inst: &str, var: &str| {
        parameters
            .iter()
            .any(|p| p.instance == inst && p.var == var)
            || s.sets
                .iter()
                .any(|set| set.target.fmu == inst && set.target.var == var)
    };
    if !given(INS, "gnss_aiding") {
        system.set("ins.gnss_aiding", "position")?;
    }
    for (from, to) in [
        ("sigma_horizontal", "gnss_sigma_horizontal"),
        ("sigma_vertical", "gnss_sigma_vertical"),
        ("sigma_velocity", "gnss_sigma_velocity"),
        ("lever_arm_x", "gnss_lever_arm_x"),
        ("lever_arm_y", "gnss_lever_arm_y"),
        ("lever_arm_z", "gnss_lever_arm_z"),
    ] {
        if !given(INS, to) {
            system.connect_parameter(&format!("gnss.{from}"), &format!("ins.{to}"))?;
        }
    }
    if system.setting(&VarRef::new(GNSS, SEED)).is_none() {
        system.set("gnss.seed", 1)?;
    }
    Ok(())
}

/// What the INS will run with, for the summary: its IMU grade and seed, given or its FMU's
/// start values.
fn ins_setup(system: &System, parameters: &[ParamSpec]) -> Result<(String, i64)> {
    let given = |var: &str| {
        parameters
            .iter()
            .rev()
            .find(|p| p.instance == INS && p.var == var)
            .map(|p| p.value.clone())
    };
    let ins = system.fmu(INS)?;
    let grade = match given(IMU_GRADE) {
        Some(ParamValue::Str(g)) => g,
        _ => match ins.start(IMU_GRADE) {
            Some(Value::String(g)) => g,
            _ => contract::default_grade().to_owned(),
        },
    };
    let seed = match given(SEED) {
        Some(ParamValue::Integer(s)) => s,
        _ => match ins.start(SEED) {
            Some(Value::Integer(s)) => i64::from(s),
            _ => 1,
        },
    };
    Ok((grade, seed))
}

/// When the truth's mission ends and, for a recorded track, its fit residual, asked of the
/// truth itself in one initialization (`mission_end` and [`TRACK_FIT`], computed when it
/// initializes); `None` for a truth FMU without them.
fn mission_end(system: &System) -> Result<(Option<f64>, Option<TrackFit>)> {
    let truth = system.fmu(TRUTH)?;
    if truth.variable("mission_end").is_err() {
        return Ok((None, None));
    }
    let fit = TRACK_FIT.iter().all(|n| truth.variable(n).is_ok());
    let mut names = vec!["mission_end"];
    if fit {
        names.extend(TRACK_FIT);
    }
    let v = cosim::probe(system, TRUTH, &names, 0.0)?;
    let track_fit = fit
        .then(|| TrackFit::from_values(std::array::from_fn(|k| v[k + 1].as_f64())))
        .flatten();
    Ok((Some(v[0].as_f64()), track_fit))
}

/// The grid: the whole mission by default, and never past its end (a run that cannot
/// complete is refused before it starts); the receiver and the motion platform stepped at
/// their rates ([`step_at_rate`]).
fn grid(
    s: &FlyScenario,
    system: &mut System,
    numbers: &Grid,
    motion: bool,
) -> Result<(Options, Option<TrackFit>)> {
    let step = numbers.step;
    let (end, track_fit) = mission_end(system)?;
    let stop_time = match (&s.stop_time, end) {
        (Some((t, at)), Some(end)) if *t > end * (1.0 + 1e-12) => bail!(located(
            at,
            format!(
                "stop_time {} s is past the end of the mission at {e} s; give at most {e} s, \
                 or leave it out to fly the whole mission",
                number(*t),
                e = number(end)
            )
        )),
        (Some((t, _)), _) => *t,
        (None, Some(end)) => end,
        (None, None) => system
            .fmu(TRUTH)?
            .description()
            .default_experiment
            .as_ref()
            .and_then(|e| e.stop_time)
            .unwrap_or(DEFAULT_STOP_TIME),
    };
    if step > stop_time {
        bail!(located(
            &s.step.as_ref().and_then(|s| s.1.clone()),
            format!(
                "step {} s is longer than the flight: the stop time is {} s",
                number(step),
                number(stop_time)
            )
        ));
    }
    if numbers.gnss {
        step_at_rate(system, &GNSS_FIXES, step, stop_time)?;
    }
    if motion {
        step_at_rate(system, &MOTION_FRAMES, step, stop_time)?;
    }
    let options = Options {
        start_time: 0.0,
        stop_time,
        step,
        algorithm: s.algorithm.unwrap_or_default(),
        output_interval: Some(numbers.output_interval),
        logging: false,
    };
    Ok((options, track_fit))
}

/// What is recorded: the truth, then the INS, then any other FMU, every output.
fn record(system: &mut System) {
    let mut order: Vec<&str> = vec![TRUTH, INS];
    order.extend(
        system
            .fmus
            .iter()
            .map(|(n, _)| n.as_str())
            .filter(|n| *n != TRUTH && *n != INS),
    );
    // The INS's 15-state NEES is of its filter against its `truth_*` inputs: a column
    // only when something feeds them (a scenario's connections), not numbers against zeros.
    let truth_fed = system
        .connections
        .iter()
        .any(|c| c.to.fmu == INS && c.to.var.starts_with("truth_"));
    let record: Vec<VarRef> = order
        .iter()
        .flat_map(|n| {
            let fmu = system.fmu(n).expect("listed");
            fmu.outputs()
                .filter(|v| truth_fed || !(*n == INS && v.name == "nees"))
                .map(|v| VarRef::new(*n, &v.name))
                .collect::<Vec<_>>()
        })
        .collect();
    system.record = Some(record);
}

/// When the INS filters GNSS fixes (an instance `gnss`, and `ins.gnss_aiding` other than
/// none): the receiver's outages (start, duration; s; refused as the receiver refuses them:
/// [`schuler_nav::outages::all`]) and the degrees of freedom of one update (3, or 6 with
/// velocity), from the parameters as set or their start values.
pub fn gnss_aiding(s: &System) -> Result<Option<GnssAiding>, String> {
    let value = |fmu: &str, var: &str| value(s, fmu, var);
    let aiding = match value(INS, "gnss_aiding") {
        Some(Value::String(a)) if a != "none" => a,
        _ => return Ok(None),
    };
    if s.fmu(GNSS).is_err() {
        return Ok(None);
    }
    let real = |var: &str| match value(GNSS, var) {
        Some(Value::Real(x)) => x,
        _ => 0.0,
    };
    let list = match value(GNSS, "outages") {
        Some(Value::String(list)) => list,
        _ => String::new(),
    };
    let outages = schuler_nav::outages::all(real("outage_start"), real("outage_duration"), &list)?;
    let dof = if aiding == "position-velocity" {
        6.0
    } else {
        3.0
    };
    Ok(Some(GnssAiding { outages, dof }))
}

/// A refusal of the receiver's outages, where they were given: a `--set gnss.outages`, else
/// the scenario's `[gnss] outages`, else where `outage_start` or `outage_duration` was given
/// (the last of each, as it is the one applied).
fn outages_located(s: &FlyScenario, parameters: &[ParamSpec], e: String) -> anyhow::Error {
    for vars in [&["outages"][..], &["outage_start", "outage_duration"]] {
        let set = s
            .sets
            .iter()
            .rev()
            .find(|set| set.target.fmu == GNSS && vars.contains(&set.target.var.as_str()));
        if let Some(set) = set {
            return anyhow::anyhow!("--set {}: gnss: {e}", set.given);
        }
        let given = parameters
            .iter()
            .rev()
            .find(|p| p.instance == GNSS && vars.contains(&p.var.as_str()));
        if let Some(p) = given {
            return located(&p.at, format!("gnss: {e}"));
        }
    }
    anyhow::anyhow!("gnss: {e}")
}

/// `at.instance` acts only every 1/`at.var` s from the start (Hz, as set — scenario, `--set`,
/// typed and unit-converted — or its start value; 0 or less: on every step): refused unless
/// those times fall on the steps for the whole flight (the FMUs count a time hit within 1e-6
/// of its interval, so a rate off by a little drifts off the steps), and, when it is
/// Schuler's own `at.model` (which holds in between), stepped only there.
fn step_at_rate(system: &mut System, at: &Rate, step: f64, stop: f64) -> Result<()> {
    let (instance, var) = (at.instance, at.var);
    let rate = match system.setting(&VarRef::new(instance, var)) {
        Some(Value::Real(r)) => Some(*r),
        _ => match system.fmu(instance)?.start(var) {
            Some(Value::Real(r)) => Some(r),
            _ => None,
        },
    };
    let Some(rate) = rate.filter(|&r| r > 0.0) else {
        return Ok(());
    };
    let per = (1.0 / (rate * step)).round();
    // How far the n-th step falls from the n-th time, in intervals, at the end.
    let drift = (per * step * rate - 1.0).abs() * (stop * rate).max(1.0);
    if per < 1.0 || drift > 1e-7 {
        bail!(
            "{instance}.{var} = {} Hz: the {} every {} s do not fall on the steps \
             of {} s; choose a rate whose interval is a multiple of the step{}",
            number(rate),
            at.what,
            number(1.0 / rate),
            number(step),
            at.or
        );
    }
    let ours = system.fmu(instance)?.description().model_name == at.model;
    if let (true, Some(n)) = (ours, std::num::NonZeroUsize::new(per as usize)) {
        system.step_every(instance, n)?;
    }
    Ok(())
}

/// Schuler's receiver does nothing between fix times (`fmu-gnss`: it reads its inputs only in
/// the step that ends on one): stepped at its fix interval, it makes the same fixes at the same
/// times, and the master spares the calls in between (flights start at 0 s, a fix time).
const GNSS_FIXES: Rate = Rate {
    instance: "gnss",
    var: "rate",
    model: "SchulerGnss",
    what: "fixes",
    or: "",
};

/// The motion computer does nothing between its frames (`fmu-motion/src/frames.rs`): stepped
/// once a frame, the numbers are the same to the bit.
const MOTION_FRAMES: Rate = Rate {
    instance: "motion",
    var: "frame_rate",
    model: "SchulerMotion",
    what: "frames",
    or: ", or 0 to run the motion computer on every step",
};

/// An FMU that acts at a rate of its own: see [`step_at_rate`].
struct Rate {
    instance: &'static str,
    var: &'static str,
    /// Its model name: only Schuler's own is known to hold between those times.
    model: &'static str,
    /// What happens at that rate, plural.
    what: &'static str,
    /// What else the user may choose, appended to the refusal.
    or: &'static str,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::spec::Overrides;

    #[test]
    fn numbers_and_grades_are_checked_before_any_fmu_is_opened() {
        let mut s = FlyScenario::built_in("london-glasgow").unwrap();
        s.fmus = vec![(
            "truth".into(),
            FmuSource::File("/nonexistent.fmu".into()),
            None,
        )];
        let err = |s: &FlyScenario| format!("{:#}", Flight::prepare(s).err().unwrap());
        let mut t = s.clone();
        t.apply(&Overrides {
            step: Some(0.0),
            ..Overrides::default()
        });
        assert_eq!(err(&t), "step must be > 0, got 0");
        let mut t = s.clone();
        t.apply(&Overrides {
            imu: Some("tactcal".into()),
            ..Overrides::default()
        });
        assert!(err(&t).starts_with("unknown IMU grade \"tactcal\" (did you mean tactical?"));
        assert!(
            err(&s).contains("/nonexistent.fmu not found"),
            "{}",
            err(&s)
        );
    }
}
