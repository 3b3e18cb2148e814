//! A scenario run into a folder: the recorded trace, each phase's final state, the summary.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use isoswarm_core::contour::ZeroContour;
use isoswarm_core::implicit::ImplicitFunction;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{Plant, Runner};
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RecordingSummary};
use isoswarm_world::Er1Params;

use crate::draw::Drawings;
use crate::live::{Live, Pacer};
use crate::steer::{self, Slots};
use crate::summary::{RunSummary, WallTime};
use crate::{Coupled, RunError, robot_glyph};

/// Where a run is, reported after every controller step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Simulated time (s).
    pub t: f64,
    /// Controller steps taken.
    pub steps: u64,
    /// Wall time since the run loop started (s).
    pub wall_s: f64,
}

/// The state a phase ended in, for drawing it.
#[derive(Debug, Clone)]
pub struct PhaseEnd {
    /// Index into the summary's phases.
    pub phase: usize,
    /// Shape name.
    pub name: String,
    /// The phase's function, transformed as broadcast.
    pub function: ImplicitFunction,
    /// The active robots' true poses (x, y, θ).
    pub poses: Vec<[f64; 3]>,
    /// The run loop's zero contour of the function over the arena, when it extracted one.
    pub contour: Option<ZeroContour>,
}

/// What [`run_in_folder`] did.
#[derive(Debug)]
pub struct FolderRun {
    /// The summary (not yet written: [`RunSummary::write`]).
    pub summary: RunSummary,
    /// The state each phase ended in, in order.
    pub phase_ends: Vec<PhaseEnd>,
    /// The trace written.
    pub trace: RecordingSummary,
    /// The trace's path.
    pub trace_path: PathBuf,
}

/// Runs scenario `s` to its end, or until `stop` is set, recording `out/trace.mcap`.
/// `progress` is called after every controller step. The trace is finished whatever happens,
/// so a failed or stopped run still leaves a valid file of what it did.
pub fn run_in_folder(
    s: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    progress: impl FnMut(&Progress),
) -> Result<FolderRun, RunError> {
    run_in_folder_live(s, out, stop, progress, None)
}

/// [`run_in_folder`], also streamed to `live`'s viewers and steered by them: paced to wall
/// time at the speed they set, paused while they pause it, their requests applied at the next
/// controller period and recorded, so the trace replays bit for bit.
pub fn run_in_folder_live(
    s: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    progress: impl FnMut(&Progress),
    live: Option<Live<'_>>,
) -> Result<FolderRun, RunError> {
    let wall = Instant::now();
    std::fs::create_dir_all(out).map_err(|source| RunError::Io {
        path: out.to_path_buf(),
        source,
    })?;
    // A previous run's summary beside this run's trace would claim a finished run.
    let old = out.join("summary.json");
    match std::fs::remove_file(&old) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            return Err(RunError::Io {
                path: old,
                source: e,
            });
        }
        _ => {}
    }
    let robot = Er1Params::default();
    let (coupled, _shapes) = Coupled::with_robot(s, robot.clone())?;
    let glyph = robot_glyph(s, &robot);
    match coupled {
        Coupled::PointMass(r) => go(*r, s, out, stop, progress, glyph, wall, live),
        Coupled::Er1(r) => go(*r, s, out, stop, progress, glyph, wall, live),
    }
}

#[allow(clippy::too_many_arguments)]
fn go<P: Plant>(
    mut runner: Runner<P>,
    s: &Scenario,
    out: &Path,
    stop: &AtomicBool,
    mut progress: impl FnMut(&Progress),
    glyph: record::RobotGlyph,
    wall: Instant,
    live: Option<Live<'_>>,
) -> Result<FolderRun, RunError>
where
    Runner<P>: Slots,
{
    let until = match &live {
        Some(l) if l.until_stopped => f64::INFINITY,
        _ => s.duration_s(),
    };
    let dt = runner.settings.control_dt;
    let trace_path = out.join("trace.mcap");
    isoswarm_core::stage::enter(|| "starting the trace".into());
    let meta = RecordingMeta::from_scenario(s, &runner.controller, glyph);
    let mut rec = Recorder::create(
        &trace_path,
        &meta,
        RecordOptions::from_scenario(s),
        &runner.controller,
    )?;
    let mut phase_ends = Vec::new();
    let mut pacer = Pacer::new();
    let drawings = Drawings::new(Some(out), s.arena, runner.robot_diameter(), &s.name);
    if let Some(l) = &live {
        rec.stream_to(l.server);
        l.server.set_parameters(steer::tunable_parameters(&runner));
        l.server.set_shapes(steer::shape_names(&runner.controller));
    }
    isoswarm_core::stage::done();
    let started = Instant::now();
    let setup_s = (started - wall).as_secs_f64();
    let run =
        record::run_recorded_until_a_write_fails(&mut runner, &mut rec, until, stop, |r, _| {
            progress(&Progress {
                t: r.time(),
                steps: r.steps(),
                wall_s: started.elapsed().as_secs_f64(),
            });
            if let Some(l) = &live {
                pacer.between_steps(l.server, r, stop, &drawings);
            }
            // A steered switch ends the phase now: its end is read after the viewers' requests.
            if let Some(p) = r.phase()
                && (r.time() - r.phases[p].end.min(until)).abs() < 0.5 * dt
            {
                let t = r.plant.truth();
                let ph = &r.phases[p];
                phase_ends.push(PhaseEnd {
                    phase: p,
                    name: ph.name.clone(),
                    function: r.controller.library()[ph.index as usize]
                        .function
                        .transformed(&ph.transform),
                    poses: (0..t.x.len())
                        .filter(|&i| t.active[i])
                        .map(|i| [t.x[i], t.y[i], t.theta[i]])
                        .collect(),
                    contour: r
                        .contour()
                        .filter(|_| r.settings.metric_bounds == Some(s.arena))
                        .cloned(),
                });
            }
        });
    let loop_s = started.elapsed().as_secs_f64();
    for (name, text) in drawings.kept() {
        rec.attach_shape(&name, &text);
    }
    let trace = rec.finish();
    let (outcome, phases, write_failed) = run?;
    let steps = *runner.timings();
    let wall_s = wall.elapsed().as_secs_f64();
    let mut summary = RunSummary {
        scenario: s.name.clone(),
        robots: s.robot_count(),
        model: s.robots.model,
        seed: s.seed,
        sim_seconds: outcome.t_end,
        interrupted: outcome.interrupted,
        stopped_by: outcome.interrupted.then(|| "stop requested".to_string()),
        wall_seconds: wall_s,
        real_time_factor: outcome.t_end / wall_s.max(1e-9),
        time: WallTime {
            setup_s,
            steps,
            logging_s: (loop_s - steps.total_s() - pacer.waited_s()).max(0.0),
            pacing_s: pacer.waited_s(),
            pictures_s: 0.0,
        },
        phases,
    };
    let failed = match (write_failed, trace) {
        (None, Ok(trace)) => {
            return Ok(FolderRun {
                summary,
                phase_ends,
                trace,
                trace_path,
            });
        }
        (Some(e), _) | (None, Err(e)) => RunError::Record(e),
    };
    // A write that failed stopped the run. Where the disk leaves room (a file-size cap on the
    // trace, space freed since), the summary says how far the run got and why it stopped;
    // the error is the run's either way.
    summary.interrupted = true;
    summary.stopped_by = Some(with_causes(&failed));
    let _ = summary.write(out);
    Err(failed)
}

/// `e` and its causes on one line, each once (as the command line prints an error).
fn with_causes(e: &(dyn std::error::Error + 'static)) -> String {
    let mut msg = isoswarm_trace::read::one_line(&e);
    let mut cause = e.source();
    while let Some(c) = cause {
        let line = isoswarm_trace::read::one_line(&c);
        if !msg.contains(&line) {
            msg.push_str(": ");
            msg.push_str(&line);
        }
        cause = c.source();
    }
    msg
}
