//! The largest inputs isoswarm accepts, checked before anything is allocated, so that a
//! mistyped count is one clear error instead of an aborted process (in an FMU or in Python, the
//! host's).
//!
//! | input | limit | where it is checked |
//! |---|---|---|
//! | robots | [`MAX_ROBOTS`] | scenarios, `--robots`, controller and world construction |
//! | neighbours per robot | [`MAX_NEIGHBOURS`] | `[sensing] max_neighbours`, the controller |
//! | neighbour slots, robots × neighbours | [`MAX_NEIGHBOUR_SLOTS`] | the controller |
//! | physics steps per controller period | [`MAX_SUBSTEPS`] | `[rates]` |
//! | controller steps per run | [`MAX_STEPS`] | duration × `controller_hz` |
//! | steps of one `do_step` call | [`MAX_STEPS_PER_CALL`] | the world component, the swarm FMU |
//! | points of one densified outline | [`MAX_OUTLINE_SAMPLES`] | shape files (`points`, `rounding`) |
//! | refinement steps of one shape | [`MAX_REFINE`] | shape files (`sampling.refine`) |
//! | constraints of one fit | [`MAX_CONSTRAINTS`] | shape files (sampled and explicit), every fit |
//!
//! Each limit is far above any run that finishes in a day on one machine; the error says which
//! value broke which limit, and where the value came from. Together they keep one run's memory
//! to a few GB. The two a user could outgrow on a large machine are set from the environment:
//! `ISOSWARM_MAX_ROBOTS` and `ISOSWARM_MAX_CONSTRAINTS` (read once per process).

/// Most robots in one swarm by default ([`max_robots`]): about 2 GB of controller, world and
/// metric state.
pub const MAX_ROBOTS: usize = 1_000_000;

/// Most neighbours each robot senses.
pub const MAX_NEIGHBOURS: usize = 1024;

/// Most neighbour slots (robots × neighbours) of a controller: 16 bytes each, 1 GiB.
pub const MAX_NEIGHBOUR_SLOTS: usize = 1 << 26;

/// Most physics steps per controller period.
pub const MAX_SUBSTEPS: usize = 10_000;

/// Most controller steps in one run (a year of simulated time at 10 Hz is 3.2·10⁸).
pub const MAX_STEPS: f64 = 1e9;

/// Most steps (physics steps of a world, controller periods of a swarm) one `do_step` call
/// makes: a call that would take hours is refused rather than left to look like a hang.
pub const MAX_STEPS_PER_CALL: f64 = 1e6;

/// Checks the steps a `do_step(t, dt)` call would make, `period` apart; `what` names the period.
pub fn check_steps_per_call(dt: f64, period: f64, what: &str) -> Result<(), String> {
    let steps = dt / period;
    if steps > MAX_STEPS_PER_CALL {
        return Err(format!(
            "dt = {dt} s makes {steps:.3e} steps of the {what} {period} s in one call, above the \
             limit of {MAX_STEPS_PER_CALL:e}: call do_step more often with a shorter dt"
        ));
    }
    Ok(())
}

/// Most points one outline of a shape file is densified into (1 cm apart: 20 km of outline).
pub const MAX_OUTLINE_SAMPLES: f64 = 2e6;

/// Most refinement steps of a shape's sampling (each refits it; the shipped shapes use 20).
pub const MAX_REFINE: usize = 200;

/// Most constraints of one thin-plate-spline fit by default ([`max_constraints`]): its dense
/// (n+3)² system is 134 MB and takes seconds to solve at this size (the shipped shapes use
/// 80–180).
pub const MAX_CONSTRAINTS: usize = 4096;

/// A limit: `default`, or the value of the environment variable `var` when it is set.
fn from_env(var: &'static str, default: usize) -> Result<usize, String> {
    match std::env::var(var) {
        Err(_) => Ok(default),
        Ok(v) => v
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|&n| n > 0)
            .ok_or_else(|| format!("{var} = {v:?} is not a positive whole number")),
    }
}

/// The robot limit in force: [`MAX_ROBOTS`] unless `ISOSWARM_MAX_ROBOTS` sets another.
pub fn max_robots() -> Result<usize, String> {
    static LIMIT: std::sync::OnceLock<Result<usize, String>> = std::sync::OnceLock::new();
    LIMIT
        .get_or_init(|| from_env("ISOSWARM_MAX_ROBOTS", MAX_ROBOTS))
        .clone()
}

/// The constraint limit in force: [`MAX_CONSTRAINTS`] unless `ISOSWARM_MAX_CONSTRAINTS` sets
/// another.
pub fn max_constraints() -> Result<usize, String> {
    static LIMIT: std::sync::OnceLock<Result<usize, String>> = std::sync::OnceLock::new();
    LIMIT
        .get_or_init(|| from_env("ISOSWARM_MAX_CONSTRAINTS", MAX_CONSTRAINTS))
        .clone()
}

/// Checks a constraint count; `what` names where it came from.
pub fn check_constraints(what: &str, n: usize) -> Result<(), String> {
    let limit = max_constraints()?;
    if n > limit {
        return Err(format!(
            "{what} makes {n} constraints, above the limit of {limit} for one fit \
             (ISOSWARM_MAX_CONSTRAINTS sets it)"
        ));
    }
    Ok(())
}

/// Checks a robot count; `what` names where it came from (e.g. `[robots] count`).
pub fn check_robots(what: &str, n: usize) -> Result<(), String> {
    if n == 0 {
        return Err(format!("{what} must be at least 1, got 0"));
    }
    let limit = max_robots()?;
    if n > limit {
        return Err(format!(
            "{what} {n} is above the limit of {limit} robots (ISOSWARM_MAX_ROBOTS sets it)"
        ));
    }
    Ok(())
}

/// Checks a neighbour count per robot and the slots it makes for `robots` robots.
pub fn check_neighbours(what: &str, k: usize, robots: usize) -> Result<(), String> {
    if k > MAX_NEIGHBOURS {
        return Err(format!(
            "{what} {k} is above the limit of {MAX_NEIGHBOURS} neighbours per robot"
        ));
    }
    if robots.saturating_mul(k) > MAX_NEIGHBOUR_SLOTS {
        return Err(format!(
            "{what} {k} for {robots} robots makes {} neighbour slots, above the limit of \
             {MAX_NEIGHBOUR_SLOTS}",
            robots as u128 * k as u128
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_refuse_what_would_not_fit_and_name_the_input() {
        assert!(check_robots("count", 55).is_ok());
        assert!(check_robots("count", MAX_ROBOTS).is_ok());
        let e = check_robots("[robots] count", 1_000_000_000).unwrap_err();
        assert!(
            e.contains("[robots] count 1000000000") && e.contains("1000000"),
            "{e}"
        );
        assert!(check_robots("count", 0).unwrap_err().contains("at least 1"));
        assert!(check_neighbours("k", 8, 1000).is_ok());
        let e = check_neighbours("max_neighbours", usize::MAX, 55).unwrap_err();
        assert!(e.contains("18446744073709551615"), "{e}");
        let e = check_neighbours("max_neighbours", 1000, MAX_ROBOTS).unwrap_err();
        assert!(e.contains("neighbour slots"), "{e}");
    }
}
