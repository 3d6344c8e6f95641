//! `solstice`: run, check and inspect MDO problems written in YAML.

mod figures;
mod plot;
mod plot3d;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand, ValueEnum};
use solstice_engine::check::check_partials;
use solstice_engine::driver::{Problem, Report, RunOptions};
use solstice_engine::error::SetupError;
use solstice_engine::model::GraphView;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "solstice",
    version,
    about = "Declarative MDO: YAML problems, AD partials, coupling strategies"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a problem and write DIR/report.json.
    Run {
        /// The problem file.
        file: String,
        /// Output folder (default `out/<problem name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Override any YAML value by dotted path, e.g. `driver.type=mdf`.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Treat setup warnings (unconnected inputs) as errors.
        #[arg(long)]
        strict: bool,
        /// Print only the summary.
        #[arg(long, short)]
        quiet: bool,
    },
    /// Validate a problem without running it.
    Check {
        /// The problem file.
        file: String,
        /// Override any YAML value by dotted path.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Treat setup warnings as errors.
        #[arg(long)]
        strict: bool,
    },
    /// Compare every component's AD partials with central finite differences.
    CheckPartials {
        /// The problem file.
        file: String,
        /// Override any YAML value by dotted path.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Relative tolerance.
        #[arg(long, default_value_t = 1e-6)]
        tolerance: f64,
        /// Finite-difference step (relative to max(|x|, 1)).
        #[arg(long, default_value_t = 1e-6)]
        step: f64,
    },
    /// Show the model graph and its coupled blocks.
    Graph {
        /// The problem file.
        file: String,
        /// Output format.
        #[arg(long, value_enum, default_value_t = GraphFormat::Dot)]
        format: GraphFormat,
    },
    /// List every registered component type with its inputs, outputs and options.
    Components,
    /// Print the JSON Schema of the problem format.
    Schema,
}

#[derive(Clone, Copy, ValueEnum)]
enum GraphFormat {
    Dot,
    Json,
}

fn main() -> ExitCode {
    // a closed pipe (`solstice run … | head`) ends the program quietly, as for other Unix tools,
    // instead of making `println!` panic
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of one signal before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    match real_main() {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

fn load(file: &str, set: &[String], strict: bool) -> Result<Problem, ExitCode> {
    let registry = solstice_components::registry();
    match Problem::load(file, set, &registry) {
        Ok(p) => {
            for w in &p.model.warnings {
                eprintln!("{}: {w}", if strict { "error" } else { "warning" });
            }
            if strict && !p.model.warnings.is_empty() {
                eprintln!(
                    "error: --strict: {} setup warning(s)",
                    p.model.warnings.len()
                );
                return Err(ExitCode::from(1));
            }
            Ok(p)
        }
        Err(e) => {
            report_setup_error(&e);
            Err(ExitCode::from(1))
        }
    }
}

fn report_setup_error(e: &SetupError) {
    eprintln!("error: {e}");
}

fn real_main() -> Result<ExitCode> {
    let cli = Cli::parse();
    match cli.command {
        Command::Run {
            file,
            out,
            set,
            strict,
            quiet,
        } => {
            let mut problem = match load(&file, &set, strict) {
                Ok(p) => p,
                Err(code) => return Ok(code),
            };
            if !quiet {
                println!(
                    "solstice: {} — driver {}, {} components, {} coupled block(s)",
                    problem.spec.name,
                    problem.spec.driver.name(),
                    problem.model.core.slots.len(),
                    problem.model.blocks.len()
                );
            }
            let report = problem.run(&RunOptions { verbose: !quiet });
            let dir = out.unwrap_or_else(|| PathBuf::from("out").join(&problem.spec.name));
            std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
            let path = dir.join("report.json");
            std::fs::write(&path, serde_json::to_string_pretty(&report)?)
                .with_context(|| format!("writing {}", path.display()))?;
            print_summary(&report);
            println!("report: {}", path.display());
            if let Some(solstice_engine::driver::TimeSeries { columns, rows }) =
                report.timeseries.clone().or_else(|| problem.timeseries())
            {
                let mut csv = columns.join(",");
                csv.push('\n');
                for row in &rows {
                    let cells: Vec<String> = row.iter().map(|v| format!("{v:.12e}")).collect();
                    csv.push_str(&cells.join(","));
                    csv.push('\n');
                }
                let ts = dir.join(if problem.phase.is_some() || columns[0] == "time" {
                    "timeseries.csv"
                } else {
                    "table.csv"
                });
                std::fs::write(&ts, csv).with_context(|| format!("writing {}", ts.display()))?;
                println!("table: {}", ts.display());
                figures::write_plots(&problem.spec.plots, &columns, &rows, &report, &dir);
            }
            Ok(if report.status == "converged" {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(3)
            })
        }
        Command::Check { file, set, strict } => {
            let problem = match load(&file, &set, strict) {
                Ok(p) => p,
                Err(code) => return Ok(code),
            };
            let view = GraphView::of(&problem.model);
            println!("{}: ok", file);
            println!("execution sequence: {}", view.sequence.join(" → "));
            for (members, solver) in &view.blocks {
                println!("coupled block: [{}] solved by {solver}", members.join(", "));
            }
            let t = &problem.targets;
            println!(
                "design variables: {}; constraints: {}; objective: {}",
                t.design.len(),
                t.constraints.len(),
                t.objective.as_ref().map_or("none", |o| o.name.as_str())
            );
            if let Some(sim) = &problem.simulation {
                for line in sim.describe() {
                    println!("{line}");
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::CheckPartials {
            file,
            set,
            tolerance,
            step,
        } => {
            let mut problem = match load(&file, &set, false) {
                Ok(p) => p,
                Err(code) => return Ok(code),
            };
            let ok = check_problem_partials(&mut problem, step, tolerance, 0)?;
            Ok(if ok {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            })
        }
        Command::Graph { file, format } => {
            let problem = match load(&file, &[], false) {
                Ok(p) => p,
                Err(code) => return Ok(code),
            };
            let view = GraphView::of(&problem.model);
            match format {
                GraphFormat::Dot => print!("{}", view.to_dot()),
                GraphFormat::Json => println!("{}", serde_json::to_string_pretty(&view)?),
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Components => {
            let registry = solstice_components::registry();
            for e in registry.entries() {
                println!("{} — {}", e.name, e.description);
                match registry.build(&e.name, &serde_json::Value::Null) {
                    Ok(d) => {
                        for v in d.io().inputs() {
                            println!(
                                "    in  {:<12} {:?} {}  {}",
                                v.name,
                                v.shape,
                                v.units.as_deref().unwrap_or("-"),
                                v.description
                            );
                        }
                        for v in d.io().outputs() {
                            println!(
                                "    out {:<12} {:?} {}  {}",
                                v.name,
                                v.shape,
                                v.units.as_deref().unwrap_or("-"),
                                v.description
                            );
                        }
                    }
                    Err(_) => println!("    (inputs and outputs depend on the options)"),
                }
                if let Some(props) = e
                    .options_schema
                    .get("properties")
                    .and_then(|p| p.as_object())
                {
                    for (k, v) in props {
                        let doc = v.get("description").and_then(|d| d.as_str()).unwrap_or("");
                        println!("    option {k}: {doc}");
                    }
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Command::Schema => {
            println!(
                "{}",
                serde_json::to_string_pretty(&solstice_engine::spec::problem_schema())?
            );
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// Draws the file's plots from the time series; a plot that cannot be drawn is reported and
/// skipped (the run's results are already written).
/// Prints the partials check of every component of `problem`, and of every scenario file it
/// runs (at the quantities it starts with), indented by nesting; false when any fails.
fn check_problem_partials(
    problem: &mut Problem,
    step: f64,
    tolerance: f64,
    depth: usize,
) -> Result<bool> {
    let pad = "  ".repeat(depth);
    let mut ok = true;
    if !problem.model.core.slots.is_empty() {
        if let Err(e) = problem.model.run() {
            eprintln!("warning: the model run before the check failed: {e}");
        }
        let checks = check_partials(&mut problem.model.core, step, tolerance);
        println!(
            "{pad}{:<20} {:<22} {:>6} {:>13} {:>12} {:>12}  result",
            "component", "type", "passes", "columns", "max abs", "max rel"
        );
        for c in &checks {
            println!(
                "{pad}{:<20} {:<22} {:>6} {:>13} {:>12.3e} {:>12.3e}  {}",
                c.component,
                c.kind,
                c.dual_passes,
                format!("{}/{}", c.columns_checked.0, c.columns_checked.1),
                c.max_abs_error,
                c.max_rel_error,
                if c.piecewise_constant {
                    "piecewise constant, not differenced"
                } else if c.passed {
                    "ok"
                } else {
                    "FAIL"
                }
            );
            if !c.passed {
                ok = false;
                if let Some((of, wrt, a, f)) = &c.worst {
                    println!("{pad}    worst: d{of}/d{wrt}: AD {a:.9e}, FD {f:.9e}");
                }
                for (of, wrt, f) in &c.undeclared {
                    println!("{pad}    undeclared: d{of}/d{wrt} = {f:.3e} (FD) is outside the declared sparsity");
                }
            }
        }
    }
    let scenarios: Vec<_> = problem
        .subproblems
        .iter()
        .filter_map(|s| s.scenario.clone())
        .collect();
    for scenario in scenarios {
        println!("{pad}scenario `{}` ({}):", scenario.name, scenario.file);
        let set = scenario.overrides_available(&problem.spec.quantities);
        let mut nested = match load(&scenario.file, &set, false) {
            Ok(p) => p,
            Err(_) => return Ok(false),
        };
        ok &= check_problem_partials(&mut nested, step, tolerance, depth + 1)?;
    }
    Ok(ok)
}

/// A vector for the summary: whole when short, else its ends.
fn brief(v: &[f64]) -> String {
    if v.len() <= 6 {
        format!("{v:?}")
    } else {
        format!(
            "[{:.6}, {:.6}, {:.6}, … {:.6}] ({} values)",
            v[0],
            v[1],
            v[2],
            v[v.len() - 1],
            v.len()
        )
    }
}

fn print_summary(r: &Report) {
    println!("status: {} ({})", r.status, r.message);
    if let Some(o) = &r.objective {
        println!("objective {} = {:.10}", o.name, o.value);
    }
    for (k, v) in &r.design_variables {
        println!("  {k} = {}", brief(v));
    }
    for (k, c) in &r.constraints {
        println!(
            "  {k} = {}  [{}]",
            brief(&c.value),
            if c.satisfied { "satisfied" } else { "VIOLATED" }
        );
    }
    println!(
        "iterations {}, model evaluations {}, linearizations {}, wall time {:.3} ms",
        r.iterations,
        r.counts.model_evaluations,
        r.counts.linearizations,
        r.wall_time_s * 1e3
    );
}
