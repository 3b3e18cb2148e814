//! The `isoswarm` command line: run scenarios, inspect shapes, replay and import traces.
//!
//! `cargo run --release` runs the embedded default scenario and prints a table per phase.

mod interrupt;
mod seeds;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use isoswarm_core::contour::ZeroContour;
use isoswarm_core::pointmass::Bounds;
use isoswarm_core::scenario::{Overrides, Scenario};
use isoswarm_core::shapes::Shape;
use isoswarm_core::sim::contour_resolution;
use isoswarm_figures::Framing;

/// Prints a line to stdout; a closed pipe (`isoswarm … | head`) ends the program quietly
/// instead of panicking as `println!` would.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        // User-given names (a scenario's, a shape's, a path) reach the terminal escaped.
        let text = format!($($arg)*);
        let line = $crate::terminal_safe(&text);
        if let Err(e) = writeln!(std::io::stdout().lock(), "{line}") {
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
    /// within δ against time per phase, median and spread (`fraction_within.png` and
    /// `.svg`).
    Seeds(SeedsArgs),
    /// Render a recorded trace as an animated GIF, drawn as the phase figures are and framed
    /// on the shapes and the swarm over the whole run; the last frame is the run's end.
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
        /// What the frames show: `swarm` (the shapes and the robots) or `arena`.
        #[arg(long, default_value = "swarm")]
        frame: String,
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
        /// A shape file to package after the shipped shapes (repeatable): the first is
        /// `shape` index 8, the next 9, …
        #[arg(long = "shape", value_name = "FILE")]
        shapes: Vec<PathBuf>,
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

#[derive(clap::Args)]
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
    /// Override the simulated duration (s). With --live and no duration the run goes on until
    /// stopped (Ctrl-C).
    #[arg(long)]
    duration: Option<f64>,
    /// Serve the run live to Foxglove (a WebSocket server at ADDR, default 127.0.0.1:8765)
    /// and to a browser (a page on the next port): watch it as it runs, steer it (parameters,
    /// shape switches, the formation, robots) and draw shapes for it to form.
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = isoswarm_trace::live::DEFAULT_ADDR)]
    live: Option<String>,
    /// Let --live bind an address other than loopback (anyone who can reach it can steer the
    /// run).
    #[arg(long, requires = "live")]
    live_public: bool,
    /// With --live: simulated seconds per wall second (default 1), or `max` to run free.
    #[arg(long, requires = "live")]
    speed: Option<String>,
    /// What the phase figures show: `swarm` (the shape and the robots) or `arena`.
    #[arg(long, default_value = "swarm")]
    frame: String,
    /// Width of the phase figures in pixels.
    #[arg(long, default_value_t = isoswarm_figures::DEFAULT_WIDTH)]
    width: u32,
}

impl Default for RunArgs {
    /// `isoswarm run` with no arguments, as clap fills it in (its defaults live in one place).
    fn default() -> Self {
        use clap::{Args as _, FromArgMatches as _};
        let cmd = RunArgs::augment_args(clap::Command::new("run"));
        RunArgs::from_arg_matches(&cmd.get_matches_from(["run"]))
            .expect("`run` parses with no arguments")
    }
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

/// `text` with every control character but newline and tab escaped (`\u{1b}`, `\0`), so
/// that no name from a file can move the cursor, recolour or clear the terminal.
fn terminal_safe(text: &str) -> std::borrow::Cow<'_, str> {
    if !text
        .chars()
        .any(|c| c.is_control() && c != '\n' && c != '\t')
    {
        return std::borrow::Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if c.is_control() && c != '\n' && c != '\t' {
            out.extend(c.escape_default());
        } else {
            out.push(c);
        }
    }
    std::borrow::Cow::Owned(out)
}

fn main() {
    // Without a handler, SIGXFSZ would kill the process on a file-size cap with no message.
    let _ = interrupt::file_size_limit_is_an_error();
    match real_main() {
        Ok(code) => std::process::exit(code),
        Err(e) => {
            // One clear line: the error and its causes, each as its first line without colour
            // codes (a parser's backtrace stays out), never a panic trace.
            let one_line = |e: &dyn std::fmt::Display| isoswarm_trace::read::one_line(e);
            let mut msg = one_line(&e);
            for cause in e.chain().skip(1) {
                let c = one_line(&cause);
                if !msg.contains(&c) {
                    msg.push_str(": ");
                    msg.push_str(&c);
                }
            }
            eprintln!("isoswarm: error: {}", terminal_safe(&msg));
            std::process::exit(1);
        }
    }
}

/// Runs the command; returns the exit status (0, or 130/143 for a run stopped by a signal).
fn real_main() -> Result<i32> {
    let cli = Cli::parse();
    let command = cli.command.unwrap_or(Command::Run(RunArgs::default()));
    if !matches!(command, Command::Run(_)) {
        // A run stops between two steps on its own flag; every other command stops at once.
        interrupt::remove_partials_on_signals()
            .context("cannot register the Ctrl-C/SIGTERM handler")?;
    }
    let done = match command {
        // The run loop on a pool thread: see `isoswarm_core::sim::on_pool`.
        Command::Run(args) => return isoswarm_core::sim::on_pool(|| run(args)),
        Command::Seeds(args) => run_seeds(args),
        Command::Shape { shape } => {
            // A shape of thousands of constraints fits for minutes: its stages are named.
            let _watch = isoswarm_core::stage::watch(std::time::Duration::from_secs(1), |stage| {
                eprintln!("set-up: {stage}…")
            });
            shape_info(shape)
        }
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
            frame,
        } => render_gif(&trace, &out, every, fps, width, Framing::parse(&frame)?),
        Command::Fmu {
            model,
            fmi,
            robots,
            out,
            shapes,
        } => {
            let kind = isoswarm_fmu::ModelKind::parse(&model)?;
            let options = isoswarm_fmu::package::PackageOptions {
                shape_files: shapes,
                ..Default::default()
            };
            let library = isoswarm_fmu::package::build_fmu_with(
                kind,
                isoswarm_fmu::FmiVersion::from_number(fmi)?,
                robots,
                &out,
                &options,
            )?;
            say!(
                "wrote {} ({model}, FMI {fmi}, {robots} robots, shapes {})",
                out.display(),
                library
                    .iter()
                    .enumerate()
                    .map(|(i, n)| format!("{i} {n}"))
                    .collect::<Vec<_>>()
                    .join(", ")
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
        say!("{}", isoswarm_run::density_note(s.robot_count(), k));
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
    let framing = Framing::parse(&args.frame)?;
    isoswarm_figures::check_width(args.width)?;
    let stop =
        interrupt::stop_on_signals().context("cannot register the Ctrl-C/SIGTERM handler")?;
    let server = match &args.live {
        Some(addr) => {
            let speed = isoswarm_trace::live::parse_speed(args.speed.as_deref().unwrap_or("1"))
                .map_err(|e| anyhow::anyhow!("--{e}"))?;
            let end = args.duration.map(|_| s.duration_s());
            let (server, line) =
                isoswarm_run::live::serve(&s, Some(addr), args.live_public, speed, end)?;
            say!("{line}");
            Some(server)
        }
        None => None,
    };
    let until_stopped = server.is_some() && args.duration.is_none();
    let bar = indicatif::ProgressBar::new(if until_stopped {
        0
    } else {
        (s.duration_s() * 10.0).round() as u64
    });
    bar.set_style(
        indicatif::ProgressStyle::with_template(if until_stopped {
            "{msg}"
        } else {
            "{bar:40} {msg}"
        })
        .expect("static template")
        .progress_chars("=> "),
    );
    // A set-up stage that lasts more than a second is named, so a long set-up is not taken
    // for a hang.
    let shown = bar.clone();
    let watch = isoswarm_core::stage::watch(std::time::Duration::from_secs(1), move |stage| {
        shown.suspend(|| eprintln!("set-up: {stage}…"))
    });
    let live = server.as_ref().map(|server| isoswarm_run::live::Live {
        server,
        until_stopped,
    });
    let done = isoswarm_figures::run_with_pictures(
        &s,
        &out,
        &stop.flag,
        |p| {
            if p.steps % 10 == 0 {
                let rtf = p.t / p.wall_s.max(1e-9);
                bar.set_position((p.t * 10.0).round() as u64);
                let viewers = server
                    .as_ref()
                    .map_or(String::new(), |l| format!(", {} viewers", l.clients()));
                bar.set_message(format!(
                    "t = {:.0} s, real-time factor {rtf:.0}{viewers}",
                    p.t
                ));
            }
        },
        live,
        args.width,
        framing,
    );
    if let Some(l) = server {
        l.stop(std::time::Duration::from_secs(2));
    }
    drop(watch);
    bar.finish_and_clear();
    let mut done = done?;
    // The signal is known here only: the summary says which one stopped the run (a failed
    // write, which the run loop names itself, stays as it is).
    let signalled = stop.flag.load(std::sync::atomic::Ordering::Relaxed);
    let generic = done
        .run
        .summary
        .stopped_by
        .as_deref()
        .is_none_or(|why| why == "stop requested");
    if done.run.summary.interrupted && signalled && generic {
        done.run.summary.stopped_by = Some(stop.reason().to_string());
        done.run.summary.write(&out)?;
    }
    // The same lines `python -m isoswarm run` prints, from the same call.
    for line in done.report() {
        say!("{line}");
    }
    if done.run.summary.interrupted {
        return Ok(stop.exit_code());
    }
    Ok(0)
}

/// Draws the ground truth of a trace frame by frame over the function of the moment, as the
/// phase figures are drawn. A first pass over the trace finds the run's end and the frame
/// (every zero contour and every robot position), so that all frames share one view and the
/// last frame shows the end of the run. The duration is the recorded run's, and the arena
/// grows with the recorded robot count as `--robots` grows it.
fn render_gif(
    trace: &std::path::Path,
    out: &std::path::Path,
    every: Option<f64>,
    fps: u16,
    width: u32,
    framing: Framing,
) -> Result<()> {
    use isoswarm_trace::read::{TraceEvent, TraceReader};
    if fps == 0 || fps > 100 || !(240..=4096).contains(&width) {
        bail!("--fps must be between 1 and 100 and --width between 240 and 4096");
    }
    // It writes GIF only: a picture named .png holding a GIF would mislead every viewer.
    if !out
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("gif"))
    {
        bail!(
            "--out {}: render writes an animated GIF; name the file .gif",
            out.display()
        );
    }
    if isoswarm_trace::output::same_file(out, trace) {
        bail!(
            "--out {} is the trace itself: choose another file",
            out.display()
        );
    }
    let reader = TraceReader::open(trace)?;
    let meta = reader.meta().clone();
    // A trace a Python `Recorder` wrote holds no scenario: drawn over its robots' extent.
    let (glyph, arena) = if meta.scenario_text.trim().is_empty() {
        robots_extent(trace)?
    } else {
        let mut scenario = Scenario::from_toml_str(
            &meta.scenario_text,
            &format!("{} (scenario in the trace)", trace.display()),
        )?;
        if meta.robots != scenario.robot_count() {
            scenario
                .apply(&Overrides {
                    robots: Some(meta.robots),
                    ..Overrides::default()
                })
                .map_err(|e| anyhow::anyhow!("{}: {}", trace.display(), e.message))?;
        }
        (isoswarm_figures::robot_glyph(&scenario), scenario.arena)
    };
    // First pass: the run's end, the shapes' contours and the robots' extent.
    let (mut t_end, mut truths) = (None::<f64>, 0usize);
    let mut points: Vec<[f64; 2]> = Vec::new();
    let mut extent: Option<[f64; 4]> = None;
    for event in reader {
        match event {
            Err(_) => break,
            Ok(TraceEvent::Function(f)) => {
                let c = ZeroContour::extract(&f.function, arena, contour_resolution(&arena));
                points.extend(c.pieces.iter().flat_map(|p| p.points.iter().copied()));
            }
            Ok(TraceEvent::Truth(t)) => {
                t_end = Some(t.t);
                truths += 1;
                for i in (0..t.x.len()).filter(|&i| t.active[i]) {
                    let e = extent.get_or_insert([t.x[i], t.y[i], t.x[i], t.y[i]]);
                    *e = [
                        e[0].min(t.x[i]),
                        e[1].min(t.y[i]),
                        e[2].max(t.x[i]),
                        e[3].max(t.y[i]),
                    ];
                }
            }
            Ok(_) => {}
        }
    }
    let Some(t_end) = t_end else {
        bail!(
            "{}: no ground-truth poses: nothing to draw",
            trace.display()
        );
    };
    if let Some(e) = extent {
        points.extend([[e[0], e[1]], [e[2], e[3]]]);
    }
    let view = isoswarm_figures::frame(points, arena, framing);
    let every = every.unwrap_or(t_end / 150.0);
    if !(every.is_finite() && every > 0.0) {
        bail!("--every must be a positive number of seconds");
    }
    // Drawn under a temporary name and renamed once complete: a failure leaves no broken GIF.
    let (partial, file) = isoswarm_trace::output::Partial::create(out)
        .with_context(|| format!("cannot create {}", out.display()))?;
    let mut gif = isoswarm_figures::GifWriter::new(std::io::BufWriter::new(file), fps)?;
    let mut current: Option<(
        isoswarm_core::implicit::ImplicitFunction,
        ZeroContour,
        String,
    )> = None;
    let mut backdrop = None;
    let (mut next, mut seen) = (0.0, 0usize);
    for event in TraceReader::open(trace)? {
        match event {
            Err(e) => {
                // A truncated trace still renders up to its last complete chunk.
                eprintln!("isoswarm: warning: {e}");
                break;
            }
            Ok(TraceEvent::Function(f)) => {
                let contour = ZeroContour::extract(&f.function, arena, contour_resolution(&arena));
                current = Some((f.function.clone(), contour, f.name.clone()));
                backdrop = None;
            }
            Ok(TraceEvent::Truth(t)) => {
                seen += 1;
                // Every `every` seconds, and the run's last pose whenever it falls.
                if t.t + 1e-9 < next && seen < truths {
                    continue;
                }
                let Some((function, contour, name)) = &current else {
                    continue;
                };
                next = t.t + every;
                let poses: Vec<[f64; 3]> = (0..t.x.len())
                    .filter(|&i| t.active[i])
                    .map(|i| [t.x[i], t.y[i], t.theta[i]])
                    .collect();
                let figure = isoswarm_figures::PhaseFigure {
                    function,
                    contour,
                    robots: &poses,
                    glyph,
                    caption: vec![format!(
                        "{name}  ·  t = {:.1} s  ·  {} robots",
                        t.t,
                        poses.len()
                    )],
                    arena,
                    framing: Framing::Fixed(view),
                };
                if backdrop.is_none() {
                    backdrop = Some(figure.backdrop(width)?);
                }
                let bd = backdrop.as_ref().expect("set above");
                gif.push(&figure.to_rgb_on(bd)?)?;
            }
            Ok(_) => {}
        }
    }
    let frames = gif.frames();
    let Some(file) = gif.finish()? else {
        bail!(
            "{}: no ground-truth poses after a function broadcast: nothing to draw",
            trace.display()
        );
    };
    file.into_inner()
        .map_err(|e| e.into_error())
        .and_then(|f| f.sync_all())
        .and_then(|()| partial.commit().map(|_| ()))
        .with_context(|| format!("cannot write {}", out.display()))?;
    say!("wrote {} ({frames} frames)", out.display());
    Ok(())
}

/// The glyph and arena of a trace with no scenario: point-mass discs, and the bounding box of
/// every active robot's ground-truth position (padded by a tenth and a metre).
fn robots_extent(trace: &std::path::Path) -> Result<(isoswarm_figures::RobotGlyph, Bounds)> {
    use isoswarm_trace::read::{TraceEvent, TraceReader};
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for event in TraceReader::open(trace)? {
        match event {
            Ok(TraceEvent::Truth(t)) => {
                for i in (0..t.x.len()).filter(|&i| t.active[i]) {
                    if t.x[i].is_finite() && t.y[i].is_finite() {
                        lo = [lo[0].min(t.x[i]), lo[1].min(t.y[i])];
                        hi = [hi[0].max(t.x[i]), hi[1].max(t.y[i])];
                    }
                }
            }
            Err(_) => break,
            Ok(_) => {}
        }
    }
    if lo[0] > hi[0] {
        bail!(
            "{}: no ground-truth poses: nothing to draw",
            trace.display()
        );
    }
    let pad = 0.1 * (hi[0] - lo[0]).max(hi[1] - lo[1]) + 1.0;
    let view = Bounds {
        min_x: lo[0] - pad,
        min_y: lo[1] - pad,
        max_x: hi[0] + pad,
        max_y: hi[1] + pad,
    };
    let radius = isoswarm_core::pointmass::PointMassParams::default().radius;
    Ok((isoswarm_figures::RobotGlyph::Disc(radius), view))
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
