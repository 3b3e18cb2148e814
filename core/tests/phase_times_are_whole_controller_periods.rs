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
    let summaries = runner.run(2.9, |_, _| {}).unwrap();
    let last = summaries.last().unwrap();
    assert_eq!(last.end_s.to_string(), "2.9");
    assert_eq!(runner.on_period(0.1 + 0.2), 0.3);
    assert_eq!(runner.on_period(29.0 * 0.1 + 6.4), 9.3);
}
