//! Exact neighbour sensing: each robot's `k` nearest neighbours within a range, nearest first,
//! written into a [`SensorFrame`]'s neighbour arrays, in the world frame or turned into each
//! robot's own.
//!
//! One routine for the plants that read positions exactly (the point-mass plant, the
//! controller FMU's built-in sensor). The ER1 world's sensor ranks what it measures, noise
//! included, and shares only [`to_robot_frame`] with it.

use crate::disjoint::DisjointSlice;
use crate::frame::SensorFrame;
use crate::grid::{UniformGrid, k_nearest_in_with, k_nearest_with};

/// Most neighbours a robot keeps in a [`Walk::Parallel`] walk, whose scratch lives on the
/// stack; a larger `k` is walked serially, with the same result.
pub const MAX_PARALLEL_NEIGHBOURS: usize = 64;

/// Kept neighbours whose squared distances fit a 16-slot array (two vector stores to zero,
/// where all [`MAX_PARALLEL_NEIGHBOURS`] slots are a 512-byte memset per robot).
const SMALL_K: usize = 16;

/// The robots as the sensor sees them: one entry per slot.
#[derive(Debug, Clone, Copy)]
pub struct Swarm<'a> {
    /// Positions x (m): what the range test and the offsets are computed from.
    pub x: &'a [f64],
    /// Positions y (m).
    pub y: &'a [f64],
    /// Which slots hold a robot: only they sense and are sensed.
    pub active: &'a [bool],
    /// Headings (rad): the offsets are turned into each robot's own frame (x forward, y left).
    /// `None` keeps them in the world frame.
    pub theta: Option<&'a [f64]>,
}

/// A [`SensorFrame`]'s neighbour arrays: robot `i`'s neighbours at `i * stride ..`.
#[derive(Debug)]
pub struct Neighbours<'a> {
    /// Neighbour slots per robot (the frame's `max_neighbours`).
    pub stride: usize,
    /// Neighbours sensed by each robot.
    pub count: &'a mut [u32],
    /// Offsets x (m).
    pub dx: &'a mut [f64],
    /// Offsets y (m).
    pub dy: &'a mut [f64],
}

impl<'a> Neighbours<'a> {
    /// The neighbour arrays of `frame`.
    pub fn of(frame: &'a mut SensorFrame) -> Self {
        Self {
            stride: frame.max_neighbours,
            count: &mut frame.neighbour_count,
            dx: &mut frame.neighbour_dx,
            dy: &mut frame.neighbour_dy,
        }
    }
}

/// How the robots are walked. The result is the same either way.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Walk {
    /// One robot after another in slot order, on the calling thread.
    Serial,
    /// Cell by cell on the rayon pool (see [`UniformGrid::par_for_each_indexed`]).
    Parallel,
}

/// Work that rides on the walk of each robot's neighbourhood, so that a second query of a
/// smaller radius costs no second walk (the point-mass plant's contacts). `begin` and `end`
/// are called once for every sensing robot with a finite position, `visit` for every robot
/// within the range, itself included, in the walk's order.
pub trait Alongside: Sync {
    /// What is accumulated for one robot.
    type Robot;
    /// The start of robot `i`'s walk.
    fn begin(&self, i: usize) -> Self::Robot;
    /// Robot `j` at offset (dx, dy), d² = dx² + dy², from the robot walked.
    fn visit(&self, robot: &mut Self::Robot, j: usize, dx: f64, dy: f64, d2: f64);
    /// The end of robot `i`'s walk. It may write robot `i`'s own outputs only.
    fn end(&self, i: usize, robot: Self::Robot);
}

/// Nothing alongside.
impl Alongside for () {
    type Robot = ();
    #[inline(always)]
    fn begin(&self, _: usize) {}
    #[inline(always)]
    fn visit(&self, _: &mut (), _: usize, _: f64, _: f64, _: f64) {}
    #[inline(always)]
    fn end(&self, _: usize, _: ()) {}
}

/// (dx, dy) in the world frame, seen from a robot whose heading has sine and cosine `(s, c)`:
/// x forward, y left.
#[inline(always)]
pub fn to_robot_frame((s, c): (f64, f64), dx: f64, dy: f64) -> (f64, f64) {
    (c * dx + s * dy, -s * dx + c * dy)
}

/// Nearest-neighbour sensing, with the scratch a serial walk keeps for large `k`.
#[derive(Debug, Clone, Default)]
pub struct NearestNeighbours {
    /// Squared distances of the kept neighbours when `k` exceeds the stack scratch.
    d2: Vec<f64>,
}

impl NearestNeighbours {
    /// Fills `out` with each robot's `k` (at most `out.stride`) nearest neighbours strictly
    /// within `range`, nearest first, ties in the grid's visiting order; `grid` must have been
    /// rebuilt from `swarm`'s positions and active flags with a radius of at least `range`.
    /// Robots that do not sense (inactive, or at a non-finite position) get no neighbours.
    pub fn sense(
        &mut self,
        grid: &UniformGrid,
        swarm: Swarm<'_>,
        range: f64,
        k: usize,
        out: Neighbours<'_>,
        walk: Walk,
    ) {
        self.sense_with(grid, swarm, range, k, out, walk, &())
    }

    /// [`Self::sense`] with `alongside` riding on each robot's walk.
    #[allow(clippy::too_many_arguments)]
    pub fn sense_with<A: Alongside>(
        &mut self,
        grid: &UniformGrid,
        swarm: Swarm<'_>,
        range: f64,
        k: usize,
        out: Neighbours<'_>,
        walk: Walk,
        alongside: &A,
    ) {
        let stride = out.stride;
        if stride == 0 {
            out.count.fill(0);
            return;
        }
        let k = k.min(stride);
        debug_assert!(range <= grid.radius() * (1.0 + 1e-12));
        if walk == Walk::Parallel && k <= MAX_PARALLEL_NEIGHBOURS {
            parallel(grid, swarm, range, k, out, alongside);
            return;
        }
        let n = swarm.x.len();
        if k > SMALL_K {
            self.d2.resize(k, 0.0);
        }
        for i in 0..n {
            let (x, y) = (swarm.x[i], swarm.y[i]);
            if !(swarm.active[i] && x.is_finite() && y.is_finite()) {
                out.count[i] = 0;
                continue;
            }
            let slots = i * stride..i * stride + k;
            let (dx, dy) = (&mut out.dx[slots.clone()], &mut out.dy[slots]);
            let mut small = [0.0; SMALL_K];
            let d2 = if k <= SMALL_K {
                &mut small[..k]
            } else {
                &mut self.d2[..k]
            };
            let mut robot = alongside.begin(i);
            let c = k_nearest_with(
                grid,
                swarm.x,
                swarm.y,
                i,
                range,
                dx,
                dy,
                d2,
                |j, ex, ey, e2| alongside.visit(&mut robot, j, ex, ey, e2),
            );
            alongside.end(i, robot);
            out.count[i] = c as u32;
            if let Some(theta) = swarm.theta {
                turn(theta[i], &mut dx[..c], &mut dy[..c]);
            }
        }
    }
}

/// [`NearestNeighbours::sense_with`]'s parallel walk: cell by cell, each robot's query reading
/// only the grid and writing only its own slots, so the result is that of the serial loop.
fn parallel<A: Alongside>(
    grid: &UniformGrid,
    swarm: Swarm<'_>,
    range: f64,
    k: usize,
    out: Neighbours<'_>,
    alongside: &A,
) {
    let stride = out.stride;
    out.count.fill(0);
    let counts = DisjointSlice::new(out.count);
    let ndx = DisjointSlice::new(out.dx);
    let ndy = DisjointSlice::new(out.dy);
    grid.par_for_each_indexed(|i, x, y, nb| {
        let mut small = [0.0; SMALL_K];
        let mut large;
        let d2: &mut [f64] = if k <= SMALL_K {
            &mut small[..k]
        } else {
            large = [0.0; MAX_PARALLEL_NEIGHBOURS];
            &mut large[..k]
        };
        // SAFETY: robot i is visited once; its count and its `stride` slots are its own.
        let (count, dx, dy) = unsafe {
            (
                counts.at_mut(i),
                ndx.range_mut(i * stride, k),
                ndy.range_mut(i * stride, k),
            )
        };
        let mut robot = alongside.begin(i);
        let c = k_nearest_in_with(nb, i, x, y, range, dx, dy, d2, |j, ex, ey, e2| {
            alongside.visit(&mut robot, j, ex, ey, e2)
        });
        alongside.end(i, robot);
        *count = c as u32;
        if let Some(theta) = swarm.theta {
            turn(theta[i], &mut dx[..c], &mut dy[..c]);
        }
    });
}

/// Turns world-frame offsets into the frame of a robot with heading `theta`.
#[inline]
fn turn(theta: f64, dx: &mut [f64], dy: &mut [f64]) {
    let sc = theta.sin_cos();
    for (dx, dy) in dx.iter_mut().zip(dy) {
        (*dx, *dy) = to_robot_frame(sc, *dx, *dy);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// A scattered swarm with an inactive robot and one at a non-finite position.
    fn swarm(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        let mut x: Vec<f64> = (0..n).map(|_| rng.random_range(-12.0..12.0)).collect();
        let y: Vec<f64> = (0..n).map(|_| rng.random_range(-12.0..12.0)).collect();
        let theta: Vec<f64> = (0..n).map(|_| rng.random_range(-3.2..3.2)).collect();
        let mut active = vec![true; n];
        active[5] = false;
        x[9] = f64::NAN;
        (x, y, theta, active)
    }

    /// Every robot's neighbours the long way: all within range, stably sorted by d², the
    /// first `k`, turned by the heading as the routine turns them.
    fn brute_force(
        (x, y, theta, active): &(Vec<f64>, Vec<f64>, Vec<f64>, Vec<bool>),
        range: f64,
        k: usize,
        turned: bool,
    ) -> Vec<Vec<(f64, f64)>> {
        (0..x.len())
            .map(|i| {
                if !active[i] || !x[i].is_finite() {
                    return Vec::new();
                }
                let mut c: Vec<(f64, f64, f64)> = (0..x.len())
                    .filter(|&j| j != i && active[j] && x[j].is_finite())
                    .map(|j| {
                        let (dx, dy) = (x[j] - x[i], y[j] - y[i]);
                        (dx * dx + dy * dy, dx, dy)
                    })
                    .filter(|c| c.0 < range * range)
                    .collect();
                c.sort_by(|a, b| a.0.total_cmp(&b.0));
                c.truncate(k);
                let sc = theta[i].sin_cos();
                c.iter()
                    .map(|&(_, dx, dy)| {
                        if turned {
                            to_robot_frame(sc, dx, dy)
                        } else {
                            (dx, dy)
                        }
                    })
                    .collect()
            })
            .collect()
    }

    #[test]
    fn both_walks_find_the_nearest_within_range_in_order_in_either_frame() {
        let n = 2000;
        let s = swarm(n);
        let range = 1.1;
        let mut grid = UniformGrid::new(range);
        grid.rebuild(range, &s.0, &s.1, &s.3);
        // k below the frame's stride, at the stack scratch's size, above it, and above what a
        // parallel walk keeps on the stack.
        for (k, stride) in [(3, 5), (16, 16), (20, 24), (70, 70)] {
            for turned in [false, true] {
                let want = brute_force(&s, range, k, turned);
                let mut frames = Vec::new();
                for walk in [Walk::Serial, Walk::Parallel] {
                    let mut frame = SensorFrame::new(n, stride);
                    frame.neighbour_count.fill(99);
                    let at = Swarm {
                        x: &s.0,
                        y: &s.1,
                        active: &s.3,
                        theta: turned.then_some(&s.2[..]),
                    };
                    let mut sensor = NearestNeighbours::default();
                    sensor.sense(&grid, at, range, k, Neighbours::of(&mut frame), walk);
                    let got: Vec<Vec<(f64, f64)>> =
                        (0..n).map(|i| frame.neighbours(i).collect()).collect();
                    // Distances may tie in the grid's order but not here: the scattered
                    // positions make every d² distinct.
                    assert!(got == want, "k = {k}, turned = {turned}, {walk:?}");
                    frames.push(frame);
                }
                assert!(frames[0] == frames[1], "the two walks differ: k = {k}");
            }
        }
    }

    #[test]
    fn what_rides_alongside_sees_every_robot_within_range_once_per_sensing_robot() {
        use std::sync::atomic::{AtomicUsize, Ordering};
        struct Count {
            visits: Vec<AtomicUsize>,
            ends: Vec<AtomicUsize>,
        }
        impl Alongside for Count {
            type Robot = usize;
            fn begin(&self, _: usize) -> usize {
                0
            }
            fn visit(&self, r: &mut usize, _: usize, _: f64, _: f64, _: f64) {
                *r += 1;
            }
            fn end(&self, i: usize, r: usize) {
                self.visits[i].fetch_add(r, Ordering::Relaxed);
                self.ends[i].fetch_add(1, Ordering::Relaxed);
            }
        }
        let n = 500;
        let s = swarm(n);
        let range = 2.0;
        let mut grid = UniformGrid::new(range);
        grid.rebuild(range, &s.0, &s.1, &s.3);
        let want = brute_force(&s, range, n, false);
        for walk in [Walk::Serial, Walk::Parallel] {
            let count = Count {
                visits: (0..n).map(|_| AtomicUsize::new(0)).collect(),
                ends: (0..n).map(|_| AtomicUsize::new(0)).collect(),
            };
            let mut frame = SensorFrame::new(n, 4);
            let at = Swarm {
                x: &s.0,
                y: &s.1,
                active: &s.3,
                theta: None,
            };
            NearestNeighbours::default().sense_with(
                &grid,
                at,
                range,
                4,
                Neighbours::of(&mut frame),
                walk,
                &count,
            );
            for (i, within) in want.iter().enumerate() {
                let senses = s.3[i] && s.0[i].is_finite();
                let ends = count.ends[i].load(Ordering::Relaxed);
                assert_eq!(ends, usize::from(senses), "robot {i}, {walk:?}");
                // Itself included.
                let visits = count.visits[i].load(Ordering::Relaxed);
                assert_eq!(visits, (within.len() + 1) * ends, "robot {i}, {walk:?}");
            }
        }
    }

    #[test]
    fn a_frame_without_neighbour_slots_reports_none() {
        let s = swarm(50);
        let mut grid = UniformGrid::new(1.0);
        grid.rebuild(1.0, &s.0, &s.1, &s.3);
        let mut frame = SensorFrame::new(50, 0);
        frame.neighbour_count.fill(3);
        let at = Swarm {
            x: &s.0,
            y: &s.1,
            active: &s.3,
            theta: Some(&s.2),
        };
        let mut sensor = NearestNeighbours::default();
        sensor.sense(
            &grid,
            at,
            1.0,
            4,
            Neighbours::of(&mut frame),
            Walk::Parallel,
        );
        assert!(frame.neighbour_count.iter().all(|&c| c == 0));
    }
}
