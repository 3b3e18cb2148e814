//! Thin-plate-spline implicit functions: fitting, analytic evaluation, batched evaluation and
//! similarity transforms.
//!
//! The function is
//!
//! ```text
//! f(q) = Σ_j w_j h(|q − p_j|) + a0 + a1·x + a2·y,     h(d) = d² ln d,  h(0) = 0
//! ```
//!
//! Eq. (9) of the paper writes only the weighted sum. We keep the affine part of Turk and
//! O'Brien's variational implicit surfaces, which the paper builds on (its reference \[18\]),
//! because the thin-plate kernel is only *conditionally* positive definite: the m×m kernel
//! matrix alone can be singular (for example four points on a circle give a rank-deficient
//! system), while the bordered saddle-point system
//!
//! ```text
//! [ A   P ] [w]   [v]        A_ij = h(|p_i − p_j|),  P_i = [1, x_i, y_i]
//! [ Pᵀ  0 ] [a] = [0]
//! ```
//!
//! is non-singular whenever the centres are distinct and not all collinear. The side conditions
//! `Pᵀ w = 0` also make the far field grow only like `ln r` (plus the affine part), which keeps
//! the function free of spurious zero contours far from its constraints.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::FitError;
use crate::fastmath::{ln_finish, ln_reduce};

/// One interpolation constraint: the function must take `value` at (`x`, `y`).
///
/// The paper's convention: 0 on the curve, negative inside, positive outside.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Constraint {
    /// Position, x (m).
    pub x: f64,
    /// Position, y (m).
    pub y: f64,
    /// Prescribed function value (m when the function approximates a signed distance).
    pub value: f64,
}

impl Constraint {
    /// A constraint at (`x`, `y`) with value `value`.
    pub const fn new(x: f64, y: f64, value: f64) -> Self {
        Self { x, y, value }
    }
}

/// A similarity transform of the plane: `q = scale · R(rotation) · p + (tx, ty)`.
///
/// This is how a plan moves a formation: the broadcast parameters of a shape are its fitted
/// function plus one of these.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Similarity {
    /// Translation, x (m).
    pub tx: f64,
    /// Translation, y (m).
    pub ty: f64,
    /// Rotation about the shape origin, counter-clockwise (rad).
    pub rotation: f64,
    /// Uniform scale factor (dimensionless, > 0).
    pub scale: f64,
}

impl Default for Similarity {
    fn default() -> Self {
        Self::IDENTITY
    }
}

impl Similarity {
    /// The identity transform.
    pub const IDENTITY: Self = Self {
        tx: 0.0,
        ty: 0.0,
        rotation: 0.0,
        scale: 1.0,
    };

    /// Whether every field is finite and the scale positive.
    pub fn is_valid(&self) -> bool {
        self.tx.is_finite()
            && self.ty.is_finite()
            && self.rotation.is_finite()
            && self.scale.is_finite()
            && self.scale > 0.0
    }

    /// Maps a shape-frame point to the world.
    pub fn apply(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.rotation.sin_cos();
        (
            self.scale * (c * x - s * y) + self.tx,
            self.scale * (s * x + c * y) + self.ty,
        )
    }

    /// Maps a world point back to the shape frame.
    pub fn invert(&self, x: f64, y: f64) -> (f64, f64) {
        let (s, c) = self.rotation.sin_cos();
        let (dx, dy) = (x - self.tx, y - self.ty);
        (
            (c * dx + s * dy) / self.scale,
            (-s * dx + c * dy) / self.scale,
        )
    }
}

/// What a fit measured about its linear system.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FitReport {
    /// Number of constraints (RBF centres).
    pub constraints: usize,
    /// 2-norm condition number of the (m+3)×(m+3) system in normalised coordinates
    /// (ratio of extreme singular values).
    pub condition: f64,
    /// Largest |f(p_j) − v_j| over the constraints, relative to the value scale.
    pub max_relative_residual: f64,
}

/// Condition number above which a fit is refused: beyond it the weights carry fewer than four
/// significant digits and the zero contour is no longer what the constraints ask for.
pub const MAX_CONDITION: f64 = 1e12;

/// Two constraint points closer than this fraction of the point set's extent count as the same.
pub const DUPLICATE_TOLERANCE: f64 = 1e-7;

/// A thin-plate-spline implicit function in the plane.
///
/// Stored as structure-of-arrays (centre x, centre y, weight) so that batched evaluation
/// streams through them. Cheap to clone; immutable once built.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "ImplicitFunctionParts", into = "ImplicitFunctionParts")]
pub struct ImplicitFunction {
    cx: Vec<f64>,
    cy: Vec<f64>,
    w: Vec<f64>,
    affine: [f64; 3],
}

/// The broadcast parameters of an [`ImplicitFunction`], as they travel in files and messages.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ImplicitFunctionParts {
    /// RBF centres, x (m).
    pub centres_x: Vec<f64>,
    /// RBF centres, y (m).
    pub centres_y: Vec<f64>,
    /// RBF weights (1/m when values are distances).
    pub weights: Vec<f64>,
    /// Affine part `[a0, a1, a2]`: `a0 + a1·x + a2·y`.
    pub affine: [f64; 3],
}

impl TryFrom<ImplicitFunctionParts> for ImplicitFunction {
    type Error = FitError;
    fn try_from(p: ImplicitFunctionParts) -> Result<Self, FitError> {
        Self::from_parts(p.centres_x, p.centres_y, p.weights, p.affine)
    }
}

impl From<ImplicitFunction> for ImplicitFunctionParts {
    fn from(f: ImplicitFunction) -> Self {
        Self {
            centres_x: f.cx,
            centres_y: f.cy,
            weights: f.w,
            affine: f.affine,
        }
    }
}

impl ImplicitFunction {
    /// Builds a function from already-solved parameters, checking lengths and finiteness.
    pub fn from_parts(
        cx: Vec<f64>,
        cy: Vec<f64>,
        w: Vec<f64>,
        affine: [f64; 3],
    ) -> Result<Self, FitError> {
        if cx.len() != cy.len() || cx.len() != w.len() {
            return Err(FitError::LengthMismatch {
                x: cx.len(),
                y: cy.len(),
                weights: w.len(),
            });
        }
        for (i, ((x, y), wi)) in cx.iter().zip(&cy).zip(&w).enumerate() {
            if !(x.is_finite() && y.is_finite() && wi.is_finite()) {
                return Err(FitError::NonFinite { index: i });
            }
        }
        if affine.iter().any(|a| !a.is_finite()) {
            return Err(FitError::NonFiniteAffine);
        }
        Ok(Self { cx, cy, w, affine })
    }

    /// A purely affine function `a0 + a1·x + a2·y` (no RBF terms): a half-plane boundary.
    pub fn affine(a0: f64, a1: f64, a2: f64) -> Self {
        Self {
            cx: Vec::new(),
            cy: Vec::new(),
            w: Vec::new(),
            affine: [a0, a1, a2],
        }
    }

    /// Fits the thin-plate spline that interpolates `constraints` exactly.
    ///
    /// The system is solved in coordinates normalised to the constraints' bounding box (which
    /// keeps the condition number independent of units), with a fully pivoted LU
    /// factorisation; its condition number is the ratio of the largest to the smallest eigenvalue
    /// magnitude (the system is symmetric, so these are its singular values).
    ///
    /// Fails, naming the constraint indices involved, on: fewer than three points or all points
    /// collinear, a non-finite coordinate or value, two (near-)coincident points, no off-curve
    /// constraint (every value zero: the paper's degenerate case, whose solution is f ≡ 0), or a
    /// singular or ill-conditioned system.
    pub fn fit(constraints: &[Constraint]) -> Result<(Self, FitReport), FitError> {
        let m = constraints.len();
        for (i, c) in constraints.iter().enumerate() {
            if !(c.x.is_finite() && c.y.is_finite() && c.value.is_finite()) {
                return Err(FitError::NonFinite { index: i });
            }
        }
        if m < 3 {
            return Err(FitError::TooFewPoints { count: m });
        }
        // An unreadable ISOSWARM_MAX_CONSTRAINTS is reported where files are checked.
        let limit = crate::limits::max_constraints().unwrap_or(crate::limits::MAX_CONSTRAINTS);
        if m > limit {
            return Err(FitError::TooManyPoints { count: m, limit });
        }
        // The limit can be raised: the dense system's size is checked against memory as well.
        let footprint = crate::limits::Footprint {
            constraints: m,
            ..Default::default()
        };
        crate::limits::check_memory("the fit", &footprint)
            .map_err(|message| FitError::TooLargeForMemory { count: m, message })?;
        if m >= 1000 {
            // Seconds to minutes of dense factorisation: named for a face's progress report.
            crate::stage::enter(|| {
                format!(
                    "fitting {m} constraints (a dense system of {})",
                    crate::limits::human_bytes(footprint.bytes())
                )
            });
        }
        if constraints.iter().all(|c| c.value == 0.0) {
            return Err(FitError::NoOffCurveConstraint { count: m });
        }
        let (minx, maxx, miny, maxy) = constraints.iter().fold(
            (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ),
            |(a, b, c, d), p| (a.min(p.x), b.max(p.x), c.min(p.y), d.max(p.y)),
        );
        let extent = (maxx - minx).max(maxy - miny);
        if extent <= 0.0 {
            return Err(FitError::Collinear { count: m });
        }
        check_duplicates(constraints, extent * DUPLICATE_TOLERANCE)?;
        let ox = 0.5 * (minx + maxx);
        let oy = 0.5 * (miny + maxy);
        let l = 0.5 * extent;
        let px: Vec<f64> = constraints.iter().map(|c| (c.x - ox) / l).collect();
        let py: Vec<f64> = constraints.iter().map(|c| (c.y - oy) / l).collect();
        if is_collinear(&px, &py) {
            return Err(FitError::Collinear { count: m });
        }

        let n = m + 3;
        let mut a = DMatrix::<f64>::zeros(n, n);
        for i in 0..m {
            for j in 0..i {
                let dx = px[i] - px[j];
                let dy = py[i] - py[j];
                let r2 = dx * dx + dy * dy;
                let hij = 0.5 * r2 * r2.ln();
                a[(i, j)] = hij;
                a[(j, i)] = hij;
            }
            for (k, pk) in [1.0, px[i], py[i]].into_iter().enumerate() {
                a[(i, m + k)] = pk;
                a[(m + k, i)] = pk;
            }
        }
        let value_scale = constraints
            .iter()
            .fold(0.0_f64, |s, c| s.max(c.value.abs()));
        let rhs =
            DVector::from_iterator(n, constraints.iter().map(|c| c.value / l).chain([0.0; 3]));

        // The matrix is symmetric, so its singular values are the magnitudes of its
        // eigenvalues: the symmetric eigensolver gets them at a fraction of an SVD's cost
        // (the shape builder fits each shape twenty times or more while refining).
        let ev = a.symmetric_eigenvalues();
        let smax = ev.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let smin = ev.iter().fold(f64::INFINITY, |m, v| m.min(v.abs()));
        let condition = if smin > 0.0 && ev.iter().all(|v| v.is_finite()) {
            smax / smin
        } else {
            f64::INFINITY
        };
        if !condition.is_finite() {
            return Err(FitError::Singular { count: m });
        }
        if condition > MAX_CONDITION {
            return Err(FitError::IllConditioned {
                condition,
                limit: MAX_CONDITION,
            });
        }
        let sol = a
            .full_piv_lu()
            .solve(&rhs)
            .ok_or(FitError::Singular { count: m })?;
        let w: Vec<f64> = sol.iter().take(m).copied().collect();
        let normalised = Self::from_parts(px, py, w, [sol[m], sol[m + 1], sol[m + 2]])?;
        let f = normalised.transformed(&Similarity {
            tx: ox,
            ty: oy,
            rotation: 0.0,
            scale: l,
        });

        let mut worst = 0.0_f64;
        for c in constraints {
            worst = worst.max((f.value(c.x, c.y) - c.value).abs());
        }
        let report = FitReport {
            constraints: m,
            condition,
            max_relative_residual: worst / value_scale,
        };
        Ok((f, report))
    }

    /// Number of RBF centres.
    pub fn len(&self) -> usize {
        self.w.len()
    }

    /// Whether the function has no RBF terms (purely affine).
    pub fn is_empty(&self) -> bool {
        self.w.is_empty()
    }

    /// RBF centres, x (m).
    pub fn centres_x(&self) -> &[f64] {
        &self.cx
    }

    /// RBF centres, y (m).
    pub fn centres_y(&self) -> &[f64] {
        &self.cy
    }

    /// RBF weights.
    pub fn weights(&self) -> &[f64] {
        &self.w
    }

    /// Affine part `[a0, a1, a2]`.
    pub fn affine_part(&self) -> [f64; 3] {
        self.affine
    }

    /// f(x, y).
    pub fn value(&self, x: f64, y: f64) -> f64 {
        self.value_gradient(x, y).0
    }

    /// (f, ∂f/∂x, ∂f/∂y) at (x, y), analytically: ∇h(|q−p|) = (q − p)(ln |q−p|² + 1).
    ///
    /// Bit-identical to the corresponding entry of [`Self::eval_batch`].
    pub fn value_gradient(&self, x: f64, y: f64) -> (f64, f64, f64) {
        let (mut f, mut gx, mut gy) = ([0.0], [0.0], [0.0]);
        self.eval_batch(&[x], &[y], &mut f, &mut gx, &mut gy);
        (f[0], gx[0], gy[0])
    }

    /// Evaluates value and gradient at many positions, structure-of-arrays in and out.
    ///
    /// The inner loop runs over positions for one centre at a time, so it vectorises; on x86-64
    /// an AVX-512 or AVX2+FMA build of the same loop is chosen at run time when the processor
    /// has it. Every build performs the same IEEE operations in the same order, and the fused
    /// multiply-adds are explicit (`mul_add`, correctly rounded whether the hardware or libm
    /// computes them; Rust never contracts `a*b+c` by itself), so results are bit-identical on
    /// every machine.
    ///
    /// # Panics
    /// If the slices differ in length (a programming error, not a data error).
    pub fn eval_batch(
        &self,
        xs: &[f64],
        ys: &[f64],
        f: &mut [f64],
        gx: &mut [f64],
        gy: &mut [f64],
    ) {
        let n = xs.len();
        assert!(
            ys.len() == n && f.len() == n && gx.len() == n && gy.len() == n,
            "eval_batch: all slices must have the same length"
        );
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx512f") {
                // SAFETY: the processor supports AVX-512F, checked just above.
                unsafe { eval_avx512(self, xs, ys, f, gx, gy) };
                return;
            }
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: the processor supports AVX2 and FMA, checked just above.
                unsafe { eval_avx2(self, xs, ys, f, gx, gy) };
                return;
            }
        }
        eval_portable(self, xs, ys, f, gx, gy);
    }

    /// [`Self::eval_batch`] split across the threads of the rayon pool. Each position is
    /// computed exactly as in the serial version, so results are bit-identical for any number
    /// of threads.
    pub fn eval_batch_par(
        &self,
        xs: &[f64],
        ys: &[f64],
        f: &mut [f64],
        gx: &mut [f64],
        gy: &mut [f64],
    ) {
        use rayon::prelude::*;
        // Below this many positions the fork/join costs more than it saves.
        const MIN_PARALLEL: usize = 2048;
        let threads = rayon::current_num_threads();
        if xs.len() < MIN_PARALLEL || threads == 1 {
            return self.eval_batch(xs, ys, f, gx, gy);
        }
        let chunk = xs.len().div_ceil(threads * 4).max(BLOCK);
        f.par_chunks_mut(chunk)
            .zip(gx.par_chunks_mut(chunk))
            .zip(gy.par_chunks_mut(chunk))
            .enumerate()
            .for_each(|(k, ((fc, gxc), gyc))| {
                let s = k * chunk;
                let e = s + fc.len();
                self.eval_batch(&xs[s..e], &ys[s..e], fc, gxc, gyc);
            });
    }

    /// The straightforward scalar loop with the standard library's `ln`, kept as the reference
    /// that the benchmark measures the batched kernel against and the tests compare it with.
    pub fn eval_batch_reference(
        &self,
        xs: &[f64],
        ys: &[f64],
        f: &mut [f64],
        gx: &mut [f64],
        gy: &mut [f64],
    ) {
        let [a0, a1, a2] = self.affine;
        for i in 0..xs.len() {
            let (x, y) = (xs[i], ys[i]);
            let (mut v, mut ggx, mut ggy) = (a0 + a1 * x + a2 * y, a1, a2);
            for j in 0..self.w.len() {
                let dx = x - self.cx[j];
                let dy = y - self.cy[j];
                let r2 = dx * dx + dy * dy;
                if r2 > 0.0 {
                    let l = r2.ln();
                    v += self.w[j] * 0.5 * r2 * l;
                    let g = self.w[j] * (l + 1.0);
                    ggx += g * dx;
                    ggy += g * dy;
                }
            }
            f[i] = v;
            gx[i] = ggx;
            gy[i] = ggy;
        }
    }

    /// Terms per second of [`Self::eval_batch_reference`] on this machine, best of `runs`
    /// passes over `xs`, `ys` (one term is one centre × one position).
    ///
    /// The benchmarks time it beside their own figures, as the reference a speed ratio is
    /// read against on the same machine at the same moment.
    pub fn reference_rate(&self, xs: &[f64], ys: &[f64], runs: usize) -> f64 {
        let n = xs.len().min(ys.len());
        let (mut f, mut gx, mut gy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let mut best = f64::INFINITY;
        for _ in 0..runs.max(1) {
            let t = std::time::Instant::now();
            self.eval_batch_reference(&xs[..n], &ys[..n], &mut f, &mut gx, &mut gy);
            std::hint::black_box((&f, &gx, &gy));
            best = best.min(t.elapsed().as_secs_f64());
        }
        (n * self.w.len()) as f64 / best
    }

    /// The function of the transformed shape, without refitting:
    /// `f_T(q) = s · f(T⁻¹ q)`.
    ///
    /// The factor `s` keeps the function's slope across its zero contour unchanged, so gains
    /// tuned for a shape still fit it scaled (a function that approximates a signed distance
    /// keeps doing so). For the thin-plate kernel the transform is exact: the centres move with
    /// `T`, the weights scale by `1/s`, and the `ln s` term that scaling adds to the kernel is a
    /// quadratic whose non-constant part vanishes under the side conditions `Σw = 0`,
    /// `Σw·p = 0`, leaving a constant folded into `a0`.
    pub fn transformed(&self, t: &Similarity) -> Self {
        let s = t.scale;
        let (sin, cos) = t.rotation.sin_cos();
        let mut cx = Vec::with_capacity(self.len());
        let mut cy = Vec::with_capacity(self.len());
        let mut w = Vec::with_capacity(self.len());
        let mut quad = 0.0;
        for j in 0..self.len() {
            let (x, y) = t.apply(self.cx[j], self.cy[j]);
            quad += self.w[j] * (x * x + y * y);
            cx.push(x);
            cy.push(y);
            w.push(self.w[j] / s);
        }
        let [a0, a1, a2] = self.affine;
        let b1 = cos * a1 - sin * a2;
        let b2 = sin * a1 + cos * a2;
        let b0 = s * a0 - b1 * t.tx - b2 * t.ty - s.ln() / s * quad;
        Self {
            cx,
            cy,
            w,
            affine: [b0, b1, b2],
        }
    }

    /// The value of `f` on `nx × ny` samples spanning `bounds` corner to corner (`nx`, `ny` at
    /// least 2), row-major (y outer): row `j` at `min_y + j·(max_y − min_y)/(ny − 1)`.
    pub fn sample_bounds(&self, bounds: crate::contour::Bounds, nx: usize, ny: usize) -> Vec<f64> {
        let dx = (bounds.max_x - bounds.min_x) / nx.saturating_sub(1).max(1) as f64;
        let dy = (bounds.max_y - bounds.min_y) / ny.saturating_sub(1).max(1) as f64;
        self.sample_grid(bounds.min_x, bounds.min_y, dx, dy, nx, ny)
    }

    /// Appends the value of `f` on a regular grid, row-major (y outer), `nx × ny` samples with
    /// corners at (`x0`, `y0`) and (`x0 + (nx−1)·dx`, `y0 + (ny−1)·dy`).
    pub fn sample_grid(
        &self,
        x0: f64,
        y0: f64,
        dx: f64,
        dy: f64,
        nx: usize,
        ny: usize,
    ) -> Vec<f64> {
        use rayon::prelude::*;
        let xs: Vec<f64> = (0..nx).map(|i| x0 + i as f64 * dx).collect();
        let mut out = vec![0.0; nx * ny];
        if nx == 0 {
            return out;
        }
        // Rows in parallel: each row is computed exactly as it would be serially.
        out.par_chunks_mut(nx).enumerate().for_each(|(j, row)| {
            let ys = vec![y0 + j as f64 * dy; nx];
            let (mut gx, mut gy) = (vec![0.0; nx], vec![0.0; nx]);
            self.eval_batch(&xs, &ys, row, &mut gx, &mut gy);
        });
        out
    }
}

/// Positions evaluated together: their accumulators stay in registers while every centre
/// streams past, and the fixed-size arrays let the compiler turn the lane loop into SIMD.
const LANES: usize = 8;

/// Positions evaluated together by the AVX-512 kernel.
const AVX512_LANES: usize = 16;

/// Positions per parallel work item (a multiple of [`LANES`] and [`AVX512_LANES`]).
const BLOCK: usize = 256;

#[inline(always)]
fn eval_generic<const LANES: usize>(
    func: &ImplicitFunction,
    xs: &[f64],
    ys: &[f64],
    f: &mut [f64],
    gx: &mut [f64],
    gy: &mut [f64],
) {
    let [a0, a1, a2] = func.affine;
    let n = xs.len();
    let mut start = 0;
    while start < n {
        let len = (n - start).min(LANES);
        // Pad a short tail with its last position; the padding is computed and discarded.
        let mut px = [xs[start + len - 1]; LANES];
        let mut py = [ys[start + len - 1]; LANES];
        px[..len].copy_from_slice(&xs[start..start + len]);
        py[..len].copy_from_slice(&ys[start..start + len]);
        let mut af = [0.0; LANES];
        for l in 0..LANES {
            af[l] = a0 + a1 * px[l] + a2 * py[l];
        }
        let mut agx = [a1; LANES];
        let mut agy = [a2; LANES];
        // Software-pipelined over the centres: each pass of the loop computes the offsets and
        // the quotient `s` of ln's reduction (the division, the longest step of the chain) for
        // centre j + 1, and finishes centre j (polynomial, value and gradient) from what the
        // previous pass left. The kernel is bound by the latency of its chain within the
        // processor's reorder window, and this puts two centres' independent halves side by
        // side in program order (+10–17% measured on AVX-512). Every lane still sees the same
        // IEEE operations in the same order, so the bits are those of the straight loop.
        let m = func.w.len();
        if m > 0 {
            // What the previous pass reduced, one array per quantity (arrays of structs keep
            // the compiler from vectorising the lane loop).
            let (mut sdx, mut sdy, mut sr2) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            let (mut ss, mut sk) = ([0.0; LANES], [0.0; LANES]);
            for l in 0..LANES {
                let (dx, dy) = (px[l] - func.cx[0], py[l] - func.cy[0]);
                let r2 = dx.mul_add(dx, dy * dy);
                (sdx[l], sdy[l], sr2[l]) = (dx, dy, r2);
                (ss[l], sk[l]) = ln_reduce(r2);
            }
            for j in 0..m {
                let (wj, hw) = (func.w[j], 0.5 * func.w[j]);
                // The last pass reduces centre m − 1 again and throws it away.
                let jn = if j + 1 < m { j + 1 } else { j };
                let (cxn, cyn) = (func.cx[jn], func.cy[jn]);
                for l in 0..LANES {
                    let (dxn, dyn_) = (px[l] - cxn, py[l] - cyn);
                    let r2n = dxn.mul_add(dxn, dyn_ * dyn_);
                    let (sn, kn) = ln_reduce(r2n);
                    // No clamp for r² = 0: `ln_finish` of its reduction is finite and both
                    // uses of it are multiplied by 0 there (see `ln_normal`), which keeps a
                    // compare off the chain.
                    let lg = ln_finish(ss[l], sk[l]);
                    af[l] = (hw * sr2[l]).mul_add(lg, af[l]);
                    let g = wj.mul_add(lg, wj);
                    agx[l] = g.mul_add(sdx[l], agx[l]);
                    agy[l] = g.mul_add(sdy[l], agy[l]);
                    (sdx[l], sdy[l], sr2[l], ss[l], sk[l]) = (dxn, dyn_, r2n, sn, kn);
                }
            }
        }
        f[start..start + len].copy_from_slice(&af[..len]);
        gx[start..start + len].copy_from_slice(&agx[..len]);
        gy[start..start + len].copy_from_slice(&agy[..len]);
        start += len;
    }
}

fn eval_portable(
    func: &ImplicitFunction,
    xs: &[f64],
    ys: &[f64],
    f: &mut [f64],
    gx: &mut [f64],
    gy: &mut [f64],
) {
    eval_generic::<LANES>(func, xs, ys, f, gx, gy)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn eval_avx2(
    func: &ImplicitFunction,
    xs: &[f64],
    ys: &[f64],
    f: &mut [f64],
    gx: &mut [f64],
    gy: &mut [f64],
) {
    eval_generic::<LANES>(func, xs, ys, f, gx, gy)
}

/// The same kernel with AVX-512's 32 registers of 8 doubles: 16 positions stay in two
/// registers per accumulator without spilling. The arithmetic is the same sequence of IEEE
/// operations per lane, so results are bit-identical to the other paths.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,fma")]
unsafe fn eval_avx512(
    func: &ImplicitFunction,
    xs: &[f64],
    ys: &[f64],
    f: &mut [f64],
    gx: &mut [f64],
    gy: &mut [f64],
) {
    eval_generic::<AVX512_LANES>(func, xs, ys, f, gx, gy)
}

fn is_collinear(px: &[f64], py: &[f64]) -> bool {
    // Largest triangle area spanned with the two points farthest apart, relative to the extent.
    let (mut i0, mut i1, mut best) = (0, 0, -1.0);
    for i in 0..px.len() {
        let d = (px[i] - px[0]).powi(2) + (py[i] - py[0]).powi(2);
        if d > best {
            best = d;
            i0 = i;
        }
    }
    best = -1.0;
    for i in 0..px.len() {
        let d = (px[i] - px[i0]).powi(2) + (py[i] - py[i0]).powi(2);
        if d > best {
            best = d;
            i1 = i;
        }
    }
    let (ex, ey) = (px[i1] - px[i0], py[i1] - py[i0]);
    let len = (ex * ex + ey * ey).sqrt();
    let max_off = (0..px.len())
        .map(|i| ((px[i] - px[i0]) * ey - (py[i] - py[i0]) * ex).abs() / len)
        .fold(0.0, f64::max);
    max_off < 1e-9
}

fn check_duplicates(c: &[Constraint], tol: f64) -> Result<(), FitError> {
    // Sort by x, then only compare points whose x differ by less than the tolerance.
    let mut order: Vec<usize> = (0..c.len()).collect();
    order.sort_by(|&a, &b| c[a].x.total_cmp(&c[b].x));
    for (k, &i) in order.iter().enumerate() {
        for &j in &order[k + 1..] {
            if c[j].x - c[i].x > tol {
                break;
            }
            let d = ((c[j].x - c[i].x).powi(2) + (c[j].y - c[i].y).powi(2)).sqrt();
            if d <= tol {
                let (first, second) = (i.min(j), i.max(j));
                return Err(FitError::Duplicate {
                    first,
                    second,
                    distance: d,
                });
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(n: usize, r: f64) -> Vec<Constraint> {
        let mut c: Vec<Constraint> = (0..n)
            .map(|i| {
                let a = i as f64 / n as f64 * std::f64::consts::TAU;
                Constraint::new(r * a.cos(), r * a.sin(), 0.0)
            })
            .collect();
        c.push(Constraint::new(0.0, 0.0, -r));
        c
    }

    #[test]
    fn batched_kernel_matches_the_reference_loop() {
        let (f, _) = ImplicitFunction::fit(&ring(12, 3.0)).unwrap();
        let xs: Vec<f64> = (0..1000).map(|i| -5.0 + 0.01 * i as f64).collect();
        let ys: Vec<f64> = xs.iter().map(|x| 0.3 * x - 1.0).collect();
        let mut a = [vec![0.0; 1000], vec![0.0; 1000], vec![0.0; 1000]];
        let mut b = a.clone();
        let [af, agx, agy] = &mut a;
        f.eval_batch(&xs, &ys, af, agx, agy);
        let [bf, bgx, bgy] = &mut b;
        f.eval_batch_reference(&xs, &ys, bf, bgx, bgy);
        for i in 0..1000 {
            assert!((af[i] - bf[i]).abs() <= 1e-12 * bf[i].abs().max(1.0));
            assert!((agx[i] - bgx[i]).abs() <= 1e-12 * bgx[i].abs().max(1.0));
            assert!((agy[i] - bgy[i]).abs() <= 1e-12 * bgy[i].abs().max(1.0));
        }
    }

    #[test]
    fn portable_and_dispatched_kernels_are_bit_identical() {
        let (f, _) = ImplicitFunction::fit(&ring(9, 2.0)).unwrap();
        let xs: Vec<f64> = (0..777).map(|i| (i as f64 * 0.37).sin() * 4.0).collect();
        let ys: Vec<f64> = (0..777).map(|i| (i as f64 * 0.11).cos() * 4.0).collect();
        let mut a = [vec![0.0; 777], vec![0.0; 777], vec![0.0; 777]];
        let mut b = a.clone();
        let [af, agx, agy] = &mut a;
        f.eval_batch(&xs, &ys, af, agx, agy);
        let [bf, bgx, bgy] = &mut b;
        eval_portable(&f, &xs, &ys, bf, bgx, bgy);
        assert_eq!(a, b);
        // Each SIMD path on its own, where the processor has it (the dispatcher picks one).
        #[cfg(target_arch = "x86_64")]
        for (name, has) in [
            (
                "avx2",
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma"),
            ),
            ("avx512f", std::arch::is_x86_feature_detected!("avx512f")),
        ] {
            if !has {
                continue;
            }
            let mut c = [vec![0.0; 777], vec![0.0; 777], vec![0.0; 777]];
            let [cf, cgx, cgy] = &mut c;
            // SAFETY: the feature was detected just above.
            unsafe {
                match name {
                    "avx2" => eval_avx2(&f, &xs, &ys, cf, cgx, cgy),
                    _ => eval_avx512(&f, &xs, &ys, cf, cgx, cgy),
                }
            }
            assert_eq!(c, b, "{name} kernel differs from the portable one");
        }
    }

    #[test]
    fn batched_kernel_on_and_next_to_centres_matches_the_reference_loop() {
        // Positions exactly on every centre, and a hair (1e-160 m, r² subnormal) off them:
        // the batched kernel takes no logarithm branch there, the reference loop does.
        let (f, _) = ImplicitFunction::fit(&ring(12, 3.0)).unwrap();
        let mut xs = f.centres_x().to_vec();
        let mut ys = f.centres_y().to_vec();
        for j in 0..f.len() {
            xs.push(f.centres_x()[j] + 1e-160);
            ys.push(f.centres_y()[j]);
        }
        let n = xs.len();
        let mut a = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let mut b = a.clone();
        let [af, agx, agy] = &mut a;
        f.eval_batch(&xs, &ys, af, agx, agy);
        let [bf, bgx, bgy] = &mut b;
        f.eval_batch_reference(&xs, &ys, bf, bgx, bgy);
        for i in 0..n {
            for (got, want) in [(a[0][i], b[0][i]), (a[1][i], b[1][i]), (a[2][i], b[2][i])] {
                assert!(got.is_finite(), "position {i}: {got}");
                assert!(
                    (got - want).abs() <= 1e-12 * (1.0 + want.abs()),
                    "position {i}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn value_at_a_centre_is_finite() {
        let (f, _) = ImplicitFunction::fit(&ring(8, 1.0)).unwrap();
        let (v, gx, gy) = f.value_gradient(1.0, 0.0);
        assert!(v.is_finite() && gx.is_finite() && gy.is_finite());
        assert!(v.abs() < 1e-9);
    }
}
