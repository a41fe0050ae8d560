//! `schuler simulate`: one FMU on its own, at a fixed communication step, its outputs to CSV.

use std::ffi::CString;
use std::io::Write;

use anyhow::{Context, Result, anyhow, bail};
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::schema::{Causality, ScalarVariable, ScalarVariableElement};
use fmi::traits::FmiInstance;

use crate::csv;
use crate::fmu::Fmu;

#[derive(Debug, Clone)]
pub struct Options {
    pub start_time: f64,
    pub stop_time: f64,
    pub step: f64,
    /// `NAME=VALUE` pairs applied before initialization.
    pub start_values: Vec<(String, String)>,
    pub logging: bool,
}

impl Options {
    pub fn check(&self) -> Result<()> {
        if !(self.step > 0.0 && self.step.is_finite()) {
            bail!("--step must be > 0, got {}", self.step);
        }
        if !(self.stop_time > self.start_time && self.stop_time.is_finite()) {
            bail!(
                "--stop-time must be > the start time {}, got {}",
                self.start_time,
                self.stop_time
            );
        }
        Ok(())
    }
}

/// A `NAME=VALUE` argument.
pub fn parse_assignment(s: &str) -> Result<(String, String)> {
    let (name, value) = s
        .split_once('=')
        .ok_or_else(|| anyhow!("--start-value \"{s}\" is not of the form NAME=VALUE"))?;
    Ok((name.trim().to_owned(), value.trim().to_owned()))
}

fn status(
    call: &str,
    name: &str,
    r: std::result::Result<impl Sized, fmi::fmi2::Fmi2Error>,
) -> Result<()> {
    r.map(|_| ())
        .map_err(|e| anyhow!("{call}({name}) returned {e}"))
}

/// Sets one variable from its text form, parsed by the variable's type.
pub fn set_from_text(inst: &mut InstanceCS, var: &ScalarVariable, text: &str) -> Result<()> {
    let vr = [var.value_reference];
    let name = &var.name;
    let bad = |what: &str| anyhow!("--start-value {name}={text}: not {what}");
    match var.elem {
        ScalarVariableElement::Real(_) => {
            let v: f64 = text.parse().map_err(|_| bad("a number"))?;
            status("fmi2SetReal", name, inst.set_real(&vr, &[v]))
        }
        ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
            let v: i32 = text.parse().map_err(|_| bad("an integer"))?;
            status("fmi2SetInteger", name, inst.set_integer(&vr, &[v]))
        }
        ScalarVariableElement::Boolean(_) => {
            let v = match text {
                "true" | "1" => 1,
                "false" | "0" => 0,
                _ => return Err(bad("true or false")),
            };
            status("fmi2SetBoolean", name, inst.set_boolean(&vr, &[v]))
        }
        ScalarVariableElement::String => {
            let v = CString::new(text).map_err(|_| bad("a string without NUL"))?;
            status("fmi2SetString", name, inst.set_string(&vr, &[v]))
        }
    }
}

/// Reads the current values of `vars` as CSV fields.
pub fn read_fields(
    inst: &mut InstanceCS,
    vars: &[&ScalarVariable],
    out: &mut Vec<String>,
) -> Result<()> {
    out.clear();
    for v in vars {
        let vr = [v.value_reference];
        let field = match v.elem {
            ScalarVariableElement::Real(_) => {
                let mut x = [0.0];
                status("fmi2GetReal", &v.name, inst.get_real(&vr, &mut x))?;
                csv::number(x[0])
            }
            ScalarVariableElement::Integer(_) | ScalarVariableElement::Enumeration => {
                let mut x = [0];
                status("fmi2GetInteger", &v.name, inst.get_integer(&vr, &mut x))?;
                x[0].to_string()
            }
            ScalarVariableElement::Boolean(_) => {
                let mut x = [0];
                status("fmi2GetBoolean", &v.name, inst.get_boolean(&vr, &mut x))?;
                (x[0] != 0).to_string()
            }
            ScalarVariableElement::String => {
                let mut x = [CString::default()];
                status("fmi2GetString", &v.name, inst.get_string(&vr, &mut x))?;
                csv::field(&x[0].to_string_lossy())
            }
        };
        out.push(field);
    }
    Ok(())
}

/// What a finished (or stopped) run did.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub steps: usize,
    pub end_time: f64,
}

/// Runs the FMU from start to stop, writing a CSV row at the start and after every step.
/// Rows are written as they are computed, so a run that fails keeps what it had.
pub fn simulate(fmu: &Fmu, opts: &Options, out: &mut dyn Write) -> Result<Outcome> {
    opts.check()?;
    let name = fmu.description().model_name.clone();
    let mut inst = fmu
        .import
        .instantiate_cs(&name, false, opts.logging)
        .map_err(|e| anyhow!("fmi2Instantiate failed: {e}"))?;
    for (var_name, text) in &opts.start_values {
        let var = fmu.variable(var_name)?;
        if var.causality == Causality::Output {
            bail!("--start-value {var_name}: an output cannot be set");
        }
        set_from_text(&mut inst, var, text)?;
    }
    status(
        "fmi2EnterInitializationMode",
        &name,
        FmiInstance::enter_initialization_mode(
            &mut inst,
            None,
            opts.start_time,
            Some(opts.stop_time),
        ),
    )?;
    status(
        "fmi2ExitInitializationMode",
        &name,
        FmiInstance::exit_initialization_mode(&mut inst),
    )?;

    let outputs = fmu.outputs();
    let header: Vec<String> = std::iter::once("time".to_owned())
        .chain(outputs.iter().map(|v| csv::field(&v.name)))
        .collect();
    writeln!(out, "{}", header.join(","))?;
    let mut fields = Vec::with_capacity(outputs.len());
    let mut write_row = |inst: &mut InstanceCS, t: f64, out: &mut dyn Write| -> Result<()> {
        read_fields(inst, &outputs, &mut fields)?;
        writeln!(out, "{},{}", csv::number(t), fields.join(","))?;
        Ok(())
    };
    write_row(&mut inst, opts.start_time, out)?;

    // Times are start + i·h, not a running sum, so that long runs do not drift off the grid.
    let span = opts.stop_time - opts.start_time;
    let n = ((span / opts.step) - 1e-9).ceil().max(1.0) as usize;
    let mut t = opts.start_time;
    for i in 1..=n {
        let t_next = if i == n {
            opts.stop_time
        } else {
            opts.start_time + i as f64 * opts.step
        };
        inst.do_step(t, t_next - t, true)
            .map_err(|e| anyhow!("fmi2DoStep at t = {t} returned {e}"))
            .inspect_err(|_| {
                let _ = out.flush();
            })?;
        t = t_next;
        write_row(&mut inst, t, out)?;
    }
    out.flush().context("cannot write the results")?;
    status("fmi2Terminate", &name, FmiInstance::terminate(&mut inst))?;
    Ok(Outcome {
        steps: n,
        end_time: t,
    })
}
