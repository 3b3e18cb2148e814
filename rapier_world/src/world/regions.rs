//! A world cut in two regions, each its own rapier world stepped on its own core: where the
//! cut goes, which region owns each body, and the ghosts that carry contacts across the cut.

use rapier2d::prelude::RigidBodyHandle;
use serde::{Deserialize, Serialize};

use super::PhysicsWorld;
use super::arena::new_region;

/// Where a split world is cut in two regions (see [`PhysicsWorld::set_split_min_robots`]).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub(super) struct Cut {
    /// 0: the cut is the line x = `at`; 1: y = `at`.
    pub(super) axis: u8,
    /// The coordinate of the cut (m): the median robot's when the world split.
    pub(super) at: f64,
    /// How far past the cut a body goes before the other region takes it over (m): a body
    /// on the line does not change hands every step.
    pub(super) hysteresis: f64,
    /// How far from the cut a body gets a ghost in the other region (m); the ghost is dropped
    /// [`GHOST_KEEP`] beyond.
    pub(super) band: f64,
}

impl Cut {
    /// A point's coordinate across the cut.
    pub(super) fn side(&self, x: f64, y: f64) -> f64 {
        if self.axis == 0 { x } else { y }
    }
}

/// How far past its band a ghost is kept before it is dropped (m).
const GHOST_KEEP: f64 = 0.25;

/// Default of [`PhysicsWorld::set_split_min_robots`]: below it rapier's step is too short to
/// pay for the fork-joins of two regions (`examples/coupled_step.rs` compares split and whole).
pub const SPLIT_MIN_ROBOTS: usize = 768;

pub(super) fn default_split_min_robots() -> usize {
    SPLIT_MIN_ROBOTS
}

impl PhysicsWorld {
    /// Fewest robots for which the world, at its next step, splits into two regions (default
    /// [`SPLIT_MIN_ROBOTS`]; `usize::MAX` never splits). A world splits once and stays split.
    ///
    /// Each region is a rapier world of its own, stepped on its own core: rapier steps serially
    /// (its `parallel` feature gains nothing here, see the README), and its step is most of a large
    /// world's. The cut is a line across the swarm's longer extent through its median robot, so the
    /// halves hold about as many robots; it moves back to the median when one region comes to own
    /// more than 3/5 of them (and 16 more than the other). Each region owns the bodies on its side
    /// (a body changes owner once it is 0.1 m past the cut) and holds dynamic ghosts of the other
    /// side's bodies within a band of the cut (about 1.5 m for an ER1): far enough for any owned
    /// body's contact partners, and theirs, to be there. A ghost takes its owner's state before
    /// each rapier step, so a contact across the cut is solved in both regions from the same state,
    /// each region keeping the result for its own body.
    ///
    /// The split depends on the robots only, never on the threads: a split world steps to the
    /// same bits on any pool, serial or parallel. It is not the same trajectory as one region
    /// (rapier's solver visits bodies in another order, and a ghost's contacts beyond the band
    /// are not modelled), which is why small worlds, and every shipped scenario, stay whole.
    pub fn set_split_min_robots(&mut self, robots: usize) {
        self.split_min_robots = robots;
    }

    /// Where the world is cut: the axis (0 = x, 1 = y) and the coordinate; `None` while it is
    /// one region.
    pub fn cut(&self) -> Option<(usize, f64)> {
        self.cut.map(|c| (c.axis as usize, c.at))
    }

    /// How many ghosts the regions hold (0 while the world is one region).
    pub fn ghost_count(&self) -> usize {
        self.ghosts.iter().filter(|g| g.is_some()).count()
    }

    /// Inserts into region `dst` a copy of slot `i`'s body as it is now; its handle.
    fn insert_copy(&mut self, i: usize, dst: usize) -> RigidBodyHandle {
        let h = self.bodies[i].expect("a body to copy");
        let b = &self.regions[self.region[i] as usize].bodies[h];
        let (pose, lv, w) = (*b.position(), b.linvel(), b.angvel());
        let (body, collider) = self.robot_body(i, pose, lv, w);
        self.regions[dst].insert(body, collider).0
    }

    /// Where to cut the world now: across the simulated robots' longer extent, through their
    /// median; `None` with fewer than two.
    fn choose_cut(&self) -> Option<Cut> {
        // Simulated robots' axle centres (quarantined ones stay, disabled, where they are).
        let live: Vec<[f64; 2]> = (0..self.bodies.len())
            .filter(|&i| self.bodies[i].is_some() && !self.is_quarantined[i])
            .map(|i| [self.truth.x[i], self.truth.y[i]])
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .collect();
        if live.len() < 2 {
            return None;
        }
        let extent = |k: usize| {
            let (lo, hi) = live
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[k]), hi.max(p[k]))
                });
            hi - lo
        };
        let axis = if extent(0) >= extent(1) { 0 } else { 1 };
        let mut along: Vec<f64> = live.iter().map(|p| p[axis]).collect();
        // The median; for an even count, halfway between the middle two, so that two robots
        // (or two equal halves) end on either side.
        let (mid, even) = (along.len() / 2, along.len().is_multiple_of(2));
        let (below, &mut upper, _) = along.select_nth_unstable_by(mid, f64::total_cmp);
        let at = if even {
            let lower = below.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            0.5 * (lower + upper)
        } else {
            upper
        };
        // Farthest point of the footprint from the axle centre: how far a body reaches.
        let r = &self.config.robot;
        let reach =
            (r.footprint_center_x.abs() + 0.5 * r.footprint_length).hypot(0.5 * r.footprint_width);
        let hysteresis = 0.1;
        Some(Cut {
            axis: axis as u8,
            at,
            hysteresis,
            // An owned body reaches `hysteresis + reach` past the cut; a body touching it has
            // its axle centre up to `reach` beyond that, and that body's own partners another
            // `2 reach`; plus a margin for rapier's contact prediction distance.
            band: hysteresis + 4.0 * reach + 0.1,
        })
    }

    /// Splits a whole world in two regions if it has grown to [`Self::set_split_min_robots`].
    pub(super) fn split_if_due(&mut self) {
        // Slots first: a cheap bound on the robots, which need a pass to count.
        if self.cut.is_some()
            || self.bodies.len() < self.split_min_robots
            || self.robot_count() < self.split_min_robots
        {
            return;
        }
        let Some(cut) = self.choose_cut() else {
            return;
        };
        let at = cut.at;
        self.cut = Some(cut);
        // Both regions are built afresh, their bodies inserted in slot order: a rapier world
        // that held every body and lost half of them keeps the whole world's broad-phase tree
        // and arenas, and steps slower than one built with its half alone.
        let whole = std::mem::take(&mut self.regions);
        for _ in 0..2 {
            let mut r = new_region(&self.config);
            r.integration_parameters = whole[0].integration_parameters;
            self.regions.push(r);
        }
        for i in 0..self.bodies.len() {
            let Some(h) = self.bodies[i] else { continue };
            let b = &whole[0].bodies[h];
            let (pose, lv, w) = (*b.position(), b.linvel(), b.angvel());
            let dst = usize::from(
                !self.is_quarantined[i] && cut.side(self.truth.x[i], self.truth.y[i]) > at,
            );
            let (mut body, collider) = self.robot_body(i, pose, lv, w);
            // A quarantined robot's body stays disabled, in region 0.
            body.set_enabled(!self.is_quarantined[i]);
            self.bodies[i] = Some(self.regions[dst].insert(body, collider).0);
            self.region[i] = dst as u8;
        }
        for i in 0..self.bodies.len() {
            self.place(i);
        }
    }

    /// Simulated robots (not quarantined) owned by each region; `[n, 0]` in one region.
    pub fn robots_per_region(&self) -> [usize; 2] {
        let mut owned = [0; 2];
        for i in 0..self.bodies.len() {
            if self.bodies[i].is_some() && !self.is_quarantined[i] {
                owned[self.region[i] as usize] += 1;
            }
        }
        owned
    }

    /// Moves the cut to the swarm's median again once one region owns more than 3/5 of the
    /// robots, and 16 more than the other (the swarm gathered on one side, or robots left one
    /// side): the two cores stay evenly loaded. `owned` is [`Self::robots_per_region`]. Bodies
    /// on the wrong side of the new cut change hands like any crossing body, through a ghost.
    fn rebalance(&mut self, owned: [usize; 2]) {
        let total = owned[0] + owned[1];
        let (more, fewer) = (owned[0].max(owned[1]), owned[0].min(owned[1]));
        // Not for a handful: a few robots more on one side cost nothing worth a new cut.
        if more * 5 <= total * 3 || more - fewer < 16 {
            return;
        }
        if let Some(cut) = self.choose_cut() {
            self.cut = Some(cut);
            for i in 0..self.bodies.len() {
                self.place(i);
            }
        }
    }

    /// Slot `i` in a split world after its body moved: hands it to the other region once it is
    /// past the hysteresis, and makes or drops its ghost as it enters or leaves the band.
    pub(super) fn place(&mut self, i: usize) {
        let Some(cut) = self.cut else { return };
        let Some(h) = self.bodies[i] else { return };
        let r = self.region[i] as usize;
        // Ground truth: the body's axle centre after the step, read from a compact array (the
        // body itself is read only when it changes hands).
        let c = cut.side(self.truth.x[i], self.truth.y[i]);
        if self.is_quarantined[i] || !c.is_finite() {
            if let Some(g) = self.ghosts[i].take() {
                self.regions[1 - r].remove_body(g);
            }
            return;
        }
        let want = match r {
            0 if c > cut.at + cut.hysteresis => 1,
            1 if c < cut.at - cut.hysteresis => 0,
            _ => r,
        };
        if want != r {
            // The ghost becomes the body, with the owner's state (the ghost's own step result
            // is discarded like every ghost's), and the old body becomes the ghost.
            let g = match self.ghosts[i] {
                Some(g) => g,
                None => self.insert_copy(i, want),
            };
            let b = &self.regions[r].bodies[h];
            let (pos, lv, w) = (*b.position(), b.linvel(), b.angvel());
            let nb = &mut self.regions[want].bodies[g];
            nb.set_position(pos, true);
            nb.set_linvel(lv, true);
            nb.set_angvel(w, true);
            self.bodies[i] = Some(g);
            self.ghosts[i] = Some(h);
            self.region[i] = want as u8;
        }
        let owner = want;
        // A ghost is made inside the band and dropped a little beyond it, so a body moving
        // along the band's edge does not cost a rapier insert and removal every few steps.
        let off = (c - cut.at).abs();
        match (off < cut.band, off < cut.band + GHOST_KEEP, self.ghosts[i]) {
            (true, _, None) => self.ghosts[i] = Some(self.insert_copy(i, 1 - owner)),
            (_, false, Some(g)) => {
                self.regions[1 - owner].remove_body(g);
                self.ghosts[i] = None;
            }
            _ => {}
        }
    }

    /// After a step of a split world: bodies that crossed change hands, ghosts follow the
    /// band, and the cut moves back to the median if the regions grew uneven.
    pub(super) fn follow_cut(&mut self) {
        let Some(cut) = self.cut else { return };
        // Most robots are far from the cut and stay put: a branch-light scan over compact
        // arrays picks the few that `place` must look at.
        let lo = cut.at - cut.hysteresis;
        let hi = cut.at + cut.hysteresis;
        // Robots each region owns after the scan, counted on the way (see `rebalance`).
        let mut owned = [0; 2];
        for i in 0..self.bodies.len() {
            let c = cut.side(self.truth.x[i], self.truth.y[i]);
            let off = (c - cut.at).abs();
            let crossed = if self.region[i] == 0 { c > hi } else { c < lo };
            let ghost_ok = if self.ghosts[i].is_some() {
                off < cut.band + GHOST_KEEP
            } else {
                off >= cut.band
            };
            // NaN fails every comparison: `ghost_ok` false, so `place` sees it.
            if self.bodies[i].is_some() && (crossed || !ghost_ok || self.is_quarantined[i]) {
                self.place(i);
            }
            owned[self.region[i] as usize] +=
                usize::from(self.bodies[i].is_some() && !self.is_quarantined[i]);
        }
        debug_assert_eq!(owned, self.robots_per_region());
        self.rebalance(owned);
    }

    /// Gives every ghost its owner's state, just before the regions step. A ghost whose owner
    /// went non-finite is dropped instead (the owner is quarantined by this step).
    pub(super) fn sync_ghosts(&mut self) {
        let (a, b) = self.regions.split_at_mut(1);
        let (a, b) = (&mut a[0], &mut b[0]);
        for i in 0..self.ghosts.len() {
            let (Some(g), Some(h)) = (self.ghosts[i], self.bodies[i]) else {
                continue;
            };
            let (from, to) = if self.region[i] == 0 {
                (&a.bodies, &mut b.bodies)
            } else {
                (&b.bodies, &mut a.bodies)
            };
            let o = &from[h];
            let (pos, lv, w) = (*o.position(), o.linvel(), o.angvel());
            let finite = pos.translation.is_finite()
                && pos.rotation.re.is_finite()
                && pos.rotation.im.is_finite()
                && lv.is_finite()
                && w.is_finite();
            if finite {
                let gb = &mut to[g];
                gb.set_position(pos, true);
                gb.set_linvel(lv, true);
                gb.set_angvel(w, true);
            } else {
                let dst = if self.region[i] == 0 {
                    &mut *b
                } else {
                    &mut *a
                };
                dst.remove_body(g);
                self.ghosts[i] = None;
            }
        }
    }
}
