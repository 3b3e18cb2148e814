//! Where a world's physics steps spend their wall time: rapier's own step against the passes
//! around it, so a run can tell its share of the physics from rapier's.

use std::time::{Duration, Instant};

/// Wall time of [`PhysicsWorld::step`](super::PhysicsWorld::step) since the world was built (or
/// restored), split by what the step was doing. The parts add up to `total_s` but for the checks
/// between them.
///
/// A split world steps its two regions side by side: there each pass is timed on both region
/// threads, the slower thread's figures are the ones counted, and the rest of the join (the
/// wait for the other thread, the fork and join themselves) is counted in `regions_s`.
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
    /// changing hands, moving the cut, and the joins of the two region threads.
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

/// The parts of one region thread's pass (rapier, robots, writes), timed on that thread.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct RegionSpans([Duration; 3]);

impl RegionSpans {
    /// Times `f` as `part` (rapier, robots or writes) of this thread's pass.
    pub(super) fn time<R>(&mut self, part: Part, f: impl FnOnce() -> R) -> R {
        let t0 = Instant::now();
        let r = f();
        let k = match part {
            Part::Rapier => 0,
            Part::Robots => 1,
            Part::Writes | Part::Regions => 2,
        };
        self.0[k] += t0.elapsed();
        r
    }

    fn sum(&self) -> Duration {
        self.0.iter().sum()
    }

    /// Counts a join of two region threads that took `wall`: the slower thread's parts, and
    /// the remainder as the regions' own cost.
    pub(super) fn count_join(spans: [RegionSpans; 2], wall: Duration, into: &mut PhysicsTimings) {
        let slow = if spans[0].sum() >= spans[1].sum() {
            spans[0]
        } else {
            spans[1]
        };
        into.add(Part::Rapier, slow.0[0]);
        into.add(Part::Robots, slow.0[1]);
        into.add(Part::Writes, slow.0[2]);
        into.add(Part::Regions, wall.saturating_sub(slow.sum()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_join_counts_the_slower_thread_and_the_rest_as_the_regions_cost() {
        let ms = Duration::from_millis;
        let a = RegionSpans([ms(5), ms(2), ms(1)]);
        let b = RegionSpans([ms(6), ms(1), ms(0)]);
        let mut t = PhysicsTimings::default();
        RegionSpans::count_join([a, b], ms(10), &mut t);
        // a's 8 ms is the slower thread (b's is 7 ms); 2 ms of the join are neither's.
        assert_eq!(t.rapier_s, 0.005);
        assert_eq!(t.robots_s, 0.002);
        assert_eq!(t.writes_s, 0.001);
        assert!((t.regions_s - 0.002).abs() < 1e-12);
        // A join shorter than its slower thread (clock granularity) counts no negative time.
        let mut t = PhysicsTimings::default();
        RegionSpans::count_join([a, b], ms(7), &mut t);
        assert_eq!(t.regions_s, 0.0);
    }
}
