//! Zero-contour extraction: marching squares on a batched grid sample, refined onto the true
//! zero with Newton steps, and a uniform segment grid for fast distance queries.
//!
//! The contour is what the robots actually converge to, so the tests of a shape compare the
//! authored outline against this extracted curve (not only against |f|/|∇f|), and the metrics
//! measure coverage along it.
//!
//! ```
//! use isoswarm_core::contour::{Bounds, ZeroContour};
//! use isoswarm_core::shapes::Shape;
//!
//! let circle = Shape::circle(0.0, 0.0, 2.0, 12).unwrap();
//! let bounds = Bounds { min_x: -4.0, min_y: -4.0, max_x: 4.0, max_y: 4.0 };
//! let c = ZeroContour::extract(&circle.function, bounds, 0.05);
//! assert_eq!(c.pieces.len(), 1);
//! assert!((c.length() - std::f64::consts::TAU * 2.0).abs() < 0.01 * c.length());
//! let (d, _piece) = c.distance(3.0, 0.0);
//! assert!((d - 1.0).abs() < 0.01);
//! ```

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use crate::implicit::ImplicitFunction;

/// An axis-aligned rectangle (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bounds {
    /// Smallest x (m).
    pub min_x: f64,
    /// Smallest y (m).
    pub min_y: f64,
    /// Largest x (m).
    pub max_x: f64,
    /// Largest y (m).
    pub max_y: f64,
}

impl Bounds {
    /// The square `[-half, half]²`.
    pub const fn square(half: f64) -> Self {
        Self {
            min_x: -half,
            min_y: -half,
            max_x: half,
            max_y: half,
        }
    }

    /// Width (m).
    pub fn width(&self) -> f64 {
        self.max_x - self.min_x
    }

    /// Height (m).
    pub fn height(&self) -> f64 {
        self.max_y - self.min_y
    }

    /// The rectangle grown by `margin` on every side.
    pub fn padded(&self, margin: f64) -> Self {
        Self {
            min_x: self.min_x - margin,
            min_y: self.min_y - margin,
            max_x: self.max_x + margin,
            max_y: self.max_y + margin,
        }
    }

    /// Whether (`x`, `y`) lies inside or on the rectangle.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.min_x && x <= self.max_x && y >= self.min_y && y <= self.max_y
    }

    /// Whether all four fields are finite and the rectangle has positive area.
    pub fn is_valid(&self) -> bool {
        [self.min_x, self.min_y, self.max_x, self.max_y]
            .iter()
            .all(|v| v.is_finite())
            && self.max_x > self.min_x
            && self.max_y > self.min_y
    }
}

/// One connected polyline of a zero contour.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Piece {
    /// Vertices (m). A closed piece does not repeat its first vertex at the end.
    pub points: Vec<[f64; 2]>,
    /// Whether the polyline closes on itself (otherwise it ends on the sampling bounds).
    pub closed: bool,
}

impl Piece {
    /// Number of segments: `n` for a closed piece of `n` vertices, `n − 1` for an open one.
    pub fn segment_count(&self) -> usize {
        match (self.points.len(), self.closed) {
            (0 | 1, _) => 0,
            (n, true) => n,
            (n, false) => n - 1,
        }
    }

    /// Segment `k` as its two end points.
    pub fn segment(&self, k: usize) -> ([f64; 2], [f64; 2]) {
        let n = self.points.len();
        (self.points[k], self.points[(k + 1) % n])
    }

    /// Arc length (m).
    pub fn length(&self) -> f64 {
        (0..self.segment_count())
            .map(|k| {
                let (a, b) = self.segment(k);
                (b[0] - a[0]).hypot(b[1] - a[1])
            })
            .sum()
    }
}

/// The zero isocontour of a function over a rectangle, as polylines, with a spatial index.
#[derive(Debug, Clone)]
pub struct ZeroContour {
    /// The connected pieces.
    pub pieces: Vec<Piece>,
    index: SegmentGrid,
    /// Per piece, the arc length at the start of each segment.
    arc_starts: Vec<Vec<f64>>,
}

/// The most points [`ZeroContour::sample_along`] gives (plus one per piece), so that a
/// contour thousands of km long costs bounded memory: 2²² points, 200 km of contour at the
/// 5 cm of the coverage metric.
pub const MAX_SAMPLES_ALONG: usize = 1 << 22;

impl ZeroContour {
    /// Extracts the zero contour of `f` over `bounds` by marching squares on a grid of spacing
    /// about `resolution` (m), then moves every vertex onto the true zero with up to two Newton
    /// steps along the gradient.
    ///
    /// Linear interpolation on the grid is accurate to O(resolution² · curvature); the Newton
    /// steps make the vertices accurate to well below a millimetre for any resolution that
    /// resolves the topology, so 2–5 cm grids are enough for centimetre-level tests. Features
    /// smaller than the grid spacing (a loop narrower than `resolution`) can be missed.
    ///
    /// Invalid bounds or a non-positive or non-finite resolution give an empty contour. The grid
    /// is capped at 4096 samples a side, the resolution coarsened to fit.
    pub fn extract(f: &ImplicitFunction, bounds: Bounds, resolution: f64) -> ZeroContour {
        if !(bounds.is_valid() && resolution.is_finite() && resolution > 0.0) {
            return Self::from_pieces(Vec::new());
        }
        const MAX_SIDE: usize = 4096;
        let nx = ((bounds.width() / resolution).ceil() as usize + 1).clamp(2, MAX_SIDE);
        let ny = ((bounds.height() / resolution).ceil() as usize + 1).clamp(2, MAX_SIDE);
        let dx = bounds.width() / (nx - 1) as f64;
        let dy = bounds.height() / (ny - 1) as f64;
        let values = f.sample_grid(bounds.min_x, bounds.min_y, dx, dy, nx, ny);
        let grid = Grid {
            x0: bounds.min_x,
            y0: bounds.min_y,
            dx,
            dy,
            nx,
            ny,
            values: &values,
        };
        let mut pieces = grid.march();
        refine(f, &mut pieces, dx.max(dy), &bounds);
        Self::from_pieces(pieces)
    }

    /// Wraps already-computed pieces (for example an analytic curve) and builds the index.
    pub fn from_pieces(pieces: Vec<Piece>) -> ZeroContour {
        let index = SegmentGrid::build(&pieces);
        let arc_starts = pieces
            .iter()
            .map(|p| {
                let mut at = 0.0;
                (0..p.segment_count())
                    .map(|k| {
                        let start = at;
                        let (a, b) = p.segment(k);
                        at += (b[0] - a[0]).hypot(b[1] - a[1]);
                        start
                    })
                    .collect()
            })
            .collect();
        ZeroContour {
            pieces,
            index,
            arc_starts,
        }
    }

    /// Whether the contour has no piece.
    pub fn is_empty(&self) -> bool {
        self.pieces.is_empty()
    }

    /// Total arc length of all pieces (m).
    pub fn length(&self) -> f64 {
        self.pieces.iter().map(Piece::length).sum()
    }

    /// Distance (m) from (`x`, `y`) to the nearest point of the contour, and the index of the
    /// piece it lies on. An empty contour gives `(f64::INFINITY, usize::MAX)`.
    pub fn distance(&self, x: f64, y: f64) -> (f64, usize) {
        self.index.nearest(&self.pieces, x, y)
    }

    /// Where along the contour the nearest point to (`x`, `y`) lies: its piece and its arc
    /// length (m) from the piece's first vertex, in `0..=length`. `None` for an empty contour.
    pub fn arc_position(&self, x: f64, y: f64) -> Option<(usize, f64)> {
        let (d, pi, k) = self.index.nearest_segment(&self.pieces, x, y);
        if !d.is_finite() || pi == usize::MAX {
            return None;
        }
        let piece = &self.pieces[pi];
        if k == usize::MAX {
            return Some((pi, 0.0));
        }
        let before = self.arc_starts[pi][k];
        let (a, b) = piece.segment(k);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let l2 = ex * ex + ey * ey;
        let t = if l2 > 0.0 {
            (((x - a[0]) * ex + (y - a[1]) * ey) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Some((pi, before + t * l2.sqrt()))
    }

    /// The point of piece `piece` at arc length `s` (m) from its first vertex, `s` clamped to
    /// the piece. `None` for a piece that does not exist or has no vertex.
    pub fn point_at(&self, piece: usize, s: f64) -> Option<(f64, f64)> {
        let p = self.pieces.get(piece)?;
        let first = *p.points.first()?;
        let starts = &self.arc_starts[piece];
        if starts.is_empty() || s.is_nan() {
            return Some((first[0], first[1]));
        }
        // The last segment that starts at or before `s`.
        let k = starts.partition_point(|&a| a <= s).saturating_sub(1);
        let (a, b) = p.segment(k);
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let t = if len > 0.0 {
            ((s - starts[k]) / len).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Some((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])))
    }

    /// Points spaced `spacing` (m) apart by arc length along every piece, each with its piece
    /// index, starting at each piece's first vertex. A non-positive spacing gives no points.
    /// At most about [`MAX_SAMPLES_ALONG`] points: along a longer contour (the zero contour
    /// over an arena of thousands of km) the spacing grows to keep to it.
    pub fn sample_along(&self, spacing: f64) -> Vec<(f64, f64, usize)> {
        let mut out = Vec::new();
        if !(spacing.is_finite() && spacing > 0.0) {
            return out;
        }
        let length = self.length();
        if !length.is_finite() {
            return out;
        }
        let spacing = spacing.max(length / MAX_SAMPLES_ALONG as f64);
        for (pi, piece) in self.pieces.iter().enumerate() {
            if piece.points.is_empty() {
                continue;
            }
            // Distance still to travel before the next sample.
            let mut carry = 0.0;
            for k in 0..piece.segment_count() {
                let (a, b) = piece.segment(k);
                let len = (b[0] - a[0]).hypot(b[1] - a[1]);
                let mut s = carry;
                while s < len {
                    let t = s / len;
                    out.push((a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), pi));
                    s += spacing;
                }
                carry = s - len;
            }
            if piece.segment_count() == 0 {
                out.push((piece.points[0][0], piece.points[0][1], pi));
            }
        }
        out
    }
}

/// The sampled values, row-major with y outer.
struct Grid<'a> {
    x0: f64,
    y0: f64,
    dx: f64,
    dy: f64,
    nx: usize,
    ny: usize,
    values: &'a [f64],
}

/// Edge identifiers: horizontal edges `(i, j)–(i+1, j)` first, then vertical `(i, j)–(i, j+1)`.
type EdgeId = usize;

impl Grid<'_> {
    fn v(&self, i: usize, j: usize) -> f64 {
        self.values[j * self.nx + i]
    }

    /// Inside means strictly negative; a sample exactly at zero counts as outside, which keeps
    /// every crossing strictly inside an edge.
    fn neg(&self, i: usize, j: usize) -> bool {
        // NaN counts as outside too, so a broken function yields no contour rather than a panic.
        self.v(i, j) < 0.0
    }

    fn h_edge(&self, i: usize, j: usize) -> EdgeId {
        j * (self.nx - 1) + i
    }

    fn v_edge(&self, i: usize, j: usize) -> EdgeId {
        (self.nx - 1) * self.ny + j * self.nx + i
    }

    /// The crossing point on an edge, by linear interpolation of the two samples.
    fn crossing(&self, e: EdgeId) -> [f64; 2] {
        let nh = (self.nx - 1) * self.ny;
        let ((i0, j0), (i1, j1)) = if e < nh {
            let (j, i) = (e / (self.nx - 1), e % (self.nx - 1));
            ((i, j), (i + 1, j))
        } else {
            let e = e - nh;
            let (j, i) = (e / self.nx, e % self.nx);
            ((i, j), (i, j + 1))
        };
        let (a, b) = (self.v(i0, j0), self.v(i1, j1));
        let t = if a != b {
            (a / (a - b)).clamp(0.0, 1.0)
        } else {
            0.5
        };
        let xa = self.x0 + i0 as f64 * self.dx;
        let ya = self.y0 + j0 as f64 * self.dy;
        let xb = self.x0 + i1 as f64 * self.dx;
        let yb = self.y0 + j1 as f64 * self.dy;
        [xa + t * (xb - xa), ya + t * (yb - ya)]
    }

    /// Marching squares: per cell, one or two segments between crossed edges; then the segments
    /// are chained through their shared edges into polylines.
    fn march(&self) -> Vec<Piece> {
        // Each crossed edge joins at most two cells, so it has at most two neighbours.
        let mut links: HashMap<EdgeId, [EdgeId; 2]> = HashMap::new();
        const NONE: EdgeId = usize::MAX;
        let mut link = |a: EdgeId, b: EdgeId| {
            for (p, q) in [(a, b), (b, a)] {
                let slot = links.entry(p).or_insert([NONE, NONE]);
                if slot[0] == NONE {
                    slot[0] = q;
                } else {
                    slot[1] = q;
                }
            }
        };
        for j in 0..self.ny - 1 {
            for i in 0..self.nx - 1 {
                let (n0, n1, n2, n3) = (
                    self.neg(i, j),
                    self.neg(i + 1, j),
                    self.neg(i + 1, j + 1),
                    self.neg(i, j + 1),
                );
                let case = n0 as u8 | (n1 as u8) << 1 | (n2 as u8) << 2 | (n3 as u8) << 3;
                if case == 0 || case == 15 {
                    continue;
                }
                let bottom = self.h_edge(i, j);
                let top = self.h_edge(i, j + 1);
                let left = self.v_edge(i, j);
                let right = self.v_edge(i + 1, j);
                match case {
                    1 | 14 => link(left, bottom),
                    2 | 13 => link(bottom, right),
                    3 | 12 => link(left, right),
                    4 | 11 => link(right, top),
                    6 | 9 => link(bottom, top),
                    7 | 8 => link(left, top),
                    5 | 10 => {
                        // Saddle: the bilinear interpolant's centre value decides whether the
                        // two negative corners connect through the middle.
                        let centre = 0.25
                            * (self.v(i, j)
                                + self.v(i + 1, j)
                                + self.v(i + 1, j + 1)
                                + self.v(i, j + 1));
                        let centre_neg = centre < 0.0;
                        // Corners: 0 bottom-left, 1 bottom-right, 2 top-right, 3 top-left.
                        // Case 5 (0 and 2 negative) with a negative centre, or case 10 (1 and 3
                        // negative) with a positive one: corners 1 and 3 are cut off alone.
                        if (case == 5) == centre_neg {
                            link(left, top);
                            link(bottom, right);
                        } else {
                            link(left, bottom);
                            link(right, top);
                        }
                    }
                    _ => unreachable!("cases 0 and 15 are skipped"),
                }
            }
        }
        chain(&links, |e| self.crossing(e))
    }
}

/// Follows the edge links into polylines: open chains from their ends first, then loops.
fn chain(links: &HashMap<EdgeId, [EdgeId; 2]>, at: impl Fn(EdgeId) -> [f64; 2]) -> Vec<Piece> {
    const NONE: EdgeId = usize::MAX;
    let mut visited: HashMap<EdgeId, bool> = links.keys().map(|&k| (k, false)).collect();
    // Deterministic order: sort the starting candidates.
    let mut keys: Vec<EdgeId> = links.keys().copied().collect();
    keys.sort_unstable();
    let mut pieces = Vec::new();
    let walk = |start: EdgeId, visited: &mut HashMap<EdgeId, bool>| -> (Vec<[f64; 2]>, bool) {
        let mut pts = vec![at(start)];
        visited.insert(start, true);
        let mut prev = NONE;
        let mut cur = start;
        loop {
            let [a, b] = links[&cur];
            let next = if a != prev && a != NONE && !(visited[&a] && a != start) {
                a
            } else if b != prev && b != NONE && !(visited[&b] && b != start) {
                b
            } else {
                NONE
            };
            if next == NONE {
                return (pts, false);
            }
            if next == start {
                return (pts, true);
            }
            visited.insert(next, true);
            pts.push(at(next));
            prev = cur;
            cur = next;
        }
    };
    for &k in &keys {
        if !visited[&k] && links[&k][1] == NONE {
            let (points, _) = walk(k, &mut visited);
            pieces.push(Piece {
                points,
                closed: false,
            });
        }
    }
    for &k in &keys {
        if !visited[&k] {
            let (points, closed) = walk(k, &mut visited);
            pieces.push(Piece { points, closed });
        }
    }
    pieces
}

/// Newton steps `q ← q − f ∇f / |∇f|²`, batched over all vertices. A step longer than the grid
/// spacing, a non-finite result or a point leaving the bounds is not taken: the linear
/// interpolation is then already the better estimate.
fn refine(f: &ImplicitFunction, pieces: &mut [Piece], spacing: f64, bounds: &Bounds) {
    let n: usize = pieces.iter().map(|p| p.points.len()).sum();
    let mut xs = Vec::with_capacity(n);
    let mut ys = Vec::with_capacity(n);
    for p in pieces.iter() {
        for q in &p.points {
            xs.push(q[0]);
            ys.push(q[1]);
        }
    }
    let (x0, y0) = (xs.clone(), ys.clone());
    let (mut fv, mut gx, mut gy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for _ in 0..2 {
        f.eval_batch(&xs, &ys, &mut fv, &mut gx, &mut gy);
        for i in 0..n {
            let g2 = gx[i] * gx[i] + gy[i] * gy[i];
            if g2.is_nan() || g2 <= 0.0 || !fv[i].is_finite() {
                continue;
            }
            let nx = xs[i] - fv[i] * gx[i] / g2;
            let ny = ys[i] - fv[i] * gy[i] / g2;
            let moved = (nx - x0[i]).hypot(ny - y0[i]);
            if nx.is_finite() && ny.is_finite() && moved <= spacing && bounds.contains(nx, ny) {
                xs[i] = nx;
                ys[i] = ny;
            }
        }
    }
    let mut k = 0;
    for p in pieces.iter_mut() {
        for q in p.points.iter_mut() {
            *q = [xs[k], ys[k]];
            k += 1;
        }
    }
}

/// A uniform grid over the contour's bounding box; each cell lists the segments whose bounding
/// box overlaps it. Queries search rings of cells outwards and stop once no unvisited cell can
/// hold anything nearer.
#[derive(Debug, Clone, Default)]
struct SegmentGrid {
    x0: f64,
    y0: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    /// Start of each cell's run in `items` (length `nx·ny + 1`).
    start: Vec<u32>,
    /// (piece, segment) pairs, grouped by cell.
    items: Vec<(u32, u32)>,
}

impl SegmentGrid {
    fn build(pieces: &[Piece]) -> Self {
        let total: usize = pieces.iter().map(Piece::segment_count).sum();
        let (mut minx, mut miny, mut maxx, mut maxy) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for p in pieces {
            for q in &p.points {
                minx = minx.min(q[0]);
                miny = miny.min(q[1]);
                maxx = maxx.max(q[0]);
                maxy = maxy.max(q[1]);
            }
        }
        if total == 0 || !(minx.is_finite() && maxx.is_finite()) {
            // Single points (degenerate pieces) are still found by a linear scan.
            return Self::default();
        }
        let w = (maxx - minx).max(1e-9);
        let h = (maxy - miny).max(1e-9);
        // About one cell per segment, no more than 2048 a side.
        let cell = ((w * h / total as f64).sqrt())
            .max(w.max(h) / 2048.0)
            .max(1e-9);
        let nx = ((w / cell).floor() as usize + 1).min(2048);
        let ny = ((h / cell).floor() as usize + 1).min(2048);
        let cell_of = |x: f64, y: f64| {
            let i = (((x - minx) / cell) as usize).min(nx - 1);
            let j = (((y - miny) / cell) as usize).min(ny - 1);
            (i, j)
        };
        let mut counts = vec![0u32; nx * ny + 1];
        let each = |visit: &mut dyn FnMut(usize, u32, u32)| {
            for (pi, p) in pieces.iter().enumerate() {
                for k in 0..p.segment_count() {
                    let (a, b) = p.segment(k);
                    let (i0, j0) = cell_of(a[0].min(b[0]), a[1].min(b[1]));
                    let (i1, j1) = cell_of(a[0].max(b[0]), a[1].max(b[1]));
                    for j in j0..=j1 {
                        for i in i0..=i1 {
                            visit(j * nx + i, pi as u32, k as u32);
                        }
                    }
                }
            }
        };
        each(&mut |c, _, _| counts[c + 1] += 1);
        for c in 1..counts.len() {
            counts[c] += counts[c - 1];
        }
        let start = counts.clone();
        let mut fill = counts;
        let mut items = vec![(0u32, 0u32); *start.last().unwrap_or(&0) as usize];
        each(&mut |c, pi, k| {
            items[fill[c] as usize] = (pi, k);
            fill[c] += 1;
        });
        Self {
            x0: minx,
            y0: miny,
            cell,
            nx,
            ny,
            start,
            items,
        }
    }

    fn nearest(&self, pieces: &[Piece], x: f64, y: f64) -> (f64, usize) {
        let (d, piece, _) = self.nearest_segment(pieces, x, y);
        (d, piece)
    }

    /// [`Self::nearest`] with the nearest segment's index in its piece (`usize::MAX` when
    /// the nearest is an isolated vertex).
    fn nearest_segment(&self, pieces: &[Piece], x: f64, y: f64) -> (f64, usize, usize) {
        let mut segment = usize::MAX;
        let mut best = (f64::INFINITY, usize::MAX);
        if self.nx == 0 {
            // No segments: only isolated vertices, if any.
            for (pi, p) in pieces.iter().enumerate() {
                for q in &p.points {
                    let d = (x - q[0]).hypot(y - q[1]);
                    if d < best.0 {
                        best = (d, pi);
                    }
                }
            }
            return (best.0, best.1, segment);
        }
        let fi = ((x - self.x0) / self.cell).floor();
        let fj = ((y - self.y0) / self.cell).floor();
        let ci = fi.clamp(0.0, (self.nx - 1) as f64) as isize;
        let cj = fj.clamp(0.0, (self.ny - 1) as f64) as isize;
        // Distance from the query to the grid box: every cell is at least this far away.
        let gx = (self.x0 - x)
            .max(x - (self.x0 + self.nx as f64 * self.cell))
            .max(0.0);
        let gy = (self.y0 - y)
            .max(y - (self.y0 + self.ny as f64 * self.cell))
            .max(0.0);
        let outside = gx.hypot(gy);
        let max_ring = self.nx.max(self.ny) as isize;
        let mut best2 = f64::INFINITY;
        for r in 0..=max_ring {
            let (lo_i, hi_i, lo_j, hi_j) = (ci - r, ci + r, cj - r, cj + r);
            for j in lo_j..=hi_j {
                if j < 0 || j >= self.ny as isize {
                    continue;
                }
                let on_row_edge = j == lo_j || j == hi_j;
                let mut i = lo_i;
                while i <= hi_i {
                    if i >= 0 && i < self.nx as isize {
                        let c = j as usize * self.nx + i as usize;
                        for &(pi, k) in
                            &self.items[self.start[c] as usize..self.start[c + 1] as usize]
                        {
                            let (a, b) = pieces[pi as usize].segment(k as usize);
                            let d2 = seg_dist2(x, y, a, b);
                            if d2 < best2 {
                                best2 = d2;
                                best.1 = pi as usize;
                                segment = k as usize;
                            }
                        }
                    }
                    // Interior of the ring was visited earlier: only walk its border.
                    i = if on_row_edge || i == hi_i {
                        i + 1
                    } else {
                        hi_i
                    };
                }
            }
            // Cells outside ring r are at least r cells away (beyond the query's own cell),
            // and at least `outside` away in any case.
            let bound = (r as f64 * self.cell).max(outside);
            if best2.is_finite() && best2.sqrt() <= bound {
                break;
            }
        }
        best.0 = best2.sqrt();
        (best.0, best.1, segment)
    }
}

fn seg_dist2(x: f64, y: f64, a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let (px, py) = (x - a[0], y - a[1]);
    let l2 = ex * ex + ey * ey;
    let t = if l2 > 0.0 {
        ((px * ex + py * ey) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (px - t * ex, py - t * ey);
    dx * dx + dy * dy
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::implicit::Constraint;
    use std::f64::consts::TAU;

    fn circle_fn(cx: f64, cy: f64, r: f64, n: usize) -> Vec<Constraint> {
        let mut c: Vec<Constraint> = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * TAU;
                Constraint::new(cx + r * a.cos(), cy + r * a.sin(), 0.0)
            })
            .collect();
        c.push(Constraint::new(cx, cy, -r));
        c
    }

    #[test]
    fn circle_contour_is_one_closed_piece_of_length_two_pi_r() {
        let r = 3.0;
        let (f, _) = ImplicitFunction::fit(&circle_fn(0.5, -0.25, r, 24)).unwrap();
        let c = ZeroContour::extract(&f, Bounds::square(6.0), 0.05);
        assert_eq!(c.pieces.len(), 1);
        assert!(c.pieces[0].closed);
        let rel = (c.length() - TAU * r).abs() / (TAU * r);
        assert!(rel < 0.005, "length {} vs {}", c.length(), TAU * r);
    }

    #[test]
    fn distances_to_a_circle_contour_match_the_radial_gap() {
        let r = 2.0;
        let (f, _) = ImplicitFunction::fit(&circle_fn(0.0, 0.0, r, 32)).unwrap();
        let c = ZeroContour::extract(&f, Bounds::square(5.0), 0.04);
        for k in 0..200 {
            let a = k as f64 * 0.731;
            let rho = 0.1 + 0.03 * k as f64;
            let (x, y) = (rho * a.cos(), rho * a.sin());
            let (d, piece) = c.distance(x, y);
            assert_eq!(piece, 0);
            // 32 points on a circle: the interpolant's zero is within a few mm of radius r.
            assert!((d - (r - rho).abs()).abs() < 5e-3, "at rho {rho}: {d}");
        }
        // Far outside the contour's own box.
        let (d, _) = c.distance(40.0, 0.0);
        assert!((d - 38.0).abs() < 5e-3);
    }

    #[test]
    fn two_ellipse_function_gives_two_pieces() {
        let mut cons = Vec::new();
        for cy in [2.5, -2.5] {
            for i in 0..8 {
                let a = i as f64 / 8.0 * TAU;
                cons.push(Constraint::new(1.2 * a.cos(), cy + 0.7 * a.sin(), 0.0));
            }
            cons.push(Constraint::new(0.0, cy, -0.7));
        }
        let (f, _) = ImplicitFunction::fit(&cons).unwrap();
        let c = ZeroContour::extract(&f, Bounds::square(6.0), 0.03);
        assert_eq!(c.pieces.len(), 2);
        assert!(c.pieces.iter().all(|p| p.closed));
    }

    #[test]
    fn a_contour_leaving_the_bounds_is_open() {
        // The half-plane x = 0.3 crosses the whole box.
        let f = ImplicitFunction::affine(-0.3, 1.0, 0.0);
        let c = ZeroContour::extract(&f, Bounds::square(1.0), 0.1);
        assert_eq!(c.pieces.len(), 1);
        assert!(!c.pieces[0].closed);
        assert!((c.length() - 2.0).abs() < 1e-9);
        assert!(
            c.pieces[0]
                .points
                .iter()
                .all(|p| (p[0] - 0.3).abs() < 1e-12)
        );
    }

    #[test]
    fn sample_along_spaces_points_by_arc_length() {
        let f = ImplicitFunction::affine(-0.3, 1.0, 0.0);
        let c = ZeroContour::extract(&f, Bounds::square(1.0), 0.1);
        let s = c.sample_along(0.25);
        // 0, 0.25, …, 1.75 m along the 2 m line: the far end is not a multiple past the start.
        assert_eq!(s.len(), 8);
    }

    #[test]
    fn samples_along_a_contour_of_any_length_stay_bounded() {
        // A line across an arena of 3.5e16 m: at 5 cm, 1.4e18 points without the bound.
        let f = ImplicitFunction::affine(-0.3, 1.0, 0.0);
        let c = ZeroContour::extract(&f, Bounds::square(3.5e16), 1e15);
        assert!(c.length() > 1e16);
        let s = c.sample_along(0.05);
        assert!(
            !s.is_empty() && s.len() <= MAX_SAMPLES_ALONG + c.pieces.len() + 1,
            "{}",
            s.len()
        );
    }

    #[test]
    fn bad_bounds_or_resolution_give_an_empty_contour() {
        let f = ImplicitFunction::affine(0.0, 1.0, 0.0);
        assert!(ZeroContour::extract(&f, Bounds::square(1.0), 0.0).is_empty());
        assert!(ZeroContour::extract(&f, Bounds::square(1.0), f64::NAN).is_empty());
        let bad = Bounds {
            min_x: 1.0,
            min_y: 0.0,
            max_x: 0.0,
            max_y: 1.0,
        };
        assert!(ZeroContour::extract(&f, bad, 0.1).is_empty());
        assert_eq!(
            ZeroContour::extract(&f, bad, 0.1).distance(0.0, 0.0).0,
            f64::INFINITY
        );
    }
}
