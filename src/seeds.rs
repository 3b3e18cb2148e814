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
        // Counted before anything is allocated: `0..10^12` is one line, not an abort.
        isoswarm_core::limits::check_seeds(&format!("--seeds {s}"), (b - a) as u128 + 1)
            .map_err(anyhow::Error::msg)?;
        (a..=b).collect()
    } else {
        isoswarm_core::limits::check_seeds(&format!("--seeds {s}"), s.split(',').count() as u128)
            .map_err(anyhow::Error::msg)?;
        s.split(',')
            .map(|t| t.trim().parse().with_context(|| format!("bad seed {t:?}")))
            .collect::<Result<_>>()?
    };
    if seeds.is_empty() {
        bail!("no seeds in {s:?}");
    }
    // A seed run twice would count twice in every median (sweeps refuse it too).
    let mut seen = std::collections::BTreeSet::new();
    if let Some(d) = seeds.iter().find(|&&x| !seen.insert(x)) {
        bail!("seed {d} is listed twice in --seeds {s}");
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
    /// Median of the largest empty arc along a contour piece over its mean spacing (worst
    /// piece of each seed; 1 when evenly spread).
    pub median_largest_gap_ratio: Option<f64>,
    /// Seeds in which every connected piece of the zero contour ended with a robot within δ
    /// of it (for two ellipses: the group split onto both).
    pub all_contours_held: usize,
    /// Per contour piece, the median over seeds of the robots within δ of it (in JSON a
    /// whole median is an integer, `55`, a median between two counts a half, `30.5`).
    #[serde(serialize_with = "counts_as_integers")]
    pub median_robots_per_contour: Vec<f64>,
}

/// Median counts as JSON numbers: whole ones as integers.
fn counts_as_integers<S: serde::Serializer>(v: &[f64], s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq;
    let mut seq = s.serialize_seq(Some(v.len()))?;
    for &c in v {
        if c.fract() == 0.0 && (0.0..9.0e15).contains(&c) {
            seq.serialize_element(&(c as u64))?;
        } else {
            seq.serialize_element(&c)?;
        }
    }
    seq.end()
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
            let mut gap: Vec<f64> = all.iter().filter_map(|s| s.largest_gap_ratio).collect();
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
                median_largest_gap_ratio: median(&mut gap),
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
        "| phase | length s | converged | median conv. s | max conv. s | min within δ | median within δ | median spacing CV | median spacing CV along contours | median largest gap / spacing | every contour held | median robots per contour |"
    );
    let _ = writeln!(
        o,
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
    );
    for p in stats {
        let _ = writeln!(
            o,
            "| {} | {:.0} | {}/{} | {} | {} | {} | {} | {} | {} | {} | {}/{} | [{}] |",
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
            p.median_largest_gap_ratio
                .map_or_else(|| "-".to_string(), |c| format!("{c:.1}")),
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

/// The fraction within δ against time since the switch, one panel per phase (see
/// [`isoswarm_figures::fraction_within_plot`]), into `path` and its SVG twin.
pub fn plot(runs: &[SeedRun], stats: &[PhaseStats], path: &Path) -> Result<()> {
    let panels: Vec<isoswarm_figures::SeedPanel> = stats
        .iter()
        .enumerate()
        .map(|(p, st)| isoswarm_figures::SeedPanel {
            title: format!(
                "{}: {}/{} converged, median {} s",
                st.shape,
                st.converged,
                st.seeds,
                fmt_s(st.median_convergence_s)
            ),
            length_s: st.length_s,
            series: runs.iter().map(|r| r.series[p].clone()).collect(),
        })
        .collect();
    isoswarm_figures::fraction_within_plot(&panels, CONVERGED_FRACTION, path)?;
    Ok(())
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
