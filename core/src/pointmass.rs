//! A point-mass plant (eq. 1–2) with a simple contact model for the paper's collision force
//! `F_c`, an exact local sensor, and seeded initial distributions, so the core alone reproduces
//! the paper's simulations.
//!
//! Integration is semi-implicit (symplectic) Euler: `v += (u + F_c)·dt`, then `q += v·dt`.
//! Contacts are a spring–damper on overlap, `F_c = (k_c·p − c_c·(v_rel·n))⁺ n` for overlap
//! `p = 2r − d`: repulsive only and dissipative, which is what the paper's Lyapunov argument
//! asks of it ("the addition of collision forces only adds a dissipative term").

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

pub use crate::contour::Bounds;
use crate::disjoint::DisjointSlice;
use crate::error::ComponentError;
use crate::frame::SensorFrame;
use crate::grid::UniformGrid;
use crate::sensing::{Alongside, NearestNeighbours, Neighbours, Swarm, Walk};

/// Most neighbours the point-mass sensor reports per robot: its walk is parallel, with its
/// scratch on the stack.
pub const MAX_NEIGHBOURS: usize = crate::sensing::MAX_PARALLEL_NEIGHBOURS;

/// Parameters of the point-mass plant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PointMassParams {
    /// Robot radius (m) for contacts.
    pub radius: f64,
    /// Contact stiffness `k_c` (1/s²: force per unit mass per metre of overlap).
    pub contact_stiffness: f64,
    /// Contact damping `c_c` (1/s).
    pub contact_damping: f64,
    /// Whether robots collide at all.
    pub collisions: bool,
    /// Arena walls; robots are held inside (velocity into a wall is removed).
    pub arena: Option<Bounds>,
}

impl Default for PointMassParams {
    fn default() -> Self {
        Self {
            radius: 0.2,
            contact_stiffness: 100.0,
            contact_damping: 10.0,
            collisions: true,
            arena: None,
        }
    }
}

/// Initial distributions of robots.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum InitialDistribution {
    /// Uniform over a rectangle, rejecting points closer than `min_separation` (m) to one
    /// already placed (the paper's "roughly uniform" start).
    Uniform {
        /// Where.
        region: Bounds,
        /// Minimum distance between robots (m).
        #[serde(default)]
        min_separation: f64,
    },
    /// A regular grid, row by row, `spacing` apart, centred at (`x`, `y`).
    Grid {
        /// Centre x (m).
        x: f64,
        /// Centre y (m).
        y: f64,
        /// Spacing (m).
        spacing: f64,
    },
    /// Uniform in a disc.
    Disc {
        /// Centre x (m).
        x: f64,
        /// Centre y (m).
        y: f64,
        /// Radius (m).
        radius: f64,
    },
    /// Explicit poses `[x, y, theta]`.
    Poses {
        /// The poses.
        poses: Vec<[f64; 3]>,
    },
}

impl InitialDistribution {
    /// Refuses lengths and positions that place no robot sensibly (NaN, negative, infinite);
    /// the message names the field as a scenario file spells it.
    pub fn validate(&self) -> Result<(), String> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        match self {
            Self::Uniform {
                region,
                min_separation,
            } => {
                if !region.is_valid() {
                    return Err(format!("region {region:?} is empty or not finite"));
                }
                if !(min_separation.is_finite() && *min_separation >= 0.0) {
                    return Err(format!(
                        "min_separation = {min_separation} m must be finite and ≥ 0"
                    ));
                }
            }
            Self::Grid { x, y, spacing } => {
                if !(finite(&[*x, *y, *spacing]) && *spacing > 0.0) {
                    return Err(format!(
                        "grid centre ({x}, {y}) must be finite and spacing = {spacing} m finite \
                         and > 0"
                    ));
                }
            }
            Self::Disc { x, y, radius } => {
                if !(finite(&[*x, *y, *radius]) && *radius > 0.0) {
                    return Err(format!(
                        "disc centre ({x}, {y}) must be finite and radius = {radius} m finite \
                         and > 0"
                    ));
                }
            }
            Self::Poses { poses } => {
                if let Some(i) = poses.iter().position(|p| !finite(p)) {
                    return Err(format!("pose {i} {:?} is not finite", poses[i]));
                }
                // Two robots in one place stay stacked (no direction separates them) and make
                // spacing metrics meaningless: refused, named by both indices.
                let mut seen = std::collections::HashMap::with_capacity(poses.len());
                for (i, p) in poses.iter().enumerate() {
                    let key = ((p[0] * 1e6).round() as i64, (p[1] * 1e6).round() as i64);
                    if let Some(j) = seen.insert(key, i) {
                        return Err(format!(
                            "poses {j} and {i} are both at ({}, {}): robots must start apart",
                            p[0], p[1]
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// Draws `n` poses (x, y, θ) with a seeded RNG; headings uniform in (−π, π].
    pub fn sample(&self, n: usize, seed: u64) -> Result<Vec<[f64; 3]>, ComponentError> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let bad = |m: String| ComponentError::InvalidParameter {
            field: "initial",
            message: m,
        };
        self.validate().map_err(bad)?;
        crate::stage::enter(|| format!("placing {n} robots"));
        let mut out = Vec::with_capacity(n);
        match self {
            Self::Uniform {
                region,
                min_separation,
            } => {
                // Rejection sampling against a bucket grid of the region (set-up code, so the
                // per-cell vectors are fine).
                let sep = *min_separation;
                let cell = sep
                    .max((region.max_x - region.min_x).max(region.max_y - region.min_y) / 2048.0);
                let nx = ((region.max_x - region.min_x) / cell) as usize + 1;
                let ny = ((region.max_y - region.min_y) / cell) as usize + 1;
                let mut buckets: Vec<Vec<u32>> = vec![Vec::new(); nx * ny];
                let (mut xs, mut ys) = (Vec::with_capacity(n), Vec::with_capacity(n));
                let mut tries = 0usize;
                while xs.len() < n {
                    tries += 1;
                    if tries > 200 * n + 1000 {
                        return Err(bad(format!(
                            "cannot place {n} robots {sep} m apart in {region:?}"
                        )));
                    }
                    let x = rng.random_range(region.min_x..region.max_x);
                    let y = rng.random_range(region.min_y..region.max_y);
                    let cx = (((x - region.min_x) / cell) as usize).min(nx - 1);
                    let cy = (((y - region.min_y) / cell) as usize).min(ny - 1);
                    let mut close = false;
                    if sep > 0.0 {
                        'scan: for gy in cy.saturating_sub(1)..=(cy + 1).min(ny - 1) {
                            for gx in cx.saturating_sub(1)..=(cx + 1).min(nx - 1) {
                                for &j in &buckets[gy * nx + gx] {
                                    let (a, b): (f64, f64) = (xs[j as usize], ys[j as usize]);
                                    if (a - x).powi(2) + (b - y).powi(2) < sep * sep {
                                        close = true;
                                        break 'scan;
                                    }
                                }
                            }
                        }
                    }
                    if close {
                        continue;
                    }
                    buckets[cy * nx + cx].push(xs.len() as u32);
                    xs.push(x);
                    ys.push(y);
                }
                for (x, y) in xs.into_iter().zip(ys) {
                    out.push([
                        x,
                        y,
                        rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                    ]);
                }
            }
            Self::Grid { x, y, spacing } => {
                let cols = (n as f64).sqrt().ceil().max(1.0) as usize;
                let rows = n.div_ceil(cols);
                for i in 0..n {
                    let (c, r) = ((i % cols) as f64, (i / cols) as f64);
                    out.push([
                        x + (c - (cols - 1) as f64 / 2.0) * spacing,
                        y + (r - (rows - 1) as f64 / 2.0) * spacing,
                        rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                    ]);
                }
            }
            Self::Disc { x, y, radius } => {
                for _ in 0..n {
                    let r = radius * rng.random::<f64>().sqrt();
                    let a = rng.random_range(0.0..std::f64::consts::TAU);
                    out.push([
                        x + r * a.cos(),
                        y + r * a.sin(),
                        rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
                    ]);
                }
            }
            Self::Poses { poses } => {
                if poses.len() < n {
                    return Err(bad(format!("{} poses given for {n} robots", poses.len())));
                }
                out.extend_from_slice(&poses[..n]);
            }
        }
        Ok(out)
    }
}

/// The point-mass world: structure-of-arrays state plus reusable buffers.
#[derive(Debug, Clone)]
pub struct PointMassWorld {
    /// Parameters.
    pub params: PointMassParams,
    /// Positions x (m).
    pub x: Vec<f64>,
    /// Positions y (m).
    pub y: Vec<f64>,
    /// Velocities x (m/s).
    pub vx: Vec<f64>,
    /// Velocities y (m/s).
    pub vy: Vec<f64>,
    /// Which slots hold robots.
    pub active: Vec<bool>,
    zeros: Vec<f64>,
    grid: UniformGrid,
    nearest: NearestNeighbours,
    /// Contact forces; valid for the state in `contacts_for` when `contacts_valid`.
    fx: Vec<f64>,
    fy: Vec<f64>,
    /// The state the contact forces in `fx`, `fy` were computed for by [`Self::sense`]:
    /// [`Self::step`] reuses them only if the state is still bit for bit that one (the fields
    /// are public, so a caller may have moved robots in between).
    contacts_for: StateCopy,
    contacts_valid: bool,
}

/// A copy of the state that contact forces depend on.
#[derive(Debug, Clone, Default)]
struct StateCopy {
    x: Vec<f64>,
    y: Vec<f64>,
    vx: Vec<f64>,
    vy: Vec<f64>,
    active: Vec<bool>,
}

impl StateCopy {
    fn copy_from(&mut self, w: &PointMassWorld) {
        for (dst, src) in [
            (&mut self.x, &w.x),
            (&mut self.y, &w.y),
            (&mut self.vx, &w.vx),
            (&mut self.vy, &w.vy),
        ] {
            dst.clear();
            dst.extend_from_slice(src);
        }
        self.active.clear();
        self.active.extend_from_slice(&w.active);
    }

    fn matches(&self, w: &PointMassWorld) -> bool {
        let same = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(p, q)| p.to_bits() == q.to_bits())
        };
        same(&self.x, &w.x)
            && same(&self.y, &w.y)
            && same(&self.vx, &w.vx)
            && same(&self.vy, &w.vy)
            && self.active == w.active
    }
}

/// The contact force on robot i from robot j at offset (dx, dy) = q_j − q_i, d² = |dx, dy|²
/// (< reach², > 0): a spring-damper along the line of centres that only pushes.
#[inline(always)]
fn contact_force(
    p: &PointMassParams,
    reach: f64,
    (vx, vy): (f64, f64),
    (vxj, vyj): (f64, f64),
    dx: f64,
    dy: f64,
    d2: f64,
) -> (f64, f64) {
    let d = d2.sqrt();
    let (nx, ny) = (-dx / d, -dy / d); // from j to i
    let closing = (vx - vxj) * nx + (vy - vyj) * ny;
    let mag = (p.contact_stiffness * (reach - d) - p.contact_damping * closing).max(0.0);
    (mag * nx, mag * ny)
}

/// The contact forces computed on the sensing walk (see [`PointMassWorld::sense`]): robot i's
/// force is summed over the robots within the contact distance in the walk's order, then
/// written into its own slot of `fx`, `fy`.
struct ContactsAlongside<'a> {
    on: bool,
    p: PointMassParams,
    reach: f64,
    reach2: f64,
    vx: &'a [f64],
    vy: &'a [f64],
    fx: DisjointSlice<'a, f64>,
    fy: DisjointSlice<'a, f64>,
}

/// One robot's contact force under way: its slot, velocity and the sum so far.
struct ContactSum {
    i: usize,
    v: (f64, f64),
    fx: f64,
    fy: f64,
}

impl Alongside for ContactsAlongside<'_> {
    type Robot = ContactSum;

    #[inline(always)]
    fn begin(&self, i: usize) -> ContactSum {
        ContactSum {
            i,
            v: (self.vx[i], self.vy[i]),
            fx: 0.0,
            fy: 0.0,
        }
    }

    #[inline(always)]
    fn visit(&self, r: &mut ContactSum, j: usize, dx: f64, dy: f64, d2: f64) {
        if self.on && d2 < self.reach2 && j != r.i && d2 > 0.0 {
            let (cx, cy) = contact_force(
                &self.p,
                self.reach,
                r.v,
                (self.vx[j], self.vy[j]),
                dx,
                dy,
                d2,
            );
            r.fx += cx;
            r.fy += cy;
        }
    }

    #[inline(always)]
    fn end(&self, i: usize, r: ContactSum) {
        if self.on {
            // SAFETY: the walk ends each robot once, and robot i's force is its own.
            unsafe {
                *self.fx.at_mut(i) = r.fx;
                *self.fy.at_mut(i) = r.fy;
            }
        }
    }
}

/// Holds one coordinate inside [lo, hi]: a robot at a wall stops there and keeps only the
/// velocity that leads back in.
#[inline(always)]
fn keep_within(p: &mut f64, v: &mut f64, lo: f64, hi: f64) {
    if *p < lo {
        *p = lo;
        *v = v.max(0.0);
    }
    if *p > hi {
        *p = hi;
        *v = v.min(0.0);
    }
}

impl PointMassWorld {
    /// A world with robots at `poses` (headings are ignored), at rest.
    pub fn new(params: PointMassParams, poses: &[[f64; 3]]) -> Self {
        let n = poses.len();
        Self {
            params,
            x: poses.iter().map(|p| p[0]).collect(),
            y: poses.iter().map(|p| p[1]).collect(),
            vx: vec![0.0; n],
            vy: vec![0.0; n],
            active: vec![true; n],
            zeros: vec![0.0; n],
            grid: UniformGrid::new(1.0),
            nearest: NearestNeighbours::default(),
            fx: vec![0.0; n],
            fy: vec![0.0; n],
            contacts_for: StateCopy::default(),
            contacts_valid: false,
        }
    }

    /// Number of slots.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are no slots.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Adds a robot at rest; returns its slot (a free inactive slot if there is one).
    pub fn add_robot(&mut self, x: f64, y: f64) -> usize {
        if let Some(i) = self.active.iter().position(|a| !a) {
            self.x[i] = x;
            self.y[i] = y;
            self.vx[i] = 0.0;
            self.vy[i] = 0.0;
            self.active[i] = true;
            return i;
        }
        self.x.push(x);
        self.y.push(y);
        self.vx.push(0.0);
        self.vy.push(0.0);
        self.active.push(true);
        self.fx.push(0.0);
        self.fy.push(0.0);
        self.zeros.push(0.0);
        self.x.len() - 1
    }

    /// Headings of point masses: all zero (their frame is the world frame).
    pub fn zero_headings(&self) -> &[f64] {
        &self.zeros
    }

    /// Removes the robot in slot `i` (the slot becomes inactive).
    pub fn remove_robot(&mut self, i: usize) {
        if i < self.active.len() {
            self.active[i] = false;
        }
    }

    /// What each robot senses: its exact state and its neighbours within `range`, nearest
    /// first (a point mass has no heading, so its frame is the world frame).
    ///
    /// When `range` covers the contact distance, the same walk of the grid also computes the
    /// contact forces, which the next [`Self::step`] uses if the state has not changed in
    /// between: one grid and one walk per macro step instead of two.
    pub fn sense(&mut self, range: f64, frame: &mut SensorFrame) {
        let n = self.len();
        if frame.len() != n {
            frame.resize(n);
        }
        let k = frame.max_neighbours.min(MAX_NEIGHBOURS);
        self.contacts_valid = false;
        self.grid.rebuild(range, &self.x, &self.y, &self.active);
        frame.active.copy_from_slice(&self.active);
        frame.x.copy_from_slice(&self.x);
        frame.y.copy_from_slice(&self.y);
        frame.theta.fill(0.0);
        frame.vx.copy_from_slice(&self.vx);
        frame.vy.copy_from_slice(&self.vy);
        frame.omega.fill(0.0);
        let stride = frame.max_neighbours;
        if stride == 0 {
            frame.neighbour_count.fill(0);
            return;
        }
        let p = self.params;
        let reach = 2.0 * p.radius;
        let contacts = p.collisions && range >= reach;
        self.fx.resize(n, 0.0);
        self.fy.resize(n, 0.0);
        self.fx.fill(0.0);
        self.fy.fill(0.0);
        let along = ContactsAlongside {
            on: contacts,
            p,
            reach,
            reach2: reach * reach,
            vx: &self.vx,
            vy: &self.vy,
            fx: DisjointSlice::new(&mut self.fx),
            fy: DisjointSlice::new(&mut self.fy),
        };
        let at = Swarm {
            x: &self.x,
            y: &self.y,
            active: &self.active,
            theta: None,
        };
        let out = Neighbours::of(frame);
        self.nearest
            .sense_with(&self.grid, at, range, k, out, Walk::Parallel, &along);
        if contacts {
            let mut copy = std::mem::take(&mut self.contacts_for);
            copy.copy_from(self);
            self.contacts_for = copy;
            self.contacts_valid = true;
        }
    }

    /// Advances by `dt` under accelerations `(ax, ay)` (held constant over the step).
    pub fn step(&mut self, ax: &[f64], ay: &[f64], dt: f64) {
        let n = self.len();
        let p = self.params;
        let reuse = p.collisions && self.contacts_valid && self.contacts_for.matches(self);
        self.contacts_valid = false;
        self.fx.resize(n, 0.0);
        self.fy.resize(n, 0.0);
        if !reuse {
            self.fx.fill(0.0);
            self.fy.fill(0.0);
        }
        if p.collisions && !reuse {
            let reach = 2.0 * p.radius;
            self.grid.rebuild(reach, &self.x, &self.y, &self.active);
            let (vxs, vys) = (&self.vx, &self.vy);
            let fxs = DisjointSlice::new(&mut self.fx);
            let fys = DisjointSlice::new(&mut self.fy);
            self.grid.par_for_each_indexed(|i, x, y, nb| {
                let v = (vxs[i], vys[i]);
                let (mut fx, mut fy) = (0.0, 0.0);
                nb.for_each_within(x, y, reach, |j, dx, dy, d2| {
                    if j == i || d2 <= 0.0 {
                        return;
                    }
                    let (cx, cy) = contact_force(&p, reach, v, (vxs[j], vys[j]), dx, dy, d2);
                    fx += cx;
                    fy += cy;
                });
                // SAFETY: robot i is visited once; fx[i], fy[i] are its own.
                unsafe {
                    fxs.range_mut(i, 1)[0] = fx;
                    fys.range_mut(i, 1)[0] = fy;
                }
            });
        }
        // Semi-implicit Euler per robot, in parallel chunks (each robot's update reads and
        // writes only its own slots).
        use rayon::prelude::*;
        const CHUNK: usize = 2048;
        let (fx, fy, active) = (&self.fx, &self.fy, &self.active);
        let arena = p.arena;
        let r = p.radius;
        let integrate =
            |at: usize, x: &mut [f64], y: &mut [f64], vx: &mut [f64], vy: &mut [f64]| {
                for o in 0..x.len() {
                    let i = at + o;
                    if !active[i] {
                        continue;
                    }
                    vx[o] += (ax[i] + fx[i]) * dt;
                    vy[o] += (ay[i] + fy[i]) * dt;
                    x[o] += vx[o] * dt;
                    y[o] += vy[o] * dt;
                    if let Some(a) = arena {
                        keep_within(&mut x[o], &mut vx[o], a.min_x + r, a.max_x - r);
                        keep_within(&mut y[o], &mut vy[o], a.min_y + r, a.max_y - r);
                    }
                }
            };
        if n <= CHUNK {
            integrate(0, &mut self.x, &mut self.y, &mut self.vx, &mut self.vy);
        } else {
            self.x
                .par_chunks_mut(CHUNK)
                .zip(self.y.par_chunks_mut(CHUNK))
                .zip(self.vx.par_chunks_mut(CHUNK))
                .zip(self.vy.par_chunks_mut(CHUNK))
                .enumerate()
                .for_each(|(c, (((x, y), vx), vy))| integrate(c * CHUNK, x, y, vx, vy));
        }
    }
}
