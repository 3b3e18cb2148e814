//! §IV, Fig. 5 and 7: 55 robots on each of G, R, A, S, P, and 80 on LUIZ, from a roughly
//! uniform start, reach at least 95% within δ inside 30 s of simulated time and stay there.
//! Gains and plant come from the shipped `grasp_point_mass` scenario.
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::point_mass_runner;
use toml::Spanned;

fn letter(shape: &str, robots: usize, seed: u64) -> (f64, Option<f64>) {
    let mut s = Scenario::builtin("grasp_point_mass").unwrap();
    s.schedule.truncate(1);
    s.schedule[0].shape = Spanned::new(0..0, shape.to_string());
    s.duration = Spanned::new(0..0, 30.0);
    s.robots.count = Spanned::new(0..0, robots);
    s.seed = seed;
    if shape == "LUIZ" {
        s.arena = isoswarm_core::contour::Bounds {
            min_x: -15.0,
            min_y: -10.0,
            max_x: 15.0,
            max_y: 10.0,
        };
        s.robots.initial = isoswarm_core::pointmass::InitialDistribution::Uniform {
            region: isoswarm_core::contour::Bounds {
                min_x: -13.0,
                min_y: -6.0,
                max_x: 13.0,
                max_y: 6.0,
            },
            min_separation: 0.6,
        };
    }
    let (mut run, _) = point_mass_runner(&s).unwrap();
    let phases = run.run(30.0, |_, _| {}).unwrap();
    (
        phases[0].fraction_within_delta,
        phases[0].convergence_time_s,
    )
}

#[test]
fn grasp_letters_form_within_30_seconds() {
    for seed in [1, 2] {
        for shape in ["G", "R", "A", "S", "P"] {
            let (frac, conv) = letter(shape, 55, seed);
            assert!(
                frac >= 0.95 && conv.is_some_and(|t| t <= 30.0),
                "{shape} seed {seed}: {:.1}% within δ, converged at {conv:?}",
                100.0 * frac
            );
        }
    }
}

#[test]
fn luiz_forms_within_30_seconds() {
    for seed in [1, 2] {
        let (frac, conv) = letter("LUIZ", 80, seed);
        assert!(
            frac >= 0.95 && conv.is_some(),
            "LUIZ seed {seed}: {:.1}% within δ, converged at {conv:?}",
            100.0 * frac
        );
    }
}
