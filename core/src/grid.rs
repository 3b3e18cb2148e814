//! A uniform-grid spatial index for fixed-radius neighbour queries: O(N) to build (a counting
//! sort into cells), O(1) expected per query at bounded density, and no allocation once its
//! buffers have grown to the robot count.

/// Cells on the longer side are capped so a few far-flung robots cannot blow up memory; the
/// cell side then grows, which keeps queries correct (a query looks at the 3×3 cells around a
/// point, and the radius never exceeds the cell side).
const MAX_CELLS_PER_ROBOT: usize = 4;

/// Uniform grid over robot positions.
#[derive(Debug, Clone, Default)]
pub struct UniformGrid {
    cell: f64,
    min_x: f64,
    min_y: f64,
    nx: usize,
    ny: usize,
    /// `cell_start[c]..cell_start[c+1]` indexes `items` for cell c.
    cell_start: Vec<u32>,
    items: Vec<u32>,
    cell_of: Vec<u32>,
    cursor: Vec<u32>,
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
        let n = xs.len();
        let (mut minx, mut miny, mut maxx, mut maxy) = (
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        );
        for i in 0..n {
            if active[i] && xs[i].is_finite() && ys[i].is_finite() {
                minx = minx.min(xs[i]);
                maxx = maxx.max(xs[i]);
                miny = miny.min(ys[i]);
                maxy = maxy.max(ys[i]);
            }
        }
        let mut cell = radius.max(1e-9);
        if minx > maxx {
            (minx, miny, maxx, maxy) = (0.0, 0.0, 0.0, 0.0);
        }
        let budget = (MAX_CELLS_PER_ROBOT * n).max(16) as f64;
        let (w, h) = (maxx - minx, maxy - miny);
        if (w / cell + 1.0) * (h / cell + 1.0) > budget {
            // Grow the cell so that the grid fits the budget.
            cell = cell.max(((w * h) / budget).sqrt()).max(w.max(h) / budget);
            while (w / cell + 1.0) * (h / cell + 1.0) > budget {
                cell *= 1.25;
            }
        }
        self.cell = cell;
        self.min_x = minx;
        self.min_y = miny;
        self.nx = (w / cell) as usize + 1;
        self.ny = (h / cell) as usize + 1;
        let cells = self.nx * self.ny;
        self.cell_start.clear();
        self.cell_start.resize(cells + 1, 0);
        self.cell_of.resize(n, u32::MAX);
        for i in 0..n {
            if active[i] && xs[i].is_finite() && ys[i].is_finite() {
                let c = self.cell_index(xs[i], ys[i]);
                self.cell_of[i] = c as u32;
                self.cell_start[c + 1] += 1;
            } else {
                self.cell_of[i] = u32::MAX;
            }
        }
        for c in 0..cells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        let total = self.cell_start[cells] as usize;
        self.items.resize(total, 0);
        // Fill in index order so each cell lists robots in ascending index: deterministic.
        self.cursor.clear();
        self.cursor.extend_from_slice(&self.cell_start);
        for i in 0..n {
            let c = self.cell_of[i];
            if c != u32::MAX {
                let slot = &mut self.cursor[c as usize];
                self.items[*slot as usize] = i as u32;
                *slot += 1;
            }
        }
    }

    fn cell_coords(&self, x: f64, y: f64) -> (usize, usize) {
        let cx = ((x - self.min_x) / self.cell)
            .floor()
            .clamp(0.0, (self.nx - 1) as f64) as usize;
        let cy = ((y - self.min_y) / self.cell)
            .floor()
            .clamp(0.0, (self.ny - 1) as f64) as usize;
        (cx, cy)
    }

    fn cell_index(&self, x: f64, y: f64) -> usize {
        let (cx, cy) = self.cell_coords(x, y);
        cy * self.nx + cx
    }

    /// Calls `visit(j, dx, dy, d²)` for every indexed robot j with `d² < radius²` around
    /// (x, y), where (dx, dy) is robot j's position minus (x, y). `radius` must not exceed the
    /// radius the grid was built for.
    #[inline]
    pub fn for_each_within(
        &self,
        xs: &[f64],
        ys: &[f64],
        x: f64,
        y: f64,
        radius: f64,
        mut visit: impl FnMut(usize, f64, f64, f64),
    ) {
        if self.nx == 0 || !(x.is_finite() && y.is_finite()) {
            return;
        }
        debug_assert!(radius <= self.cell * (1.0 + 1e-12));
        let r2 = radius * radius;
        let (cx, cy) = self.cell_coords(x, y);
        let (x0, x1) = (cx.saturating_sub(1), (cx + 1).min(self.nx - 1));
        let (y0, y1) = (cy.saturating_sub(1), (cy + 1).min(self.ny - 1));
        for gy in y0..=y1 {
            let row = gy * self.nx;
            let (s, e) = (
                self.cell_start[row + x0] as usize,
                self.cell_start[row + x1 + 1] as usize,
            );
            for &j in &self.items[s..e] {
                let j = j as usize;
                let dx = xs[j] - x;
                let dy = ys[j] - y;
                let d2 = dx * dx + dy * dy;
                if d2 < r2 {
                    visit(j, dx, dy, d2);
                }
            }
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
    let k = out_dx.len();
    let mut count = 0usize;
    grid.for_each_within(xs, ys, xs[i], ys[i], radius, |j, dx, dy, d2| {
        if j == i || k == 0 {
            return;
        }
        if count == k && d2 >= out_d2[k - 1] {
            return;
        }
        let mut p = if count < k { count } else { k - 1 };
        while p > 0 && out_d2[p - 1] > d2 {
            out_d2[p] = out_d2[p - 1];
            out_dx[p] = out_dx[p - 1];
            out_dy[p] = out_dy[p - 1];
            p -= 1;
        }
        out_d2[p] = d2;
        out_dx[p] = dx;
        out_dy[p] = dy;
        if count < k {
            count += 1;
        }
    });
    count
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
            g.for_each_within(&xs, &ys, xs[i], ys[i], 1.0, |j, _, _, _| got.push(j));
            got.sort();
            let want: Vec<usize> = (0..n)
                .filter(|&j| active[j] && (xs[j] - xs[i]).powi(2) + (ys[j] - ys[i]).powi(2) < 1.0)
                .collect();
            assert_eq!(got, want, "robot {i}");
        }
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
        assert!(g.nx * g.ny <= 16);
        let mut hits = 0;
        g.for_each_within(&xs, &ys, 0.0, 0.0, 0.5, |_, _, _, _| hits += 1);
        assert_eq!(hits, 1);
    }
}
