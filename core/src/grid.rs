//! A uniform-grid spatial index for fixed-radius neighbour queries: O(N) to build (a counting
//! sort into cells), O(1) expected per query at bounded density, and no allocation once its
//! buffers have grown to the robot count.

/// The writes of [`UniformGrid::par_for_each_indexed`]'s visitors go through it (each robot is
/// visited once, so each writes only its own elements).
pub use crate::disjoint::DisjointSlice;

/// The dense layout (an array over every cell of the bounding box) is used while it has at
/// most this many cells per robot; a swarm spread thinner gets the sparse layout (occupied
/// cells only), so memory stays O(N) however far apart robots are, and the cell stays the
/// query radius.
const MAX_CELLS_PER_ROBOT: usize = 4;

/// Uniform grid over robot positions.
#[derive(Debug, Clone, Default)]
pub struct UniformGrid {
    cell: f64,
    min_x: f64,
    min_y: f64,
    nx: usize,
    ny: usize,
    /// `cell_start[c]..cell_start[c+1]` indexes `items` (and `sx`, `sy`) for cell c.
    cell_start: Vec<u32>,
    items: Vec<u32>,
    /// Positions copied in cell order at rebuild: a query streams through contiguous memory
    /// instead of gathering `xs[j]` from all over the robot arrays (the difference grows with
    /// N, once the arrays no longer fit in cache).
    sx: Vec<f64>,
    sy: Vec<f64>,
    cell_of: Vec<u32>,
    cursor: Vec<u32>,
    /// Sparse layout (see [`UniformGrid::rebuild`]): the occupied cells' keys `cy·nx + cx`,
    /// ascending, and `key_start[c]..key_start[c+1]` indexing `items` for the c-th of them.
    sparse: bool,
    keys: Vec<u64>,
    key_start: Vec<u32>,
    /// Radix-sort buffers (key, robot) of the sparse layout.
    sort_keys: [Vec<u64>; 2],
    sort_items: [Vec<u32>; 2],
}

/// Key bits a sparse grid may use: cells beyond 2^60 mean a swarm spread over more than
/// 10^18 cells, where growing the cell is the only sane answer.
const MAX_KEY_BITS: u32 = 60;

/// Radix of the sparse layout's sort: 2^11 buckets keep the histogram in L1.
const RADIX_BITS: u32 = 11;

/// (min x, min y, max x, max y) of nothing: the identity of [`merge_boxes`].
const EMPTY_BOX: [f64; 4] = [
    f64::INFINITY,
    f64::INFINITY,
    f64::NEG_INFINITY,
    f64::NEG_INFINITY,
];

fn merge_boxes(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0].min(b[0]),
        a[1].min(b[1]),
        a[2].max(b[2]),
        a[3].max(b[3]),
    ]
}

/// The box around the active robots with finite positions. Branch-free over lanes of eight
/// accumulators (a left-out robot contributes the empty box), so the compiler vectorises it;
/// min and max are exact, so the result is the same as any other order's.
fn bounding_box(xs: &[f64], ys: &[f64], active: &[bool]) -> [f64; 4] {
    const W: usize = 8;
    let (mut lx, mut ly) = ([f64::INFINITY; W], [f64::INFINITY; W]);
    let (mut hx, mut hy) = ([f64::NEG_INFINITY; W], [f64::NEG_INFINITY; W]);
    let n = xs.len().min(ys.len()).min(active.len());
    let whole = n - n % W;
    let mut lane = |l: usize, i: usize| {
        let (x, y) = (xs[i], ys[i]);
        let ok = active[i] & x.is_finite() & y.is_finite();
        let (x0, y0) = if ok {
            (x, y)
        } else {
            (f64::INFINITY, f64::INFINITY)
        };
        let (x1, y1) = if ok {
            (x, y)
        } else {
            (f64::NEG_INFINITY, f64::NEG_INFINITY)
        };
        // `a < b ? a : b` rather than `f64::min`: no NaN can reach here, and this form is
        // the processor's own min instruction.
        lx[l] = if x0 < lx[l] { x0 } else { lx[l] };
        ly[l] = if y0 < ly[l] { y0 } else { ly[l] };
        hx[l] = if x1 > hx[l] { x1 } else { hx[l] };
        hy[l] = if y1 > hy[l] { y1 } else { hy[l] };
    };
    for base in (0..whole).step_by(W) {
        for l in 0..W {
            lane(l, base + l);
        }
    }
    for i in whole..n {
        lane(0, i);
    }
    (0..W)
        .map(|l| [lx[l], ly[l], hx[l], hy[l]])
        .fold(EMPTY_BOX, merge_boxes)
}

/// Each robot's cell `cy·nx + cx` in the dense layout, `u32::MAX` for a robot left out
/// (inactive or not finite). The same arithmetic as [`UniformGrid::cell_index`], in a
/// branch-free loop the compiler vectorises: the offsets are converted through `i32`, which
/// the dense layout's cell counts fit (at most `MAX_CELLS_PER_ROBOT` per robot) and which
/// has a packed conversion on every x86-64, where `usize` has none before AVX-512. (The
/// property test below also runs it on a sparse layout's geometry, whose cells it fits.)
fn dense_cells(
    out: &mut [u32],
    xs: &[f64],
    ys: &[f64],
    active: &[bool],
    (min_x, min_y, cell, nx, ny): (f64, f64, f64, usize, usize),
) {
    let (mx, my) = ((nx - 1) as f64, (ny - 1) as f64);
    let nx = nx as u32;
    // trunc(t) clamped to [0, max], as `cell_coords` computes it: the clamp in f64 first (NaN
    // fails both tests and becomes 0), so the conversion needs no saturation and is the
    // packed truncating instruction every x86-64 has.
    let index = |t: f64, max: f64| {
        let t = if t > max { max } else { t };
        let t = if t >= 0.0 { t } else { 0.0 };
        // SAFETY: t is finite and in [0, max], and max < 2^31 (dense cell counts are).
        unsafe { t.to_int_unchecked::<i32>() as u32 }
    };
    for (((o, &x), &y), &a) in out.iter_mut().zip(xs).zip(ys).zip(active) {
        let ok = a & x.is_finite() & y.is_finite();
        let cx = index((x - min_x) / cell, mx);
        let cy = index((y - min_y) / cell, my);
        *o = if ok { cy * nx + cx } else { u32::MAX };
    }
}

/// `out[i] = f(i)` for every i, in parallel chunks of `chunk` once there is more than one.
fn fill_per_robot<T: Send>(out: &mut [T], chunk: usize, f: impl Fn(usize) -> T + Sync) {
    use rayon::prelude::*;
    if out.len() >= chunk {
        out.par_chunks_mut(chunk).enumerate().for_each(|(c, o)| {
            for (k, slot) in o.iter_mut().enumerate() {
                *slot = f(c * chunk + k);
            }
        });
    } else {
        for (i, slot) in out.iter_mut().enumerate() {
            *slot = f(i);
        }
    }
}

impl UniformGrid {
    /// A grid for queries of radius up to `radius` (m).
    pub fn new(radius: f64) -> Self {
        Self {
            cell: radius,
            ..Self::default()
        }
    }

    /// The largest radius a query may use.
    pub fn radius(&self) -> f64 {
        self.cell
    }

    /// Sets the largest query radius (takes effect at the next rebuild).
    pub fn set_radius(&mut self, radius: f64) {
        self.cell = radius;
    }

    /// Re-indexes the active positions. Inactive or non-finite positions are left out.
    pub fn rebuild(&mut self, radius: f64, xs: &[f64], ys: &[f64], active: &[bool]) {
        let budget = (MAX_CELLS_PER_ROBOT * xs.len()).max(16);
        self.rebuild_within(radius, xs, ys, active, budget)
    }

    /// [`Self::rebuild`] with the dense layout allowed up to `budget` cells.
    fn rebuild_within(
        &mut self,
        radius: f64,
        xs: &[f64],
        ys: &[f64],
        active: &[bool],
        budget: usize,
    ) {
        use rayon::prelude::*;
        let n = xs.len();
        // The bounding box and each robot's cell are per-robot work: in parallel above
        // PAR_MIN robots (min/max are exact, so the box is the same in any order). Below it
        // the loops take tens of microseconds, less than waking a sleeping pool thread costs.
        // The counting sort that follows is serial and in index order: deterministic.
        const PAR_MIN: usize = 1 << 16;
        let [mut minx, mut miny, mut maxx, mut maxy] = if n >= PAR_MIN {
            (0..n.div_ceil(PAR_MIN))
                .into_par_iter()
                .map(|c| {
                    let r = c * PAR_MIN..((c + 1) * PAR_MIN).min(n);
                    bounding_box(&xs[r.clone()], &ys[r.clone()], &active[r])
                })
                .reduce(|| EMPTY_BOX, merge_boxes)
        } else {
            bounding_box(xs, ys, active)
        };
        let mut cell = radius.max(1e-9);
        if minx > maxx {
            (minx, miny, maxx, maxy) = (0.0, 0.0, 0.0, 0.0);
        }
        let budget = budget as f64;
        let (w, h) = (maxx - minx, maxy - miny);
        let cells_for = |cell: f64| ((w / cell).floor() + 1.0) * ((h / cell).floor() + 1.0);
        // A dense array of cells while it fits the budget; beyond it (a swarm spread thin,
        // such as robots gathered along a curve kilometres long) only the occupied cells are
        // kept, sorted by key, so the cell stays the query radius and a query still looks at
        // a handful of robots instead of the thousands a grown cell would hold.
        self.sparse = cells_for(cell) > budget;
        while cells_for(cell) > (1u64 << MAX_KEY_BITS) as f64 {
            cell *= 2.0;
        }
        self.cell = cell;
        self.min_x = minx;
        self.min_y = miny;
        self.nx = (w / cell) as usize + 1;
        self.ny = (h / cell) as usize + 1;
        let cells = if self.sparse { 0 } else { self.nx * self.ny };
        self.cell_start.clear();
        self.cell_start.resize(cells + 1, 0);
        // Each robot's cell (its key in the sparse layout), in parallel chunks; `MAX` marks a
        // robot left out.
        if self.sparse {
            let cell = |this: &Self, i: usize| {
                (active[i] && xs[i].is_finite() && ys[i].is_finite())
                    .then(|| this.cell_index(xs[i], ys[i]))
            };
            let mut key_of = std::mem::take(&mut self.sort_keys[0]);
            key_of.resize(n, u64::MAX);
            fill_per_robot(&mut key_of, PAR_MIN, |i| {
                cell(self, i).map_or(u64::MAX, |c| c as u64)
            });
            self.sort_keys[0] = key_of;
        } else {
            let mut cell_of = std::mem::take(&mut self.cell_of);
            cell_of.resize(n, u32::MAX);
            let geometry = (self.min_x, self.min_y, self.cell, self.nx, self.ny);
            if n >= PAR_MIN {
                cell_of
                    .par_chunks_mut(PAR_MIN)
                    .enumerate()
                    .for_each(|(c, out)| {
                        let r = c * PAR_MIN..c * PAR_MIN + out.len();
                        dense_cells(out, &xs[r.clone()], &ys[r.clone()], &active[r], geometry)
                    });
            } else {
                dense_cells(&mut cell_of, xs, ys, active, geometry);
            }
            self.cell_of = cell_of;
        }
        if self.sparse {
            self.rebuild_sparse(xs, ys);
            return;
        }
        self.keys.clear();
        self.key_start.clear();
        // On local slices: the loops index five arrays at random, and slices (one bounds
        // check each, no header reloads) are what keeps that cheap.
        let cell_start = &mut self.cell_start[..];
        for &c in &self.cell_of {
            if c != u32::MAX {
                cell_start[c as usize + 1] += 1;
            }
        }
        // The running sum in a register: `start[c + 1] += start[c]` waits on a store to be
        // forwarded at every cell.
        let mut sum = 0;
        for s in cell_start.iter_mut() {
            sum += *s;
            *s = sum;
        }
        let total = cell_start[cells] as usize;
        self.items.resize(total, 0);
        self.sx.resize(total, 0.0);
        self.sy.resize(total, 0.0);
        // Fill in index order so each cell lists robots in ascending index: deterministic.
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.cell_start);
        let (cursor, items) = (&mut self.cursor[..], &mut self.items[..]);
        let (sx, sy) = (&mut self.sx[..], &mut self.sy[..]);
        for (i, ((&c, &x), &y)) in self.cell_of.iter().zip(xs).zip(ys).enumerate() {
            if c != u32::MAX {
                let slot = &mut cursor[c as usize];
                let k = *slot as usize;
                (items[k], sx[k], sy[k]) = (i as u32, x, y);
                *slot += 1;
            }
        }
    }

    /// The sparse layout from the keys in `sort_keys[0]` (robot order, `u64::MAX` for robots
    /// left out): a stable least-significant-digit radix sort by key, so that robots come in
    /// exactly the order the dense layout would list them (cells row by row, ascending index
    /// within a cell), then the run of each occupied cell.
    fn rebuild_sparse(&mut self, xs: &[f64], ys: &[f64]) {
        let [k0, k1] = &mut self.sort_keys;
        let [i0, i1] = &mut self.sort_items;
        // Keep the robots that are in, in index order.
        i0.clear();
        let mut m = 0;
        for i in 0..k0.len() {
            if k0[i] != u64::MAX {
                k0[m] = k0[i];
                i0.push(i as u32);
                m += 1;
            }
        }
        k0.truncate(m);
        k1.resize(m, 0);
        i1.resize(m, 0);
        let max_key = (self.nx as u64) * (self.ny as u64) - 1;
        let bits = 64 - max_key.leading_zeros();
        let buckets = 1usize << RADIX_BITS;
        let mut hist = [0u32; 1 << RADIX_BITS];
        for pass in 0..bits.div_ceil(RADIX_BITS) {
            let shift = pass * RADIX_BITS;
            let digit = |k: u64| ((k >> shift) as usize) & (buckets - 1);
            hist.fill(0);
            for &k in k0.iter() {
                hist[digit(k)] += 1;
            }
            let mut sum = 0;
            for h in hist.iter_mut() {
                (*h, sum) = (sum, sum + *h);
            }
            for j in 0..m {
                let d = digit(k0[j]);
                let to = hist[d] as usize;
                hist[d] += 1;
                k1[to] = k0[j];
                i1[to] = i0[j];
            }
            std::mem::swap(k0, k1);
            std::mem::swap(i0, i1);
        }
        self.items.clear();
        self.items.extend_from_slice(i0);
        self.sx.clear();
        self.sx.extend(i0.iter().map(|&i| xs[i as usize]));
        self.sy.clear();
        self.sy.extend(i0.iter().map(|&i| ys[i as usize]));
        self.keys.clear();
        self.key_start.clear();
        for (j, &k) in k0.iter().enumerate() {
            if self.keys.last() != Some(&k) {
                self.keys.push(k);
                self.key_start.push(j as u32);
            }
        }
        self.key_start.push(m as u32);
    }

    fn cell_coords(&self, x: f64, y: f64) -> (usize, usize) {
        // `as usize` truncates toward zero and saturates (negatives and NaN to 0), which for
        // the non-negative offsets of indexed points is `floor`, without a libm call.
        let cx = (((x - self.min_x) / self.cell) as usize).min(self.nx - 1);
        let cy = (((y - self.min_y) / self.cell) as usize).min(self.ny - 1);
        (cx, cy)
    }

    fn cell_index(&self, x: f64, y: f64) -> usize {
        let (cx, cy) = self.cell_coords(x, y);
        cy * self.nx + cx
    }

    /// Calls `visit(j, dx, dy, d²)` for every indexed robot j with `d² < radius²` around
    /// (x, y), where (dx, dy) is robot j's position (as of the last [`Self::rebuild`]) minus
    /// (x, y). `radius` must not exceed the radius the grid was built for. Robots come cell
    /// by cell (rows of cells bottom to top), in ascending index within a cell.
    #[inline]
    pub fn for_each_within(
        &self,
        x: f64,
        y: f64,
        radius: f64,
        visit: impl FnMut(usize, f64, f64, f64),
    ) {
        if self.nx == 0 || !(x.is_finite() && y.is_finite()) {
            return;
        }
        debug_assert!(radius <= self.cell * (1.0 + 1e-12));
        let (cx, cy) = self.cell_coords(x, y);
        self.neighbourhood(cx, cy)
            .for_each_within(x, y, radius, visit);
    }

    /// The 3×3 block of cells around cell (`cx`, `cy`), one run of the cell-ordered arrays
    /// per row of cells.
    fn neighbourhood(&self, cx: usize, cy: usize) -> Neighbourhood<'_> {
        let (x0, x1) = (cx.saturating_sub(1), (cx + 1).min(self.nx - 1));
        let (y0, y1) = (cy.saturating_sub(1), (cy + 1).min(self.ny - 1));
        let mut nb = Neighbourhood {
            grid: self,
            runs: [(0, 0); 3],
            count: 0,
        };
        for gy in y0..=y1 {
            let row = gy * self.nx;
            let run = if self.sparse {
                let (lo, hi) = ((row + x0) as u64, (row + x1) as u64);
                let s = self.keys.partition_point(|&k| k < lo);
                self.sparse_run(s, hi)
            } else {
                (self.cell_start[row + x0], self.cell_start[row + x1 + 1])
            };
            nb.runs[nb.count] = run;
            nb.count += 1;
        }
        nb
    }

    /// The run of robots in the occupied cells `keys[s..]` with key at most `hi` (at most
    /// three cells: the callers' rows are three cells wide).
    #[inline]
    fn sparse_run(&self, s: usize, hi: u64) -> (u32, u32) {
        let mut e = s;
        while e < self.keys.len() && self.keys[e] <= hi {
            e += 1;
        }
        if s == e {
            (0, 0)
        } else {
            (self.key_start[s], self.key_start[e])
        }
    }
}
/// Fills `out_dx/out_dy/out_d2` (capacity K) with the K nearest neighbours of robot `i`
/// within `radius` (excluding itself), nearest first; returns how many. Ties keep index order.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn k_nearest(
    grid: &UniformGrid,
    xs: &[f64],
    ys: &[f64],
    i: usize,
    radius: f64,
    out_dx: &mut [f64],
    out_dy: &mut [f64],
    out_d2: &mut [f64],
) -> usize {
    k_nearest_with(
        grid,
        xs,
        ys,
        i,
        radius,
        out_dx,
        out_dy,
        out_d2,
        |_, _, _, _| {},
    )
}

/// [`k_nearest`] that also hands every robot within `radius` (itself included) to
/// `also(j, dx, dy, d²)`, as [`k_nearest_in_with`] does for a neighbourhood.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn k_nearest_with(
    grid: &UniformGrid,
    xs: &[f64],
    ys: &[f64],
    i: usize,
    radius: f64,
    out_dx: &mut [f64],
    out_dy: &mut [f64],
    out_d2: &mut [f64],
    mut also: impl FnMut(usize, f64, f64, f64),
) -> usize {
    let k = out_dx.len();
    let mut count = 0usize;
    grid.for_each_within(xs[i], ys[i], radius, |j, dx, dy, d2| {
        also(j, dx, dy, d2);
        insert_nearest(j, i, dx, dy, d2, k, &mut count, out_dx, out_dy, out_d2)
    });
    count
}

/// The 3×3 block of cells around one cell, as (at most) three contiguous runs of the grid's
/// cell-ordered arrays: every robot in the centre cell shares it, so it is computed once per
/// cell rather than once per robot.
#[derive(Debug, Clone, Copy)]
pub struct Neighbourhood<'a> {
    grid: &'a UniformGrid,
    runs: [(u32, u32); 3],
    count: usize,
}

impl Neighbourhood<'_> {
    /// As [`UniformGrid::for_each_within`], for a point in this neighbourhood's centre cell:
    /// the same robots in the same order.
    #[inline]
    pub fn for_each_within(
        &self,
        x: f64,
        y: f64,
        radius: f64,
        mut visit: impl FnMut(usize, f64, f64, f64),
    ) {
        let r2 = radius * radius;
        let g = self.grid;
        for &(s, e) in &self.runs[..self.count] {
            let (s, e) = (s as usize, e as usize);
            let (items, sx, sy) = (&g.items[s..e], &g.sx[s..e], &g.sy[s..e]);
            for k in 0..items.len() {
                let dx = sx[k] - x;
                let dy = sy[k] - y;
                let d2 = dx * dx + dy * dy;
                if d2 < r2 {
                    visit(items[k] as usize, dx, dy, d2);
                }
            }
        }
    }
}

impl UniformGrid {
    /// Calls `visit(i, x, y, neighbourhood)` once for every indexed robot `i` at (x, y), cell
    /// by cell, rows of cells in parallel on the rayon pool. Visiting in cell order keeps the
    /// neighbourhood's memory hot across the robots of a cell, which a loop in robot-index
    /// order (random in space) cannot; `visit` must only touch robot `i`'s own outputs, so the
    /// result is the same for any number of threads.
    pub fn par_for_each_indexed<F>(&self, visit: F)
    where
        F: Fn(usize, f64, f64, &Neighbourhood<'_>) + Sync + Send,
    {
        use rayon::prelude::*;
        if self.nx == 0 || self.items.is_empty() {
            return;
        }
        if self.sparse {
            return self.par_for_each_indexed_sparse(visit);
        }
        let (nx, ny) = (self.nx, self.ny);
        (0..ny).into_par_iter().for_each(|cy| {
            for cx in 0..nx {
                let c = cy * nx + cx;
                let (s, e) = (self.cell_start[c] as usize, self.cell_start[c + 1] as usize);
                if s == e {
                    continue;
                }
                let nb = self.neighbourhood(cx, cy);
                for k in s..e {
                    visit(self.items[k] as usize, self.sx[k], self.sy[k], &nb);
                }
            }
        });
    }

    /// [`Self::par_for_each_indexed`] over the sparse layout, chunks of occupied cells in
    /// parallel. Within a chunk the rows above and below are found by two cursors that only
    /// move forward (the cells come in key order, and so do their neighbours' rows), so a
    /// cell's neighbourhood costs O(1) amortised rather than a search per row.
    fn par_for_each_indexed_sparse<F>(&self, visit: F)
    where
        F: Fn(usize, f64, f64, &Neighbourhood<'_>) + Sync + Send,
    {
        use rayon::prelude::*;
        const CELLS_PER_TASK: usize = 512;
        let nx = self.nx as u64;
        let keys = &self.keys;
        keys.par_chunks(CELLS_PER_TASK)
            .enumerate()
            .for_each(|(t, chunk)| {
                let first = t * CELLS_PER_TASK;
                let (mut below, mut above) = (usize::MAX, usize::MAX);
                for (o, &key) in chunk.iter().enumerate() {
                    let c = first + o;
                    let (cx, cy) = (key % nx, key / nx);
                    let (x0, x1) = (cx.saturating_sub(1), (cx + 1).min(nx - 1));
                    let mut nb = Neighbourhood {
                        grid: self,
                        runs: [(0, 0); 3],
                        count: 0,
                    };
                    let row = |cursor: &mut usize, gy: u64| {
                        let (lo, hi) = (gy * nx + x0, gy * nx + x1);
                        if *cursor == usize::MAX {
                            *cursor = keys.partition_point(|&k| k < lo);
                        }
                        while *cursor < keys.len() && keys[*cursor] < lo {
                            *cursor += 1;
                        }
                        self.sparse_run(*cursor, hi)
                    };
                    if cy > 0 {
                        nb.runs[nb.count] = row(&mut below, cy - 1);
                        nb.count += 1;
                    }
                    // The centre row: this cell and its occupied neighbours left and right.
                    let s = if cx > 0 && c > 0 && keys[c - 1] == key - 1 {
                        c - 1
                    } else {
                        c
                    };
                    nb.runs[nb.count] = self.sparse_run(s, cy * nx + x1);
                    nb.count += 1;
                    if cy + 1 < self.ny as u64 {
                        nb.runs[nb.count] = row(&mut above, cy + 1);
                        nb.count += 1;
                    }
                    let (s, e) = (self.key_start[c] as usize, self.key_start[c + 1] as usize);
                    for k in s..e {
                        visit(self.items[k] as usize, self.sx[k], self.sy[k], &nb);
                    }
                }
            });
    }
}

/// [`k_nearest`] for robot `i` at (x, y) inside its cell's [`Neighbourhood`]: the same result.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn k_nearest_in(
    nb: &Neighbourhood<'_>,
    i: usize,
    x: f64,
    y: f64,
    radius: f64,
    out_dx: &mut [f64],
    out_dy: &mut [f64],
    out_d2: &mut [f64],
) -> usize {
    k_nearest_in_with(nb, i, x, y, radius, out_dx, out_dy, out_d2, |_, _, _, _| {})
}

/// [`k_nearest_in`] that also hands every robot within `radius` (itself included) to
/// `also(j, dx, dy, d²)`, so one walk of the neighbourhood can serve a second query of a
/// smaller radius (the point-mass plant's contacts ride on the sensing walk this way).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn k_nearest_in_with(
    nb: &Neighbourhood<'_>,
    i: usize,
    x: f64,
    y: f64,
    radius: f64,
    out_dx: &mut [f64],
    out_dy: &mut [f64],
    out_d2: &mut [f64],
    mut also: impl FnMut(usize, f64, f64, f64),
) -> usize {
    let k = out_dx.len();
    let mut count = 0usize;
    nb.for_each_within(x, y, radius, |j, dx, dy, d2| {
        also(j, dx, dy, d2);
        insert_nearest(j, i, dx, dy, d2, k, &mut count, out_dx, out_dy, out_d2)
    });
    count
}

/// One candidate into a sorted list of at most `k` nearest (ties keep arrival order).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn insert_nearest(
    j: usize,
    i: usize,
    dx: f64,
    dy: f64,
    d2: f64,
    k: usize,
    count: &mut usize,
    out_dx: &mut [f64],
    out_dy: &mut [f64],
    out_d2: &mut [f64],
) {
    if j == i || k == 0 {
        return;
    }
    if *count == k && d2 >= out_d2[k - 1] {
        return;
    }
    let mut p = if *count < k { *count } else { k - 1 };
    while p > 0 && out_d2[p - 1] > d2 {
        out_d2[p] = out_d2[p - 1];
        out_dx[p] = out_dx[p - 1];
        out_dy[p] = out_dy[p - 1];
        p -= 1;
    }
    out_d2[p] = d2;
    out_dx[p] = dx;
    out_dy[p] = dy;
    if *count < k {
        *count += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn grid_finds_exactly_what_brute_force_finds() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let n = 500;
        let xs: Vec<f64> = (0..n).map(|_| rng.random_range(-10.0..10.0)).collect();
        let ys: Vec<f64> = (0..n).map(|_| rng.random_range(-10.0..10.0)).collect();
        let mut active = vec![true; n];
        active[3] = false;
        let mut g = UniformGrid::new(1.0);
        g.rebuild(1.0, &xs, &ys, &active);
        for i in 0..n {
            let mut got = Vec::new();
            g.for_each_within(xs[i], ys[i], 1.0, |j, _, _, _| got.push(j));
            got.sort();
            let want: Vec<usize> = (0..n)
                .filter(|&j| active[j] && (xs[j] - xs[i]).powi(2) + (ys[j] - ys[i]).powi(2) < 1.0)
                .collect();
            assert_eq!(got, want, "robot {i}");
        }
    }

    #[test]
    fn vectorised_box_and_cells_match_the_per_robot_formulas() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        // Lengths on and off the eight-lane blocks; inactive robots, NaN and infinite
        // coordinates (left out), and the extremes owned by a robot in the ragged tail.
        for n in [0, 1, 7, 8, 9, 61, 1000] {
            let mut xs: Vec<f64> = (0..n).map(|_| rng.random_range(-30.0..40.0)).collect();
            let mut ys: Vec<f64> = (0..n).map(|_| rng.random_range(-5.0..5.0)).collect();
            let mut active = vec![true; n];
            for i in (0..n).step_by(5) {
                active[i] = false;
            }
            if n > 8 {
                (xs[1], ys[2], xs[3]) = (f64::NAN, f64::INFINITY, f64::NEG_INFINITY);
                (xs[n - 1], ys[n - 1]) = (99.0, -99.0);
            }
            let left_out = |i: usize| !(active[i] && xs[i].is_finite() && ys[i].is_finite());
            let mut want = EMPTY_BOX;
            for i in (0..n).filter(|&i| !left_out(i)) {
                want = merge_boxes(want, [xs[i], ys[i], xs[i], ys[i]]);
            }
            assert_eq!(bounding_box(&xs, &ys, &active), want, "n = {n}");
            let mut g = UniformGrid::new(0.7);
            g.rebuild(0.7, &xs, &ys, &active);
            if n == 0 {
                continue;
            }
            // The rebuild's geometry, dense or sparse: either way the cells number < 2^32.
            let mut got = vec![0; n];
            dense_cells(
                &mut got,
                &xs,
                &ys,
                &active,
                (g.min_x, g.min_y, g.cell, g.nx, g.ny),
            );
            for i in 0..n {
                let want = if left_out(i) {
                    u32::MAX
                } else {
                    g.cell_index(xs[i], ys[i]) as u32
                };
                assert_eq!(got[i], want, "n = {n}, robot {i}");
            }
        }
    }

    #[test]
    fn cell_ordered_parallel_queries_match_per_robot_queries() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let n = 3000;
        let xs: Vec<f64> = (0..n).map(|_| rng.random_range(-20.0..20.0)).collect();
        let ys: Vec<f64> = (0..n).map(|_| rng.random_range(-20.0..20.0)).collect();
        let mut active = vec![true; n];
        active[7] = false;
        let mut g = UniformGrid::new(0.9);
        g.rebuild(0.9, &xs, &ys, &active);
        let k = 6;
        let mut want = vec![(0usize, [0.0; 6], [0.0; 6]); n];
        for i in 0..n {
            if active[i] {
                let (mut dx, mut dy, mut d2) = ([0.0; 6], [0.0; 6], [0.0; 6]);
                let c = k_nearest(&g, &xs, &ys, i, 0.9, &mut dx, &mut dy, &mut d2);
                want[i] = (c, dx, dy);
            }
        }
        let mut got = vec![(0usize, [0.0; 6], [0.0; 6]); n];
        let mut visits = vec![0u32; n];
        {
            let out = DisjointSlice::new(&mut got);
            let seen = DisjointSlice::new(&mut visits);
            g.par_for_each_indexed(|i, x, y, nb| {
                assert_eq!((x, y), (xs[i], ys[i]));
                let (mut dx, mut dy, mut d2) = ([0.0; 6], [0.0; 6], [0.0; 6]);
                let c = k_nearest_in(nb, i, x, y, 0.9, &mut dx, &mut dy, &mut d2[..k]);
                // SAFETY: each robot is visited once (counted below and checked).
                unsafe {
                    out.range_mut(i, 1)[0] = (c, dx, dy);
                    seen.range_mut(i, 1)[0] += 1;
                }
            });
        }
        for i in 0..n {
            assert_eq!(visits[i], u32::from(active[i]), "robot {i} visits");
        }
        // Bit for bit, ties included.
        assert_eq!(got, want);
    }

    #[test]
    fn k_nearest_is_sorted_and_truncated() {
        let xs = [0.0, 0.5, 0.1, 0.3, 0.2, 5.0];
        let ys = [0.0; 6];
        let mut g = UniformGrid::new(1.0);
        g.rebuild(1.0, &xs, &ys, &[true; 6]);
        let (mut dx, mut dy, mut d2) = ([0.0; 3], [0.0; 3], [0.0; 3]);
        let c = k_nearest(&g, &xs, &ys, 0, 1.0, &mut dx, &mut dy, &mut d2);
        assert_eq!(c, 3);
        assert_eq!(dx, [0.1, 0.2, 0.3]);
    }

    #[test]
    fn spread_out_robots_do_not_explode_the_grid() {
        let xs = [0.0, 1e6, -1e6];
        let ys = [0.0, 1e6, 3.0];
        let mut g = UniformGrid::new(0.5);
        g.rebuild(0.5, &xs, &ys, &[true; 3]);
        assert!(g.sparse);
        assert_eq!((g.keys.len(), g.items.len(), g.cell_start.len()), (3, 3, 1));
        assert_eq!(g.cell, 0.5, "the cell stays the query radius");
        let mut hits = 0;
        g.for_each_within(0.0, 0.0, 0.5, |_, _, _, _| hits += 1);
        assert_eq!(hits, 1);
        // Absurd spreads grow the cell rather than overflow the keys.
        let xs = [0.0, 1e300];
        g.rebuild(0.5, &xs, &[0.0, 1e300], &[true; 2]);
        assert!(g.nx as f64 * g.ny as f64 <= (1u64 << MAX_KEY_BITS) as f64);
        let mut hits = 0;
        g.for_each_within(1e300, 1e300, 0.5, |j, _, _, _| hits += j);
        assert_eq!(hits, 1);
    }

    /// Robots in clusters along a long thin curve (the sparse layout's case), with inactive
    /// and non-finite ones mixed in.
    fn strung_out(n: usize, seed: u64) -> (Vec<f64>, Vec<f64>, Vec<bool>) {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        let (mut xs, mut ys) = (Vec::new(), Vec::new());
        for i in 0..n {
            let a = i as f64 / n as f64 * std::f64::consts::TAU;
            xs.push(300.0 * a.cos() + rng.random_range(-1.0..1.0));
            ys.push(200.0 * a.sin() + rng.random_range(-1.0..1.0));
        }
        let mut active = vec![true; n];
        active[1] = false;
        xs[2] = f64::NAN;
        (xs, ys, active)
    }

    /// Everything a caller can observe of a grid: per robot, the neighbours within `r` in
    /// visiting order, by the per-point query and by the parallel cell-ordered walk.
    fn observe(g: &UniformGrid, xs: &[f64], ys: &[f64], r: f64) -> Vec<(Vec<usize>, Vec<usize>)> {
        let n = xs.len();
        let mut out = vec![(Vec::new(), Vec::new()); n];
        for i in 0..n {
            g.for_each_within(xs[i], ys[i], r, |j, _, _, _| out[i].0.push(j));
        }
        let mut walked = vec![Vec::new(); n];
        {
            let w = DisjointSlice::new(&mut walked);
            g.par_for_each_indexed(|i, x, y, nb| {
                // SAFETY: each robot is visited once.
                let mine = unsafe { &mut w.range_mut(i, 1)[0] };
                assert!(mine.is_empty(), "robot {i} visited twice");
                nb.for_each_within(x, y, r, |j, _, _, _| mine.push(j));
                mine.push(usize::MAX); // marks the visit, even with no neighbour
            });
        }
        for i in 0..n {
            walked[i].pop();
            out[i].1 = std::mem::take(&mut walked[i]);
        }
        out
    }

    #[test]
    fn sparse_and_dense_layouts_are_indistinguishable() {
        let (xs, ys, active) = strung_out(4000, 3);
        let (mut dense, mut sparse) = (UniformGrid::new(0.8), UniformGrid::new(0.8));
        dense.rebuild_within(0.8, &xs, &ys, &active, usize::MAX);
        sparse.rebuild_within(0.8, &xs, &ys, &active, 0);
        assert!(!dense.sparse && sparse.sparse);
        assert_eq!(dense.cell, sparse.cell);
        assert_eq!((&dense.items, &dense.sx), (&sparse.items, &sparse.sx));
        let (a, b) = (
            observe(&dense, &xs, &ys, 0.8),
            observe(&sparse, &xs, &ys, 0.8),
        );
        assert_eq!(a, b);
        // And what they find is exactly the brute-force answer.
        let mut found = 0;
        for i in 0..xs.len() {
            let mut got = a[i].0.clone();
            got.sort();
            let want: Vec<usize> = (0..xs.len())
                .filter(|&j| active[j] && (xs[j] - xs[i]).powi(2) + (ys[j] - ys[i]).powi(2) < 0.64)
                .collect();
            assert_eq!(got, want, "robot {i}");
            found += want.len();
            // The walk visits exactly the indexed robots, with the per-point query's answer.
            if active[i] && xs[i].is_finite() {
                assert_eq!(a[i].1, a[i].0, "robot {i}");
            }
        }
        assert!(found > 4000, "the test needs neighbours: {found}");
    }

    #[test]
    fn the_default_budget_picks_the_sparse_layout_for_a_long_thin_swarm() {
        let (xs, ys, active) = strung_out(2000, 5);
        let mut g = UniformGrid::new(0.8);
        g.rebuild(0.8, &xs, &ys, &active);
        assert!(
            g.sparse,
            "a 600 m × 400 m box for 2,000 robots exceeds 4 cells each"
        );
        assert_eq!(g.cell, 0.8);
        let (xs, ys) = (&xs[..50], &ys[..50]);
        let xs: Vec<f64> = xs.iter().map(|x| x * 1e-3).collect();
        let ys: Vec<f64> = ys.iter().map(|y| y * 1e-3).collect();
        g.rebuild(0.8, &xs, &ys, &active[..50]);
        assert!(!g.sparse);
    }
}
