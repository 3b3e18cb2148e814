//! Batched value + gradient of a thin-plate function: m = 93 centres (the paper's LUIZ),
//! N = 10,000 positions. Prints kernel terms (centre × position pairs) per second for the
//! straightforward scalar loop with `f64::ln` (the reference), the vectorised kernel on one
//! core, and the kernel on two cores.
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use std::hint::black_box;

fn function(m: usize) -> ImplicitFunction {
    let mut c: Vec<Constraint> = (0..m - 1)
        .map(|i| {
            let a = i as f64 / (m - 1) as f64 * std::f64::consts::TAU;
            let r = 8.0 + 2.0 * (3.0 * a).sin();
            Constraint::new(r * a.cos(), r * a.sin(), 0.0)
        })
        .collect();
    c.push(Constraint::new(0.0, 0.0, -5.0));
    ImplicitFunction::fit(&c).unwrap().0
}

fn bench(c: &mut Criterion) {
    let m = 93;
    let n = 10_000;
    let f = function(m);
    let xs: Vec<f64> = (0..n)
        .map(|i| -12.0 + 24.0 * ((i * 7919) % n) as f64 / n as f64)
        .collect();
    let ys: Vec<f64> = (0..n)
        .map(|i| -12.0 + 24.0 * ((i * 104_729) % n) as f64 / n as f64)
        .collect();
    let (mut o1, mut o2, mut o3) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let (mut r1, mut r2, mut r3) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    f.eval_batch(&xs, &ys, &mut o1, &mut o2, &mut o3);
    f.eval_batch_reference(&xs, &ys, &mut r1, &mut r2, &mut r3);
    // Near the zero contour f is the small difference of large terms, so any two correct f64
    // evaluations that round differently (here: fused multiply-adds and a logarithm of a
    // different design) differ by a few ulp of the terms, not of f. The accuracy figure is
    // therefore the difference relative to the magnitude of the sum, Σ|terms| (the scale that
    // bounds any floating-point summation's error), for the value and both gradient
    // components; the pointwise relative difference is printed alongside.
    let (cx, cy, w) = (f.centres_x(), f.centres_y(), f.weights());
    let [a0, a1, a2] = f.affine_part();
    let (mut worst_scaled, mut worst_pointwise) = (0.0f64, 0.0f64);
    for i in 0..n {
        let (x, y) = (xs[i], ys[i]);
        let (mut sf, mut sgx, mut sgy) = (
            a0.abs() + (a1 * x).abs() + (a2 * y).abs(),
            a1.abs(),
            a2.abs(),
        );
        for j in 0..w.len() {
            let (dx, dy) = (x - cx[j], y - cy[j]);
            let r2 = dx * dx + dy * dy;
            if r2 > 0.0 {
                let l = r2.ln();
                sf += (w[j] * 0.5 * r2 * l).abs();
                let g = (w[j] * (l + 1.0)).abs();
                sgx += g * dx.abs();
                sgy += g * dy.abs();
            }
        }
        worst_scaled = worst_scaled
            .max((o1[i] - r1[i]).abs() / sf)
            .max((o2[i] - r2[i]).abs() / sgx)
            .max((o3[i] - r3[i]).abs() / sgy);
        worst_pointwise = worst_pointwise.max(((o1[i] - r1[i]) / r1[i].abs().max(1e-300)).abs());
    }
    println!(
        "field: batched vs reference, worst difference relative to Σ|terms|: {worst_scaled:.2e} \
         (pointwise relative difference of f: {worst_pointwise:.2e})"
    );
    assert!(worst_scaled < 1e-12);

    // The speed-ups, timed in 21 rounds that alternate the kernels so that all three see the
    // same machine (a shared machine's speed drifts within a minute); medians of the rounds.
    let time = |run: &mut dyn FnMut()| {
        let t0 = std::time::Instant::now();
        run();
        t0.elapsed().as_secs_f64()
    };
    let (mut one, mut two, mut plain) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..21 {
        let r = time(&mut || f.eval_batch_reference(&xs, &ys, &mut r1, &mut r2, &mut r3));
        one.push(r / time(&mut || f.eval_batch(&xs, &ys, &mut o1, &mut o2, &mut o3)));
        two.push(r / time(&mut || f.eval_batch_par(&xs, &ys, &mut o1, &mut o2, &mut o3)));
        plain.push((m * n) as f64 / r / 1e6);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    println!(
        "field: the plain scalar loop {:.0} M terms/s; the batched kernel {:.2}x that on one core, \
         {:.2}x on two (medians of 21 alternating rounds)",
        median(&mut plain),
        median(&mut one),
        median(&mut two)
    );

    let mut g = c.benchmark_group("field_m93_n10000");
    g.throughput(Throughput::Elements((m * n) as u64));
    g.bench_function("reference_scalar_std_ln", |b| {
        b.iter(|| f.eval_batch_reference(black_box(&xs), black_box(&ys), &mut r1, &mut r2, &mut r3))
    });
    g.bench_function("batched_one_core", |b| {
        b.iter(|| f.eval_batch(black_box(&xs), black_box(&ys), &mut o1, &mut o2, &mut o3))
    });
    g.bench_function("batched_two_cores", |b| {
        b.iter(|| f.eval_batch_par(black_box(&xs), black_box(&ys), &mut o1, &mut o2, &mut o3))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
