//! `schuler batch` and `schuler merge`: the arguments, and printing what the library did.

use std::path::PathBuf;

use anyhow::{Result, bail};

use crate::batch::{self, PARTIAL, Plan, closing_lines};
use crate::cli::flags::{ImuFlag, RunFlags};
use crate::console;

/// `schuler batch`'s command line. The shared flags' helps that differ from `fly`'s are
/// reworded here.
#[derive(Debug, Clone, clap::Args)]
#[command(
    mut_arg("output_interval", |a| a.help(
        "Time between statistics rows (s), a multiple of the step; default 10 s"
    )),
    mut_arg("quiet", |a| a.help("No progress line and no closing summary")),
    after_help = "\
Examples:
  schuler batch london-amsterdam --runs 1000
  schuler batch long-haul --runs 100 --seed 7 --shard 0/4 --out mc/shard-0 --resume

Scenario files: docs/scenarios.md; `schuler scenarios --template` prints an annotated one."
)]
pub struct BatchArgs {
    /// A built-in scenario (see `schuler scenarios`) or a scenario file (TOML).
    #[arg(default_value = "london-amsterdam")]
    pub scenario: String,
    /// Number of runs N: runs 0 … N−1.
    #[arg(long, value_name = "N")]
    pub runs: u64,
    /// Worker threads, each with its own FMU instances; default: the available cores.
    #[arg(long, value_name = "T")]
    pub threads: Option<usize>,
    /// Batch seed S (0 … 2^32−1): run i flies with the INS seed splitmix64(S·2^32 + i) >> 33.
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u32,
    #[command(flatten)]
    pub imu: ImuFlag,
    /// Output folder; default: out/batch-<scenario>-<grade>-seed<S> (-gnss when aided).
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Run only the runs i with i % M == K and write DIR/partial.json, for `schuler merge`;
    /// default: every run, and the statistics.
    #[arg(long, value_name = "K/M")]
    pub shard: Option<String>,
    /// Skip the runs already in DIR/journal.bin (of an interrupted batch of the same setup).
    #[arg(long)]
    pub resume: bool,
    #[command(flatten)]
    pub run: RunFlags,
}

impl BatchArgs {
    /// What the library runs; each `--set` parsed here, once.
    pub fn plan(&self) -> Result<Plan> {
        Ok(Plan {
            scenario: self.scenario.clone(),
            runs: self.runs,
            threads: self.threads,
            seed: self.seed,
            out: self.out.clone(),
            shard: self.shard.clone(),
            resume: self.resume,
            overrides: self.run.overrides(&self.imu, None)?,
            progress: console::progress_wanted(self.run.quiet),
        })
    }
}

/// `schuler merge`'s command line.
#[derive(Debug, Clone, clap::Args)]
#[command(after_help = "\
Examples:
  schuler merge mc/shard-0 mc/shard-1 mc/shard-2 mc/shard-3 --out mc/all
  schuler merge mc/shard-*/partial.json --out mc/all --quiet")]
pub struct MergeArgs {
    /// The output folders (or partial.json files) of `schuler batch --shard K/M`, one per shard.
    #[arg(required = true, value_name = "DIR")]
    pub parts: Vec<PathBuf>,
    /// Where to write the merged results.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// No closing summary.
    #[arg(long, short)]
    pub quiet: bool,
}

/// A batch that replaced the results of another setup says so, even when quiet.
fn say_replaced(o: &batch::Outcome) {
    if let Some(r) = &o.replaced {
        eprintln!(
            "note: replaced the results of another setup in {}: {r}",
            o.dir.display()
        );
    }
}

/// `schuler batch`: runs, prints the closing lines unless quiet; every run failing is an
/// error (after the files are written).
pub fn batch(a: BatchArgs) -> Result<()> {
    console::install_logger(false);
    let o = batch::batch(&a.plan()?)?;
    say_replaced(&o);
    if !a.run.quiet {
        print!("{}", closing_lines(&o));
    }
    let r = &o.results;
    if r.ok() == 0
        && let Some(w) = r.rows.values().next()
    {
        bail!(
            "every run failed (see {}); the first: {}",
            o.dir
                .join(if o.shard.is_some() {
                    PARTIAL
                } else {
                    "runs.csv"
                })
                .display(),
            w.message
        );
    }
    Ok(())
}

/// `schuler merge`.
pub fn merge(a: MergeArgs) -> Result<()> {
    let o = batch::merge(&a.parts, &a.out)?;
    say_replaced(&o);
    if !a.quiet {
        print!("{}", closing_lines(&o));
    }
    Ok(())
}
