//! `isoswarm seeds`: one scenario over many seeds, side by side on the rayon pool, summarised
//! per phase as a Markdown table (seeds converged, convergence time, fraction within δ,
//! spacing) and a picture of the fraction within δ against time since each switch (median and
//! spread over the seeds).

use std::path::Path;

use anyhow::{Context, Result, bail};
use isoswarm_core::metrics::CONVERGED_FRACTION;
use isoswarm_core::scenario::{Overrides, RobotModel, Scenario};
use isoswarm_core::sim::{PhaseSummary, Plant, Runner};
use isoswarm_run::{Coupled, percent};
use serde::Serialize;
use tiny_skia::{FillRule, PathBuilder, Pixmap, Rect, Stroke, StrokeDash, Transform};

use crate::render::{solid, text};

/// Parses `A..B` (inclusive), `A..=B`, or a comma-separated list of seeds.
pub fn parse_seeds(s: &str) -> Result<Vec<u64>> {
    let s = s.trim();
    let seeds: Vec<u64> = if let Some((a, b)) = s.split_once("..") {
        let b = b.strip_prefix('=').unwrap_or(b);
        let (a, b): (u64, u64) = (
            a.trim()
                .parse()
                .with_context(|| format!("bad seed range {s:?}"))?,
            b.trim()
                .parse()
                .with_context(|| format!("bad seed range {s:?}"))?,
        );
        if a > b {
            bail!("seed range {s:?} is empty");
        }
        (a..=b).collect()
    } else {
        s.split(',')
            .map(|t| t.trim().parse().with_context(|| format!("bad seed {t:?}")))
            .collect::<Result<_>>()?
    };
    if seeds.is_empty() {
        bail!("no seeds in {s:?}");
    }
    Ok(seeds)
}

/// One seed's run: its phase summaries and, per phase, the fraction within δ after every
/// controller step as (time since the switch, fraction).
#[derive(Debug, Clone, Serialize)]
pub struct SeedRun {
    /// The seed.
    pub seed: u64,
    /// Every phase's summary.
    pub phases: Vec<PhaseSummary>,
    /// Per phase: (s since the switch, fraction within δ) after each controller step.
    #[serde(skip)]
    pub series: Vec<Vec<(f64, f64)>>,
}

fn run_one<P: Plant>(mut runner: Runner<P>, until: f64, seed: u64) -> Result<SeedRun> {
    let mut series: Vec<Vec<(f64, f64)>> = vec![Vec::new(); runner.phases.len()];
    let starts: Vec<f64> = runner.phases.iter().map(|p| p.start).collect();
    let phases = runner.run(until, |r, m| {
        if let Some(p) = r.phase() {
            series[p].push((m.metrics.t - starts[p], m.metrics.fraction_within));
        }
    })?;
    Ok(SeedRun {
        seed,
        phases,
        series,
    })
}

/// Runs `s` once per seed, the seeds in parallel; results in the order of `seeds`.
pub fn run_seeds(s: &Scenario, seeds: &[u64]) -> Result<Vec<SeedRun>> {
    use rayon::prelude::*;
    seeds
        .par_iter()
        .map(|&seed| {
            let mut s = s.clone();
            s.apply(&Overrides {
                seed: Some(seed),
                ..Overrides::default()
            })?;
            let until = s.duration_s();
            match Coupled::new(&s)?.0 {
                Coupled::PointMass(r) => run_one(*r, until, seed),
                Coupled::Er1(r) => run_one(*r, until, seed),
            }
            .with_context(|| format!("seed {seed}"))
        })
        .collect()
}

/// The figures of one phase over all seeds.
#[derive(Debug, Clone, Serialize)]
pub struct PhaseStats {
    /// Shape name.
    pub shape: String,
    /// Phase length (s).
    pub length_s: f64,
    /// Seeds run.
    pub seeds: usize,
    /// Seeds whose fraction within δ ended at or above 95% (and stayed there since its
    /// convergence time).
    pub converged: usize,
    /// Median over all seeds of the convergence time (s); `None` when half or more never
    /// converged.
    pub median_convergence_s: Option<f64>,
    /// Largest convergence time among the converged seeds (s).
    pub max_convergence_s: Option<f64>,
    /// Smallest final fraction within δ.
    pub min_fraction: f64,
    /// Median final fraction within δ.
    pub median_fraction: f64,
    /// Median spacing CV (nearest-neighbour distances of the robots within δ).
    pub median_spacing_cv: Option<f64>,
    /// Median spacing CV along each contour piece (nearest neighbours on the same piece,
    /// relative to its own mean spacing).
    pub median_spacing_cv_along_contour: Option<f64>,
    /// Seeds in which every connected piece of the zero contour ended with a robot within δ
    /// of it (for two ellipses: the group split onto both).
    pub all_contours_held: usize,
    /// Per contour piece, the median over seeds of the robots within δ of it.
    pub median_robots_per_contour: Vec<f64>,
}

/// A median count: whole as an integer (`50`), else with its half (`30.5`).
fn fmt_count(c: f64) -> String {
    if c.fract() == 0.0 {
        format!("{c:.0}")
    } else {
        format!("{c:.1}")
    }
}

fn median(v: &mut [f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    })
}

/// Per-phase statistics over the seeds.
pub fn phase_stats(runs: &[SeedRun]) -> Vec<PhaseStats> {
    let phases = runs.first().map_or(0, |r| r.phases.len());
    (0..phases)
        .map(|p| {
            let all: Vec<&PhaseSummary> = runs.iter().map(|r| &r.phases[p]).collect();
            // Non-converged seeds count as infinitely slow, so the median is honest.
            let mut conv: Vec<f64> = all
                .iter()
                .map(|s| s.convergence_time_s.unwrap_or(f64::INFINITY))
                .collect();
            let mut frac: Vec<f64> = all.iter().map(|s| s.fraction_within_delta).collect();
            let mut cv: Vec<f64> = all.iter().filter_map(|s| s.spacing_cv).collect();
            let mut along: Vec<f64> = all
                .iter()
                .filter_map(|s| s.spacing_cv_along_contour)
                .collect();
            PhaseStats {
                shape: all[0].shape.clone(),
                length_s: all[0].end_s - all[0].start_s,
                seeds: all.len(),
                converged: all
                    .iter()
                    .filter(|s| s.convergence_time_s.is_some())
                    .count(),
                median_convergence_s: median(&mut conv).filter(|m| m.is_finite()),
                max_convergence_s: all
                    .iter()
                    .filter_map(|s| s.convergence_time_s)
                    .max_by(f64::total_cmp),
                min_fraction: frac.iter().copied().fold(f64::INFINITY, f64::min),
                median_fraction: median(&mut frac).unwrap_or(0.0),
                median_spacing_cv: median(&mut cv),
                median_spacing_cv_along_contour: median(&mut along),
                all_contours_held: all
                    .iter()
                    .filter(|s| {
                        !s.robots_per_contour.is_empty()
                            && s.robots_per_contour.iter().all(|&c| c > 0)
                    })
                    .count(),
                median_robots_per_contour: (0..all[0].robots_per_contour.len())
                    .map(|c| {
                        let mut v: Vec<f64> = all
                            .iter()
                            .filter_map(|s| s.robots_per_contour.get(c).map(|&n| n as f64))
                            .collect();
                        median(&mut v).unwrap_or(0.0)
                    })
                    .collect(),
            }
        })
        .collect()
}

fn fmt_s(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.1}"))
}

/// The Markdown report: the per-phase table, then every seed's figures.
pub fn table(s: &Scenario, seeds: &[u64], runs: &[SeedRun], stats: &[PhaseStats]) -> String {
    use std::fmt::Write as _;
    let mut o = String::new();
    let model = match s.robots.model {
        RobotModel::Er1 => "ER1",
        RobotModel::PointMass => "point-mass",
    };
    let _ = writeln!(
        o,
        "# {}: {} {} robots, {} seeds ({}..{}), δ = {} m\n",
        s.name,
        s.robot_count(),
        model,
        seeds.len(),
        seeds.iter().min().unwrap_or(&0),
        seeds.iter().max().unwrap_or(&0),
        s.metrics.delta
    );
    let _ = writeln!(
        o,
        "Converged: the fraction within δ ends the phase at or above {:.0}% and has stayed there \
         since the convergence time (s after the switch). Medians count seeds that never \
         converged as slowest.\n",
        100.0 * CONVERGED_FRACTION
    );
    let _ = writeln!(
        o,
        "| phase | length s | converged | median conv. s | max conv. s | min within δ | median within δ | median spacing CV | median spacing CV along contours | every contour held | median robots per contour |"
    );
    let _ = writeln!(
        o,
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
    );
    for p in stats {
        let _ = writeln!(
            o,
            "| {} | {:.0} | {}/{} | {} | {} | {} | {} | {} | {} | {}/{} | [{}] |",
            p.shape,
            p.length_s,
            p.converged,
            p.seeds,
            fmt_s(p.median_convergence_s),
            fmt_s(p.max_convergence_s),
            percent(p.min_fraction),
            percent(p.median_fraction),
            p.median_spacing_cv
                .map_or_else(|| "-".to_string(), |c| format!("{c:.2}")),
            p.median_spacing_cv_along_contour
                .map_or_else(|| "-".to_string(), |c| format!("{c:.2}")),
            p.all_contours_held,
            p.seeds,
            p.median_robots_per_contour
                .iter()
                .map(|&c| fmt_count(c))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let _ = writeln!(
        o,
        "\nPer seed: within δ at the end of each phase (convergence time in s, or `no`).\n"
    );
    let names: Vec<&str> = stats.iter().map(|p| p.shape.as_str()).collect();
    let _ = writeln!(o, "| seed | {} |", names.join(" | "));
    let _ = writeln!(o, "| ---: |{}", " ---: |".repeat(names.len()));
    for r in runs {
        let cells: Vec<String> = r
            .phases
            .iter()
            .map(|p| {
                format!(
                    "{} ({})",
                    percent(p.fraction_within_delta),
                    p.convergence_time_s
                        .map_or_else(|| "no".to_string(), |t| format!("{t:.1}"))
                )
            })
            .collect();
        let _ = writeln!(o, "| {} | {} |", r.seed, cells.join(" | "));
    }
    o
}

/// Quantile `q` of sorted `v` (linear interpolation).
fn quantile(v: &[f64], q: f64) -> f64 {
    let x = q * (v.len() - 1) as f64;
    let (i, t) = (x.floor() as usize, x - x.floor());
    if i + 1 < v.len() {
        v[i] + t * (v[i + 1] - v[i])
    } else {
        v[i]
    }
}

/// The fraction within δ against time since the switch, one panel per phase: the median over
/// the seeds as a line, the inter-quartile range and the full range as bands, 95% dashed.
pub fn plot(runs: &[SeedRun], stats: &[PhaseStats], path: &Path) -> Result<()> {
    let phases = stats.len();
    let cols = phases.clamp(1, 3);
    let rows = phases.div_ceil(cols).max(1);
    let (pw, ph) = (480u32, 300u32);
    let mut pm = Pixmap::new(pw * cols as u32, ph * rows as u32).context("picture size")?;
    pm.fill(tiny_skia::Color::WHITE);
    for (p, st) in stats.iter().enumerate() {
        let (ox, oy) = ((p % cols) as f32 * pw as f32, (p / cols) as f32 * ph as f32);
        let (left, right, top, bottom) = (
            ox + 50.0,
            ox + pw as f32 - 15.0,
            oy + 50.0,
            oy + ph as f32 - 35.0,
        );
        let len = st.length_s.max(1e-9);
        let px = |t: f64| left + (t / len) as f32 * (right - left);
        let py = |f: f64| bottom - f.clamp(0.0, 1.0) as f32 * (bottom - top);
        // Per step k, the seeds' fractions, sorted (all seeds share the controller period).
        let steps = runs.iter().map(|r| r.series[p].len()).min().unwrap_or(0);
        let mut qs: Vec<[f64; 5]> = Vec::with_capacity(steps);
        let mut times = Vec::with_capacity(steps);
        let mut col = Vec::with_capacity(runs.len());
        for k in 0..steps {
            col.clear();
            col.extend(runs.iter().map(|r| r.series[p][k].1));
            col.sort_by(f64::total_cmp);
            qs.push([0.0, 0.25, 0.5, 0.75, 1.0].map(|q| quantile(&col, q)));
            times.push(runs[0].series[p][k].0);
        }
        // Grid lines every 25% and every 10 s.
        let grid = solid(220, 220, 220, 255);
        let thin = Stroke {
            width: 1.0,
            ..Stroke::default()
        };
        let mut pb = PathBuilder::new();
        for q in [0.0, 0.25, 0.5, 0.75, 1.0] {
            pb.move_to(left, py(q));
            pb.line_to(right, py(q));
        }
        let mut t = 0.0;
        while t <= len + 1e-9 {
            pb.move_to(px(t), top);
            pb.line_to(px(t), bottom);
            t += 10.0;
        }
        if let Some(path) = pb.finish() {
            pm.stroke_path(&path, &grid, &thin, Transform::identity(), None);
        }
        let band = |lo: usize, hi: usize| {
            let mut pb = PathBuilder::new();
            for (k, q) in qs.iter().enumerate() {
                let (x, y) = (px(times[k]), py(q[hi]));
                if k == 0 {
                    pb.move_to(x, y)
                } else {
                    pb.line_to(x, y)
                }
            }
            for (k, q) in qs.iter().enumerate().rev() {
                pb.line_to(px(times[k]), py(q[lo]));
            }
            pb.close();
            pb.finish()
        };
        if let Some(path) = band(0, 4) {
            let paint = solid(60, 110, 200, 50);
            pm.fill_path(
                &path,
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
        if let Some(path) = band(1, 3) {
            let paint = solid(60, 110, 200, 90);
            pm.fill_path(
                &path,
                &paint,
                FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
        let mut pb = PathBuilder::new();
        for (k, q) in qs.iter().enumerate() {
            let (x, y) = (px(times[k]), py(q[2]));
            if k == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 2.0,
                ..Stroke::default()
            };
            pm.stroke_path(
                &path,
                &solid(20, 50, 140, 255),
                &stroke,
                Transform::identity(),
                None,
            );
        }
        // The convergence threshold.
        let mut pb = PathBuilder::new();
        pb.move_to(left, py(CONVERGED_FRACTION));
        pb.line_to(right, py(CONVERGED_FRACTION));
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: 1.5,
                dash: StrokeDash::new(vec![6.0, 4.0], 0.0),
                ..Stroke::default()
            };
            pm.stroke_path(
                &path,
                &solid(200, 30, 30, 255),
                &stroke,
                Transform::identity(),
                None,
            );
        }
        if let Some(r) = Rect::from_ltrb(left, top, right, bottom) {
            let path = PathBuilder::from_rect(r);
            pm.stroke_path(
                &path,
                &solid(0, 0, 0, 255),
                &thin,
                Transform::identity(),
                None,
            );
        }
        let (x0, y0) = (ox as u32, oy as u32);
        text(
            &mut pm,
            &format!(
                "{}: {}/{}, median {} s",
                st.shape,
                st.converged,
                st.seeds,
                fmt_s(st.median_convergence_s)
            ),
            x0 + 10,
            y0 + 8,
            2,
        );
        text(
            &mut pm,
            "within δ: median, 25-75%, range",
            x0 + 10,
            y0 + 30,
            1,
        );
        for q in [0.0, 0.5, 1.0] {
            text(
                &mut pm,
                &format!("{:>3.0}%", 100.0 * q),
                x0 + 12,
                py(q) as u32 - 4,
                1,
            );
        }
        text(&mut pm, "0", px(0.0) as u32 - 3, bottom as u32 + 6, 1);
        text(
            &mut pm,
            &format!("{len:.0} s"),
            px(len) as u32 - 24,
            bottom as u32 + 6,
            1,
        );
        text(
            &mut pm,
            "s since the switch",
            (left as u32 + right as u32) / 2 - 72,
            bottom as u32 + 18,
            1,
        );
    }
    pm.save_png(path)
        .with_context(|| format!("cannot write {}", path.display()))
}

/// JSON beside the table: the per-phase statistics and every seed's phase summaries.
#[derive(Serialize)]
struct Report<'a> {
    scenario: &'a str,
    seeds: &'a [u64],
    phases: &'a [PhaseStats],
    runs: &'a [SeedRun],
}

/// Runs the seeds and writes `table.md`, `seeds.json` and `fraction_within.png` into `out`;
/// returns the table.
pub fn seeds_report(s: &Scenario, seeds: &[u64], out: &Path) -> Result<String> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let runs = run_seeds(s, seeds)?;
    let stats = phase_stats(&runs);
    let md = table(s, seeds, &runs, &stats);
    let path = out.join("table.md");
    std::fs::write(&path, &md).with_context(|| format!("cannot write {}", path.display()))?;
    let report = Report {
        scenario: &s.name,
        seeds,
        phases: &stats,
        runs: &runs,
    };
    let path = out.join("seeds.json");
    std::fs::write(&path, serde_json::to_string_pretty(&report)? + "\n")
        .with_context(|| format!("cannot write {}", path.display()))?;
    plot(&runs, &stats, &out.join("fraction_within.png"))?;
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seed_lists_and_inclusive_ranges_parse() {
        assert_eq!(parse_seeds("1..4").unwrap(), vec![1, 2, 3, 4]);
        assert_eq!(parse_seeds("3..=3").unwrap(), vec![3]);
        assert_eq!(parse_seeds("5, 2,9").unwrap(), vec![5, 2, 9]);
        assert!(parse_seeds("4..1").is_err());
        assert!(parse_seeds("x").is_err());
    }

    #[test]
    fn median_counts_print_whole_counts_as_integers() {
        assert_eq!(fmt_count(50.0), "50");
        assert_eq!(fmt_count(30.5), "30.5");
    }

    #[test]
    fn medians_count_unconverged_seeds_as_slowest() {
        let mut v = [3.0, f64::INFINITY, 1.0];
        assert_eq!(median(&mut v), Some(3.0));
        let mut w = [2.0, 4.0];
        assert_eq!(median(&mut w), Some(3.0));
    }
}
