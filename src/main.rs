//! The `isoswarm` command line: run scenarios, inspect shapes, replay and import traces.
//!
//! `cargo run --release` runs the embedded default scenario and prints a table per phase.

mod interrupt;
mod render;
mod seeds;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use isoswarm_core::contour::ZeroContour;
use isoswarm_core::scenario::{Overrides, RobotModel, Scenario};
use isoswarm_core::shapes::Shape;
use isoswarm_core::sim::contour_resolution;

/// Prints a line to stdout; a closed pipe (`isoswarm … | head`) ends the program quietly
/// instead of panicking as `println!` would.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        if let Err(e) = writeln!(std::io::stdout().lock(), $($arg)*) {
            if e.kind() == std::io::ErrorKind::BrokenPipe {
                std::process::exit(0);
            }
            eprintln!("isoswarm: error: cannot write to stdout: {e}");
            std::process::exit(1);
        }
    }};
}

/// The scenario `isoswarm run` uses when none is named.
const DEFAULT_SCENARIO: &str = "grasp";

#[derive(Parser)]
#[command(
    name = "isoswarm",
    version,
    about = "Swarm shape control with interpolated implicit functions"
)]
struct Cli {
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (a shipped name or a TOML file) and report every phase.
    Run(RunArgs),
    /// Run a scenario over many seeds in parallel and report each phase over the seeds: a
    /// Markdown table (`table.md`), the figures as JSON (`seeds.json`), and the fraction
    /// within δ against time per phase, median and spread (`fraction_within.png`).
    Seeds(SeedsArgs),
    /// Render a recorded trace as an animated GIF.
    Render {
        /// The trace (`trace.mcap` of `isoswarm run`).
        trace: PathBuf,
        /// Output file (.gif).
        #[arg(long)]
        out: PathBuf,
        /// Simulated seconds between frames [default: the run's length / 150].
        #[arg(long)]
        every: Option<f64>,
        /// Frames per second of the animation.
        #[arg(long, default_value_t = 10)]
        fps: u16,
        /// Width in pixels.
        #[arg(long, default_value_t = 480)]
        width: u32,
    },
    /// Package an FMU (FMI 2.0 or 3.0 co-simulation) that FMI tools load.
    Fmu {
        /// Which model: `controller` (poses in, wheel commands out) or `swarm`.
        #[arg(long, default_value = "controller")]
        model: String,
        /// FMI version: 2 or 3.
        #[arg(long, default_value_t = 3)]
        fmi: u32,
        /// Number of robots (fixed in the packaged model description).
        #[arg(long, default_value_t = 20)]
        robots: usize,
        /// Output file (.fmu).
        #[arg(long)]
        out: PathBuf,
    },
    /// Replay a recorded trace against a fresh controller and compare its outputs.
    ///
    /// Exit status 0 when every output matches (bit for bit at --tolerance 0), 2 on a
    /// mismatch (or when no step could be compared), 1 when the trace cannot be replayed. A
    /// truncated trace replays up to its last complete chunk, with a warning.
    Replay {
        /// The trace (`trace.mcap` of `isoswarm run`, or of `isoswarm import`).
        trace: PathBuf,
        /// Largest accepted |recorded - replayed| per value; 0 compares bit for bit.
        #[arg(long, default_value_t = 0.0)]
        tolerance: f64,
        /// Write the full report as JSON to this file.
        #[arg(long)]
        report: Option<PathBuf>,
        /// How many mismatches the report lists.
        #[arg(long, default_value_t = 20)]
        max_listed: usize,
        /// Control period (s) [default: from the scenario stored in the trace].
        #[arg(long)]
        dt: Option<f64>,
    },
    /// Run the controller open-loop on poses recorded by another tool (an MCAP channel of
    /// foxglove.PosesInFrame or foxglove.FrameTransforms, JSON or protobuf) and write its
    /// commands to a new trace.
    Import {
        /// The MCAP file with the poses.
        input: PathBuf,
        /// Output trace (.mcap).
        #[arg(long)]
        out: PathBuf,
        /// The channel [default: the only one with a known pose schema].
        #[arg(long)]
        topic: Option<String>,
        /// Scenario (shipped name or TOML file) giving the controller's parameters, shapes,
        /// schedule, control period and sensing range.
        #[arg(long, default_value = "grasp_point_mass")]
        scenario: String,
    },
    /// List the shipped shapes, or describe one (name or TOML file).
    Shape {
        /// Shape name or path; omitted: list the shipped shapes.
        shape: Option<String>,
    },
}

#[derive(clap::Args, Default)]
struct RunArgs {
    /// Scenario name (shipped) or path to a scenario TOML file.
    scenario: Option<String>,
    /// Output folder (default: `out/<scenario>/`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Override the scenario's seed.
    #[arg(long)]
    seed: Option<u64>,
    /// Override the number of robots. The start region and the arena grow with the square
    /// root of the count, keeping the scenario's density; the shapes keep their size, so a
    /// contour holds only as many robots as fit along it and the rest crowd around it.
    #[arg(long)]
    robots: Option<usize>,
    /// Override the simulated duration (s).
    #[arg(long)]
    duration: Option<f64>,
}

#[derive(clap::Args)]
struct SeedsArgs {
    /// Scenario name (shipped) or path to a scenario TOML file.
    scenario: String,
    /// Seeds: an inclusive range `1..20`, or a list `1,4,7`.
    #[arg(long, default_value = "1..20")]
    seeds: String,
    /// Output folder (default: `out/<scenario>-seeds/`).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Override the number of robots (as for `run`).
    #[arg(long)]
    robots: Option<usize>,
    /// Override the simulated duration (s).
    #[arg(long)]
    duration: Option<f64>,
}

fn main() {
    match real_main() {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            // One clear line: the error and its causes, never a panic trace.
            let mut msg = e.to_string();
            for cause in e.chain().skip(1) {
                let c = cause.to_string();
                if !msg.contains(&c) {
                    msg.push_str(": ");
                    msg.push_str(&c);
                }
            }
            eprintln!("isoswarm: error: {msg}");
            std::process::exit(1);
        }
    }
}

/// Runs the command; returns the exit status (0, or 130/143 for a run stopped by a signal).
fn real_main() -> Result<i32> {
    let cli = Cli::parse();
    let done = match cli.command.unwrap_or(Command::Run(RunArgs::default())) {
        // The run loop on a pool thread: see `isoswarm_core::sim::on_pool`.
        Command::Run(args) => return isoswarm_core::sim::on_pool(|| run(args)),
        Command::Seeds(args) => run_seeds(args),
        Command::Shape { shape } => shape_info(shape),
        Command::Import {
            input,
            out,
            topic,
            scenario,
        } => {
            let s = Scenario::load(&scenario)?;
            let glyph = isoswarm_run::robot_glyph(&s, &isoswarm_world::Er1Params::default());
            let r =
                isoswarm_trace::import::import_poses(&input, topic.as_deref(), &s, glyph, &out)?;
            say!(
                "imported {} steps of {} robots from {} ({}, {}) with scenario {}: wrote {} ({} messages)",
                r.steps,
                r.robots,
                r.topic,
                r.schema,
                r.encoding,
                s.name,
                out.display(),
                r.recording.total_messages()
            );
            Ok(())
        }
        Command::Replay {
            trace,
            tolerance,
            report,
            max_listed,
            dt,
        } => replay_trace(&trace, tolerance, report.as_deref(), max_listed, dt),
        Command::Render {
            trace,
            out,
            every,
            fps,
            width,
        } => render_gif(&trace, &out, every, fps, width),
        Command::Fmu {
            model,
            fmi,
            robots,
            out,
        } => {
            let kind = isoswarm_fmu::ModelKind::parse(&model)?;
            isoswarm_fmu::build_fmu(kind, fmi, robots, &out)?;
            say!(
                "wrote {} ({model}, FMI {fmi}, {robots} robots)",
                out.display()
            );
            Ok(())
        }
    };
    done.map(|()| 0)
}

fn load_scenario(args: &RunArgs) -> Result<Scenario> {
    let name = args.scenario.as_deref().unwrap_or(DEFAULT_SCENARIO);
    let mut s = Scenario::load(name)?;
    let overrides = Overrides {
        robots: args.robots,
        duration: args.duration,
        seed: args.seed,
    };
    // The core's message starts with the override's name, which is the flag's.
    let grew = s
        .apply(&overrides)
        .map_err(|e| anyhow::anyhow!("--{}", e.message))?;
    if let Some(k) = grew {
        say!(
            "{} robots: start region and arena scaled by {k:.2} to keep the scenario's density",
            s.robot_count()
        );
    }
    Ok(s)
}

fn run_seeds(args: SeedsArgs) -> Result<()> {
    let seeds = seeds::parse_seeds(&args.seeds)?;
    let s = load_scenario(&RunArgs {
        scenario: Some(args.scenario.clone()),
        robots: args.robots,
        duration: args.duration,
        ..RunArgs::default()
    })?;
    let out = args
        .out
        .unwrap_or_else(|| isoswarm_run::default_out_dir(&format!("{}-seeds", s.name)));
    let wall = Instant::now();
    let md = seeds::seeds_report(&s, &seeds, &out)?;
    for line in md.lines() {
        say!("{line}");
    }
    say!(
        "{} seeds in {:.1} s; wrote {}, {} and {}",
        seeds.len(),
        wall.elapsed().as_secs_f64(),
        out.join("table.md").display(),
        out.join("seeds.json").display(),
        out.join("fraction_within.png").display()
    );
    Ok(())
}

fn run(args: RunArgs) -> Result<i32> {
    let s = load_scenario(&args)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| isoswarm_run::default_out_dir(&s.name));
    remove_old_pictures(&out)?;
    let stop =
        interrupt::stop_on_signals().context("cannot register the Ctrl-C/SIGTERM handler")?;
    let bar = indicatif::ProgressBar::new((s.duration_s() * 10.0).round() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {msg}")
            .expect("static template")
            .progress_chars("=> "),
    );
    // A set-up stage that lasts more than a second is named, so a long set-up is not taken
    // for a hang.
    let shown = bar.clone();
    let watch = isoswarm_core::stage::watch(std::time::Duration::from_secs(1), move |stage| {
        shown.suspend(|| eprintln!("set-up: {stage}…"))
    });
    let run = isoswarm_run::run_in_folder(&s, &out, &stop.flag, |p| {
        if p.steps % 10 == 0 {
            let rtf = p.t / p.wall_s.max(1e-9);
            bar.set_position((p.t * 10.0).round() as u64);
            bar.set_message(format!("t = {:.0} s, real-time factor {rtf:.0}", p.t));
        }
    });
    drop(watch);
    bar.finish_and_clear();
    let mut run = run?;
    say!(
        "wrote {} ({:.1} MB, {} messages)",
        run.trace_path.display(),
        run.trace.bytes as f64 / 1e6,
        run.trace.total_messages()
    );
    let drawing = Instant::now();
    draw_phases(&s, &run, &out)?;
    let summary = &mut run.summary;
    summary.time.pictures_s = drawing.elapsed().as_secs_f64();
    summary.wall_seconds += summary.time.pictures_s;
    summary.real_time_factor = summary.sim_seconds / summary.wall_seconds.max(1e-9);
    for line in summary.table().lines() {
        say!("{line}");
    }
    let (time, st) = (&summary.time, &summary.time.steps);
    say!(
        "time: set-up {:.2} s, physics {:.2} s, sensing {:.2} s, controller {:.2} s, metrics {:.2} s, \
         switches {:.2} s, logging {:.2} s, pictures {:.2} s",
        time.setup_s,
        st.physics_s,
        st.sense_s,
        st.control_s,
        st.metrics_s,
        st.switch_s,
        time.logging_s,
        time.pictures_s
    );
    let path = summary.write(&out)?;
    say!("wrote {}", path.display());
    if summary.interrupted {
        say!(
            "interrupted at t = {:.1} s: the trace and summary cover the run so far",
            summary.sim_seconds
        );
        return Ok(stop.exit_code());
    }
    Ok(0)
}

/// Removes the phase pictures (`NN_<shape>.png`) a previous run left in `out`, so none of them
/// sits beside this run's files.
fn remove_old_pictures(out: &std::path::Path) -> Result<()> {
    let Ok(entries) = std::fs::read_dir(out) else {
        return Ok(());
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        let b = name.as_bytes();
        if b.len() > 7
            && b[0].is_ascii_digit()
            && b[1].is_ascii_digit()
            && b[2] == b'_'
            && name.ends_with(".png")
        {
            std::fs::remove_file(e.path())
                .with_context(|| format!("cannot remove {}", e.path().display()))?;
        }
    }
    Ok(())
}

/// Draws each phase as it ended: its function, zero contour and robots, with its figures.
fn draw_phases(s: &Scenario, run: &isoswarm_run::FolderRun, out: &std::path::Path) -> Result<()> {
    let glyph = render_glyph(s);
    for end in &run.phase_ends {
        let contour = end.contour.clone().unwrap_or_else(|| {
            ZeroContour::extract(&end.function, s.arena, contour_resolution(&s.arena))
        });
        let scene = render::Scene {
            function: &end.function,
            contour: &contour,
            view: s.arena,
            robots: &end.poses,
            glyph,
            label: run.summary.phase_label(&run.summary.phases[end.phase]),
        };
        render::save_png(
            &scene,
            800,
            &out.join(format!("{:02}_{}.png", end.phase + 1, end.name)),
        )?;
    }
    Ok(())
}

/// How robots are drawn in pictures: the point-mass disc or the ER1 footprint.
fn render_glyph(s: &Scenario) -> render::RobotGlyph {
    match s.robots.model {
        RobotModel::PointMass => render::RobotGlyph::Disc(s.point_mass.radius),
        RobotModel::Er1 => {
            let r = isoswarm_world::Er1Params::default();
            render::RobotGlyph::Box(r.footprint_length, r.footprint_width, r.footprint_center_x)
        }
    }
}

/// Draws the ground truth of a trace frame by frame over the function of the moment.
fn render_gif(
    trace: &std::path::Path,
    out: &std::path::Path,
    every: Option<f64>,
    fps: u16,
    width: u32,
) -> Result<()> {
    use isoswarm_trace::read::{TraceEvent, TraceReader};
    if fps == 0 || !(16..=4096).contains(&width) {
        bail!("--fps must be at least 1 and --width between 16 and 4096");
    }
    let reader = TraceReader::open(trace)?;
    let meta = reader.meta().clone();
    let scenario = Scenario::from_toml_str(
        &meta.scenario_text,
        &format!("{} (scenario in the trace)", trace.display()),
    )?;
    let glyph = render_glyph(&scenario);
    let every = every.unwrap_or(scenario.duration_s() / 150.0);
    if !(every.is_finite() && every > 0.0) {
        bail!("--every must be a positive number of seconds");
    }
    let view = scenario.arena;
    if isoswarm_trace::output::same_file(out, trace) {
        bail!(
            "--out {} is the trace itself: choose another file",
            out.display()
        );
    }
    // Drawn under a temporary name and renamed once complete: a failure leaves no broken GIF.
    let partial = isoswarm_trace::output::Partial::new(out);
    let file = std::fs::File::create(partial.path())
        .with_context(|| format!("cannot create {}", out.display()))?;
    let mut encoder: Option<gif::Encoder<std::io::BufWriter<std::fs::File>>> = None;
    let mut file = Some(std::io::BufWriter::new(file));
    let mut background: Option<tiny_skia::Pixmap> = None;
    let mut name = String::new();
    let (mut next, mut frames) = (0.0, 0usize);
    for event in reader {
        match event {
            Err(e) => {
                // A truncated trace still renders up to its last complete chunk.
                eprintln!("isoswarm: warning: {e}");
                break;
            }
            Ok(TraceEvent::Function(f)) => {
                let contour = ZeroContour::extract(&f.function, view, contour_resolution(&view));
                background = Some(render::background(&f.function, &contour, view, width)?);
                name = f.name.clone();
            }
            Ok(TraceEvent::Truth(t)) if t.t + 1e-9 >= next => {
                let Some(bg) = &background else { continue };
                next = t.t + every;
                let poses: Vec<[f64; 3]> = (0..t.x.len())
                    .filter(|&i| t.active[i])
                    .map(|i| [t.x[i], t.y[i], t.theta[i]])
                    .collect();
                let mut pm = bg.clone();
                let label = vec![
                    format!("{name}  t = {:.1} s", t.t),
                    format!("{} robots", poses.len()),
                ];
                render::overlay(&mut pm, view, &poses, glyph, &label);
                let (w, h) = (pm.width() as u16, pm.height() as u16);
                if encoder.is_none() {
                    let mut e =
                        gif::Encoder::new(file.take().expect("file taken once"), w, h, &[])?;
                    e.set_repeat(gif::Repeat::Infinite)?;
                    encoder = Some(e);
                }
                let mut rgba = pm.take();
                let mut frame = gif::Frame::from_rgba_speed(w, h, &mut rgba, 20);
                frame.delay = (100 / fps).max(1);
                encoder
                    .as_mut()
                    .expect("encoder created above")
                    .write_frame(&frame)?;
                frames += 1;
            }
            Ok(_) => {}
        }
    }
    if frames == 0 {
        bail!(
            "{}: no ground-truth poses after a function broadcast: nothing to draw",
            trace.display()
        );
    }
    let file = encoder
        .expect("a frame was written")
        .into_inner()
        .with_context(|| format!("cannot write {}", out.display()))?;
    file.into_inner()
        .map_err(|e| e.into_error())
        .and_then(|f| f.sync_all())
        .and_then(|()| partial.commit().map(|_| ()))
        .with_context(|| format!("cannot write {}", out.display()))?;
    say!("wrote {} ({frames} frames)", out.display());
    Ok(())
}

/// `isoswarm replay`: prints the summary, writes the report, exits 2 on a mismatch.
fn replay_trace(
    trace: &std::path::Path,
    tolerance: f64,
    report_path: Option<&std::path::Path>,
    max_listed: usize,
    dt: Option<f64>,
) -> Result<()> {
    use isoswarm_trace::replay::{ReplayOptions, replay};
    if let Some(p) = report_path
        && isoswarm_trace::output::same_file(p, trace)
    {
        bail!(
            "--report {} is the trace itself: choose another file",
            p.display()
        );
    }
    let options = ReplayOptions {
        tolerance,
        max_listed,
        dt,
    };
    let report = replay(trace, &options)?;
    for line in report.summary().lines() {
        say!("{line}");
    }
    if let Some(tr) = report.truncated {
        eprintln!(
            "isoswarm: warning: {}: truncated at byte {}: replayed up to its last complete chunk",
            trace.display(),
            tr.offset
        );
    }
    if let Some(p) = report_path {
        let json = serde_json::to_string_pretty(&report)? + "\n";
        isoswarm_trace::output::write_atomically(p, json.as_bytes())
            .with_context(|| format!("cannot write {}", p.display()))?;
        say!("wrote {}", p.display());
    }
    if !report.passed() {
        std::process::exit(2);
    }
    Ok(())
}

fn shape_info(shape: Option<String>) -> Result<()> {
    match shape {
        None => {
            say!(
                "{:<18} {:>11} {:>10} {:>10} {:>6} {:>8}  source",
                "shape",
                "constraints",
                "length m",
                "condition",
                "well",
                "strays m"
            );
            for name in Shape::builtin_names() {
                let s = Shape::builtin(name)?;
                say!(
                    "{:<18} {:>11} {:>10.1} {:>10.1e} {:>6.2} {:>8.3}  {}",
                    s.name,
                    s.constraints.len(),
                    s.outline_length(),
                    s.report.condition,
                    s.check.well_depth,
                    s.check.max_deviation,
                    s.source
                );
            }
        }
        Some(name) => {
            let s = Shape::load(&name)?;
            say!("{}: {}", s.name, s.source);
            say!(
                "  outlines:    {} ({:.1} m in all)",
                s.outlines.len(),
                s.outline_length()
            );
            say!("  constraints: {}", s.constraints.len());
            say!("  condition:   {:.2e}", s.report.condition);
            say!(
                "  residual:    {:.1e} (relative)",
                s.report.max_relative_residual
            );
            let b = s.bounds();
            say!(
                "  bounds:      x {:.2}..{:.2} m, y {:.2}..{:.2} m",
                b.min_x,
                b.max_x,
                b.min_y,
                b.max_y
            );
            let c = &s.check;
            say!(
                "  |grad f|:    {:.2} min, {:.2} median on the outline",
                c.min_gradient,
                c.median_gradient
            );
            say!(
                "  well:        |f| at {} m from the outline at least {:.2} of a signed \
                 distance's",
                isoswarm_core::shapes::CHECK_DELTA,
                c.well_depth
            );
            say!(
                "  contour:     {} piece(s), within {:.3} m of the outline",
                c.pieces,
                c.max_deviation
            );
            for w in &c.warnings {
                say!("  warning:     {w}");
            }
        }
    }
    Ok(())
}
