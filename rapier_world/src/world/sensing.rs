//! What each robot senses: its reported pose and the neighbours within range, as a real
//! range-and-bearing sensor would report them (noise, dropout, nearest as measured first).
//!
//! Unlike core's exact sensor (`isoswarm_core::sensing`), it ranks the readings, noise
//! included, and counts the range as reached at d = R; the two share the turn into the
//! robot's frame.

use isoswarm_core::SensorFrame;
use isoswarm_core::grid::UniformGrid;
use isoswarm_core::sensing::to_robot_frame;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::PhysicsWorld;
use super::kinematics::{Kinematics, KinematicsMut, kinematics_chunks};
use crate::noise::gaussian;

impl PhysicsWorld {
    /// Fills `frame` with what each robot knows: its pose and velocity (the odometry estimate,
    /// or ground truth when odometry is disabled) and the neighbours it senses.
    ///
    /// A neighbour is sensed when its axle centre is within `sensing.range` of the robot's
    /// (true positions: range is physics); it is then reported, with Gaussian noise of
    /// `noise_std` on each coordinate and unless dropped out, as a relative position in the
    /// robot's own frame. Up to `min(sensing.max_neighbours, frame.max_neighbours)` are kept,
    /// nearest (as measured) first. Candidates come from a uniform grid over the true positions
    /// (cells of side R, rebuilt at each call), never from a scan over all pairs.
    ///
    /// `frame` is resized to [`Self::slot_count`] if needed; free and quarantined slots are
    /// marked inactive with no neighbours.
    pub fn sense(&mut self, frame: &mut SensorFrame) {
        let n = self.bodies.len();
        // Every array at its size for `n` robots (a no-op when they are; a frame resized by
        // hand is made whole, not indexed out of bounds, and the parallel chunks line up).
        frame.resize(n);
        let params = self.config.sensing;
        let k = params.max_neighbours.min(frame.max_neighbours);
        let fk = frame.max_neighbours;
        let range2 = params.range * params.range;
        let reported = super::reported(&self.config, &self.estimate, &self.truth);
        self.sensed.clear();
        self.sensed
            .extend((0..n).map(|i| self.bodies[i].is_some() && !self.is_quarantined[i]));
        // Candidates from a uniform grid over the true positions (the ones the range test
        // uses), rebuilt here in O(N) from the world's own arrays: cheaper than asking rapier's
        // broad phase, which reads every candidate collider to learn whose it is. The grid's
        // test is strict (d² < r²) and the range inclusive, so it is built a hair wider and
        // the exact test in `sense_robot` decides.
        let reach = params.range * (1.0 + 1e-9) + 1e-12;
        if k > 0 {
            self.grid
                .rebuild(reach, &self.truth.x, &self.truth.y, &self.sensed);
        }
        let ctx = SenseInputs {
            k,
            fk,
            range2,
            reach,
            dropout: params.dropout,
            noise_std: params.noise_std,
            sensed: &self.sensed,
            reported,
            truth: &self.truth,
            grid: &self.grid,
        };
        // Without noise or dropout sensing draws nothing, so robots are sensed side by side,
        // in chunks of slots; the draws of a noisy sensor are one stream, robot by robot.
        let chunks = n.div_ceil(SENSE_CHUNK).max(1);
        let parallel = params.noise_std == 0.0
            && params.dropout == 0.0
            && fk > 0
            && n >= self.parallel_min_slots
            && rayon::current_num_threads() > 1;
        let needed = if parallel { chunks } else { 1 };
        if self.sense_scratch.len() < needed {
            self.sense_scratch
                .resize_with(needed, SenseScratch::default);
        }
        if parallel {
            (
                frame_chunks(frame, SENSE_CHUNK),
                self.sense_scratch.par_iter_mut(),
            )
                .into_par_iter()
                .enumerate()
                .for_each(|(c, (mut out, scratch))| {
                    for j in 0..out.active.len() {
                        ctx.sense_robot(c * SENSE_CHUNK + j, j, &mut out, scratch, None);
                    }
                });
        } else {
            let mut out = FrameChunk::whole(frame);
            let scratch = &mut self.sense_scratch[0];
            for i in 0..n {
                ctx.sense_robot(i, i, &mut out, scratch, Some(&mut self.sense_rng));
            }
        }
    }
}

/// Robots per chunk of noise-free sensing spread over the pool: at 10,000 robots about 40
/// chunks of a few tens of microseconds each.
const SENSE_CHUNK: usize = 256;

/// Per-robot sensing scratch: (true squared distance, slot) of the candidates, and (measured
/// squared distance, dx, dy in the robot frame, rank by true distance) of the readings.
#[derive(Debug, Clone, Default)]
pub(super) struct SenseScratch {
    candidates: Vec<(f64, u32)>,
    readings: Vec<(f64, f64, f64, u32)>,
}

/// What sensing one robot reads, shared by every chunk.
struct SenseInputs<'a> {
    /// Neighbours reported at most.
    k: usize,
    /// Neighbour slots a robot in the frame.
    fk: usize,
    range2: f64,
    /// Radius of the grid query (a hair over the range; the exact test decides).
    reach: f64,
    dropout: f64,
    noise_std: f64,
    sensed: &'a [bool],
    /// The poses reported (the odometry estimate, or ground truth without odometry).
    reported: &'a Kinematics,
    truth: &'a Kinematics,
    grid: &'a UniformGrid,
}

impl SenseInputs<'_> {
    /// Robot `i`'s readings into `out` at `j`. `rng` draws the dropout and noise; without it
    /// (only used when both are off) nothing is drawn.
    fn sense_robot(
        &self,
        i: usize,
        j: usize,
        out: &mut FrameChunk<'_>,
        scratch: &mut SenseScratch,
        mut rng: Option<&mut ChaCha8Rng>,
    ) {
        let (k, fk) = (self.k, self.fk);
        let active = self.sensed[i];
        out.active[j] = active;
        out.neighbour_count[j] = 0;
        if !active {
            return;
        }
        out.pose.set(j, self.reported.kin(i));
        if k == 0 {
            return;
        }
        let truth = self.truth;
        let (x, y) = (truth.x[i], truth.y[i]);
        let range2 = self.range2;
        scratch.candidates.clear();
        let candidates = &mut scratch.candidates;
        // The grid's d² is `(x_j − x)² + (y_j − y)²` from copies of the same f64 positions:
        // the exact distance the range test is about.
        self.grid.for_each_within(x, y, self.reach, |n, _, _, d2| {
            if n != i && d2 <= range2 {
                candidates.push((d2, n as u32));
            }
        });
        // Sorted by true distance (ties by id) so the noise draws do not depend on the
        // grid's traversal order.
        candidates.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let (s, c) = truth.theta[i].sin_cos();
        scratch.readings.clear();
        for (rank, &(_, n)) in scratch.candidates.iter().enumerate() {
            let n = n as usize;
            if self.dropout > 0.0
                && rng
                    .as_deref_mut()
                    .is_some_and(|r| rand::Rng::random_bool(r, self.dropout))
            {
                continue;
            }
            let dx = truth.x[n] - x;
            let dy = truth.y[n] - y;
            // Into the robot's own frame (x forward, y left), where its sensor is mounted.
            let (mut rx, mut ry) = to_robot_frame((s, c), dx, dy);
            if self.noise_std > 0.0
                && let Some(r) = rng.as_deref_mut()
            {
                rx += self.noise_std * gaussian(r);
                ry += self.noise_std * gaussian(r);
            }
            scratch
                .readings
                .push((rx * rx + ry * ry, rx, ry, rank as u32));
        }
        // Equal measured distances keep the true-distance order. (Unstable sort with an
        // explicit tie-break: the stable sort would allocate a merge buffer.)
        scratch
            .readings
            .sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.3.cmp(&b.3)));
        let m = scratch.readings.len().min(k);
        for (slot, r) in scratch.readings[..m].iter().enumerate() {
            out.neighbour_dx[j * fk + slot] = r.1;
            out.neighbour_dy[j * fk + slot] = r.2;
        }
        out.neighbour_count[j] = m as u32;
    }
}

/// A [`SensorFrame`]'s arrays over a range of slots.
struct FrameChunk<'a> {
    active: &'a mut [bool],
    /// The reported poses and velocities.
    pose: KinematicsMut<'a>,
    neighbour_count: &'a mut [u32],
    neighbour_dx: &'a mut [f64],
    neighbour_dy: &'a mut [f64],
}

impl<'a> FrameChunk<'a> {
    fn whole(f: &'a mut SensorFrame) -> Self {
        Self {
            active: &mut f.active,
            pose: KinematicsMut::new([
                &mut f.x,
                &mut f.y,
                &mut f.theta,
                &mut f.vx,
                &mut f.vy,
                &mut f.omega,
            ]),
            neighbour_count: &mut f.neighbour_count,
            neighbour_dx: &mut f.neighbour_dx,
            neighbour_dy: &mut f.neighbour_dy,
        }
    }
}

/// `frame` in chunks of `chunk` slots (the neighbour arrays in chunks of `chunk` robots'
/// slots). Its arrays must be sized for one number of robots and `max_neighbours` must not be
/// 0: the chunks are zipped, and the neighbour arrays would have none.
fn frame_chunks(
    frame: &mut SensorFrame,
    chunk: usize,
) -> impl IndexedParallelIterator<Item = FrameChunk<'_>> {
    let nc = chunk * frame.max_neighbours;
    let pose = kinematics_chunks(
        [
            &mut frame.x,
            &mut frame.y,
            &mut frame.theta,
            &mut frame.vx,
            &mut frame.vy,
            &mut frame.omega,
        ],
        chunk,
    );
    (
        frame.active.par_chunks_mut(chunk),
        pose,
        frame.neighbour_count.par_chunks_mut(chunk),
        frame.neighbour_dx.par_chunks_mut(nc),
        frame.neighbour_dy.par_chunks_mut(nc),
    )
        .into_par_iter()
        .map(
            |(active, pose, neighbour_count, neighbour_dx, neighbour_dy)| FrameChunk {
                active,
                pose,
                neighbour_count,
                neighbour_dx,
                neighbour_dy,
            },
        )
}
