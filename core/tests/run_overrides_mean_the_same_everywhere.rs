//! The overrides every face passes (`--robots`, `--duration`, `--seed`, or the same keywords in
//! Python) change a scenario one way: more robots grow the start region and the arena to keep
//! the density, fewer only change the count, and values that cannot make sense are refused.

use isoswarm_core::pointmass::InitialDistribution;
use isoswarm_core::scenario::{Overrides, Scenario};

fn region_width(s: &Scenario) -> f64 {
    match &s.robots.initial {
        InitialDistribution::Uniform { region, .. } => region.width(),
        _ => panic!("grasp starts uniform"),
    }
}

#[test]
fn more_robots_keep_the_density_and_fewer_only_change_the_count() {
    let base = Scenario::builtin("grasp").unwrap();
    let (n0, w0, a0) = (base.robot_count(), region_width(&base), base.arena.width());

    let mut more = base.clone();
    let k = more
        .apply(&Overrides {
            robots: Some(4 * n0),
            ..Overrides::default()
        })
        .unwrap()
        .expect("the region grows");
    assert!((k - 2.0).abs() < 1e-12);
    assert_eq!(more.robot_count(), 4 * n0);
    assert!((region_width(&more) - 2.0 * w0).abs() < 1e-9);
    assert!((more.arena.width() - 2.0 * a0).abs() < 1e-9);

    let mut fewer = base.clone();
    let grew = fewer
        .apply(&Overrides {
            robots: Some(10),
            duration: Some(12.5),
            seed: Some(7),
        })
        .unwrap();
    assert_eq!(grew, None);
    assert_eq!(
        (fewer.robot_count(), fewer.duration_s(), fewer.seed),
        (10, 12.5, 7)
    );
    assert_eq!(region_width(&fewer), w0);
}

#[test]
fn zero_robots_and_a_duration_that_is_not_positive_are_refused_untouched() {
    let base = Scenario::builtin("grasp").unwrap();
    for (o, says) in [
        (
            Overrides {
                robots: Some(0),
                seed: Some(3),
                ..Overrides::default()
            },
            "robots must be at least 1",
        ),
        (
            Overrides {
                duration: Some(f64::NAN),
                ..Overrides::default()
            },
            "duration must be a positive number",
        ),
        (
            Overrides {
                duration: Some(-1.0),
                ..Overrides::default()
            },
            "duration must be a positive number",
        ),
    ] {
        let mut s = base.clone();
        let e = s.apply(&o).unwrap_err();
        assert!(e.to_string().contains(says), "{e}");
        assert_eq!((s.seed, s.robot_count()), (base.seed, base.robot_count()));
    }
}
