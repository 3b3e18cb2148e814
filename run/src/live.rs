//! A run watched and steered live: between two controller steps the run loop answers the
//! viewers' requests (applied at the next period, see [`crate::steer`]), tells the viewers
//! the simulated time, and waits as long as the pace asks (wall time × speed, or not at all),
//! or while a viewer has paused it.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{Plant, Runner};
use isoswarm_trace::live::{LiveError, LiveOptions, LiveServer, StatusLevel};

use crate::draw::Drawings;
use crate::steer::{self, Slots};

/// The longest sleep between two looks at the stop flag and the viewers' requests.
const POLL: Duration = Duration::from_millis(10);

/// How a live run is served.
#[derive(Debug)]
pub struct Live<'a> {
    /// The server the run streams to.
    pub server: &'a LiveServer,
    /// Run until the stop flag is set, whatever the scenario's duration.
    pub until_stopped: bool,
}

/// Starts the live server of scenario `s` at `addr` (`None`: the default, Foxglove's
/// port on loopback), refusing a non-loopback address unless `public`, paced at `speed`
/// (`None`: as fast as it goes) and with `end_s` (s) as the viewers' timeline (`None`: until
/// stopped). Returns the server and a line for the user: where to connect, and who can.
pub fn serve(
    s: &Scenario,
    addr: Option<&str>,
    public: bool,
    speed: Option<f64>,
    end_s: Option<f64>,
) -> Result<(LiveServer, String), LiveError> {
    let mut opts = LiveOptions::parse(addr, public, &format!("isoswarm {}", s.name))?;
    opts.end_s = end_s;
    let server = LiveServer::start(&opts, Vec::new(), Vec::new())?;
    server.set_speed(speed);
    let bound = server.addr();
    let page = server
        .page_url()
        .map_or(String::new(), |u| format!("; page to watch and draw: {u}"));
    let line = format!(
        "live: ws://{bound} (in Foxglove: Open connection, Foxglove WebSocket, this URL){page}; {}",
        opts.reach(bound)
    );
    Ok((server, line))
}

/// The pace of a live run: where wall time and simulated time were last put side by side.
#[derive(Debug, Default)]
pub struct Pacer {
    origin: Option<(Instant, f64)>,
    last: Option<(bool, Option<f64>)>,
    waited: Duration,
}

impl Pacer {
    /// A pace that starts at the next step.
    pub fn new() -> Self {
        Self {
            origin: None,
            last: None,
            waited: Duration::ZERO,
        }
    }

    /// Wall time spent between steps so far: pacing, pauses, the viewers' requests (s).
    pub fn waited_s(&self) -> f64 {
        self.waited.as_secs_f64()
    }

    /// After a step: tells the viewers the simulated time, answers every request, then waits
    /// until the pace allows the next step (or `stop` is set).
    pub fn between_steps<P: Plant>(
        &mut self,
        server: &LiveServer,
        r: &mut Runner<P>,
        stop: &AtomicBool,
        drawings: &Drawings,
    ) where
        Runner<P>: Slots,
    {
        let entered = Instant::now();
        self.wait(server, r, stop, drawings);
        self.waited += entered.elapsed();
    }

    fn wait<P: Plant>(
        &mut self,
        server: &LiveServer,
        r: &mut Runner<P>,
        stop: &AtomicBool,
        drawings: &Drawings,
    ) where
        Runner<P>: Slots,
    {
        let t = r.time();
        server.broadcast_time((t * 1e9).round() as u64);
        loop {
            serve_requests(server, r, drawings);
            if stop.load(Ordering::Relaxed) {
                return;
            }
            let pb = server.playback();
            let now = Instant::now();
            if self.last != Some((pb.paused, pb.speed)) {
                // A new speed or a resume starts a new pace from here.
                self.last = Some((pb.paused, pb.speed));
                self.origin = Some((now, t));
            }
            if pb.paused {
                std::thread::sleep(POLL);
                continue;
            }
            let Some(speed) = pb.speed else { return };
            let (w0, t0) = *self.origin.get_or_insert((now, t));
            let due = w0 + Duration::from_secs_f64(((t - t0) / speed).max(0.0));
            if now >= due {
                // Fallen far behind (a slow step at a high speed): do not race to catch up.
                if now - due > Duration::from_secs(1) {
                    self.origin = Some((now, t));
                }
                return;
            }
            std::thread::sleep((due - now).min(POLL));
        }
    }
}

/// Applies every waiting request to the run and answers it (drawings fitted and kept as
/// `drawings` say); the viewers then see the new parameter values and a status line.
pub fn serve_requests<P: Plant>(server: &LiveServer, r: &mut Runner<P>, drawings: &Drawings)
where
    Runner<P>: Slots,
{
    while let Some(req) = server.next_request() {
        match steer::apply_with(r, &req.steer, drawings) {
            Ok(done) => {
                // Before the answer, so that a parameter request is answered with the new values.
                server.set_parameters(steer::tunable_parameters(r));
                server.set_shapes(steer::shape_names(&r.controller));
                server.status(StatusLevel::Info, &done);
                req.succeed(&done);
            }
            // Told to the viewer that asked (a failed call, an error status), not to all.
            Err(why) => req.fail(&why),
        }
    }
}
