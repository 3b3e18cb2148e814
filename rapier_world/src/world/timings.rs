//! Where a world's physics steps spend their wall time: rapier's own step against the passes
//! around it, so a run can tell its share of the physics from rapier's.

use std::time::Duration;

/// Wall time of [`PhysicsWorld::step`](super::PhysicsWorld::step) since the world was built (or
/// restored), split by what the step was doing. The parts add up to `total_s` but for the checks
/// between them.
///
/// A split world steps its two regions' rapier worlds side by side: `rapier_s` is the wall time
/// of that join.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhysicsTimings {
    /// Steps taken.
    pub steps: u64,
    /// Rapier's step (broad and narrow phase, solver, integration), including the work rapier
    /// does for the bodies the world wrote into (moved colliders, contact wake-ups).
    pub rapier_s: f64,
    /// The per-robot passes of the wheel model: each robot's floor impulses before rapier's
    /// solve, its tyres' reaction to contacts after it, ground truth and odometry.
    pub robots_s: f64,
    /// Writing into rapier's bodies: velocities before the solve, the tyres' moves after it,
    /// the encoder noise draws and quarantines.
    pub writes_s: f64,
    /// A split world's own work: splitting, the ghosts' sync before each rapier step, bodies
    /// changing hands and moving the cut.
    pub regions_s: f64,
    /// The whole step.
    pub total_s: f64,
}

impl PhysicsTimings {
    /// Everything but rapier's step: the world's share of its physics (s).
    pub fn ours_s(&self) -> f64 {
        self.total_s - self.rapier_s
    }
}

/// Which part of a step a span of wall time belongs to.
#[derive(Debug, Clone, Copy)]
pub(super) enum Part {
    Rapier,
    Robots,
    Writes,
    Regions,
}

impl PhysicsTimings {
    pub(super) fn add(&mut self, part: Part, d: Duration) {
        let s = d.as_secs_f64();
        match part {
            Part::Rapier => self.rapier_s += s,
            Part::Robots => self.robots_s += s,
            Part::Writes => self.writes_s += s,
            Part::Regions => self.regions_s += s,
        }
    }
}
