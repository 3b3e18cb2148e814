//! A phase summary reports its times as whole controller periods: the decimal a table prints
//! (9.3 s), not the float noise of adding 0.1 s steps (9.299999999999997 s).
use isoswarm_core::scenario::{Overrides, Scenario};
use isoswarm_core::sim::point_mass_runner;

#[test]
fn phase_times_are_the_nearest_doubles_to_whole_periods() {
    let mut s = Scenario::builtin("grasp_point_mass").unwrap();
    s.apply(&Overrides {
        robots: Some(12),
        duration: Some(2.9),
        seed: None,
    })
    .unwrap();
    let (mut runner, _) = point_mass_runner(&s).unwrap();
    let mut times = Vec::new();
    let summaries = runner.run(2.9, |_, m| times.push(m.metrics.t)).unwrap();
    // Each step's metrics too: 29 × 0.1 is 2.9000000000000004, the metrics say 2.9.
    assert_eq!(times.len(), 29);
    for (k, t) in times.iter().enumerate() {
        assert_eq!(
            t.to_string(),
            format!("{}", (k as f64 + 1.0) / 10.0),
            "step {k}"
        );
    }
    let last = summaries.last().unwrap();
    assert_eq!(last.end_s.to_string(), "2.9");
    assert_eq!(runner.on_period(0.1 + 0.2), 0.3);
    assert_eq!(runner.on_period(29.0 * 0.1 + 6.4), 9.3);
}
