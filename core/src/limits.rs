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
//! | rapier's solver iterations per physics step | [`MAX_SOLVER_ITERATIONS`] | `[rates]`, the world, the swarm FMU |
//! | controller steps per run | [`MAX_STEPS`] | duration × `controller_hz` |
//! | steps of one `do_step` call | [`MAX_STEPS_PER_CALL`] | the world component, the swarm FMU |
//! | points of one densified outline | [`MAX_OUTLINE_SAMPLES`] | shape files (`points`, `rounding`) |
//! | refinement steps of one shape | [`MAX_REFINE`] | shape files (`sampling.refine`) |
//! | constraints of one fit | [`MAX_CONSTRAINTS`] | shape files (sampled and explicit), every fit |
//! | a rate (physics, controller, an FMU's) | [`MAX_RATE_HZ`] | `[rates]`, the world, both FMUs |
//! | cells of the function grid a trace stores | [`MAX_GRID_CELLS`] | the recorder (coarsens its cell) |
//! | seeds of one `seeds` run or sweep | [`MAX_SEEDS`] | `isoswarm seeds`, sweep files |
//! | runs of one sweep (grid × seeds) | [`MAX_SWEEP_RUNS`] | sweep files, `isoswarm.Sweep` |
//! | values of one sweep axis | [`MAX_SWEEP_VALUES`] | sweep ranges and lists |
//! | bytes of a text input | [`MAX_INPUT_BYTES`] | scenario, shape, sweep files, trace metadata |
//! | memory of one run, estimated from its counts | [`max_memory`] | scenarios, the controller, the world, every fit |
//!
//! Each limit is far above any run that finishes in a day on one machine; the error says which
//! value broke which limit, and where the value came from. Counts alone do not bound memory
//! (a million robots each with a thousand neighbours), so before allocating, a run's memory is
//! estimated from its counts ([`Footprint`]) and refused above [`max_memory`], the error naming
//! the estimate. The limits a user could outgrow on a large machine are set from the
//! environment: `ISOSWARM_MAX_ROBOTS`, `ISOSWARM_MAX_CONSTRAINTS` and `ISOSWARM_MAX_MEMORY`
//! (read once per process).

/// Most robots in one swarm by default ([`max_robots`]): about 2 GB of controller, world and
/// metric state.
pub const MAX_ROBOTS: usize = 1_000_000;

/// Most neighbours each robot senses.
pub const MAX_NEIGHBOURS: usize = 1024;

/// Most neighbour slots (robots × neighbours) of a controller: 16 bytes each, 1 GiB.
pub const MAX_NEIGHBOUR_SLOTS: usize = 1 << 26;

/// Most physics steps per controller period.
pub const MAX_SUBSTEPS: usize = 10_000;

/// Most iterations of rapier's contact solver in one physics step (rapier's default is 4).
pub const MAX_SOLVER_ITERATIONS: usize = 64;

/// Checks a number of rapier solver iterations per physics step; the error says what the
/// value must be, for the caller to put after the input's name.
pub fn check_solver_iterations(n: i64) -> Result<(), String> {
    if !(1..=MAX_SOLVER_ITERATIONS as i64).contains(&n) {
        return Err(format!(
            "must be 1 to {MAX_SOLVER_ITERATIONS} solver iterations per physics step, got {n}"
        ));
    }
    Ok(())
}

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

/// Highest rate (Hz) of a physics step, a controller period or an FMU's internal step: a
/// microsecond step, far finer than the ER1's dynamics need, and a bound on the work one
/// simulated second can ask for.
pub const MAX_RATE_HZ: f64 = 1e6;

/// Checks a rate given in Hz; `what` names it (e.g. `physics_hz`).
pub fn check_rate(what: &str, hz: f64) -> Result<(), String> {
    if !(hz.is_finite() && hz > 0.0) {
        return Err(format!("{what} must be a finite rate > 0 Hz, got {hz}"));
    }
    if hz > MAX_RATE_HZ {
        return Err(format!(
            "{what} {hz} Hz is above the limit of {MAX_RATE_HZ:e} Hz"
        ));
    }
    Ok(())
}

/// Checks a controller rate and a physics rate together: each rate, and at most
/// [`MAX_SUBSTEPS`] physics steps per controller period.
pub fn check_rates(controller_hz: f64, physics_hz: f64) -> Result<(), String> {
    check_rate("controller_hz", controller_hz)?;
    check_rate("physics_hz", physics_hz)?;
    if physics_hz / controller_hz > MAX_SUBSTEPS as f64 {
        return Err(format!(
            "physics_hz ({physics_hz}) over controller_hz ({controller_hz}) is more than \
             {MAX_SUBSTEPS} physics steps per controller period"
        ));
    }
    Ok(())
}

/// Checks a run of `seconds` of simulated time at `hz` controller steps per second against
/// [`MAX_STEPS`]; `what` names the input that set the time (e.g. `until`).
pub fn check_run_length(what: &str, seconds: f64, hz: f64) -> Result<(), String> {
    if !seconds.is_finite() {
        return Err(format!("{what} must be a finite time in s, got {seconds}"));
    }
    let steps = seconds * hz;
    if steps > MAX_STEPS {
        return Err(format!(
            "{what} {seconds} s at controller_hz {hz} makes {steps:.3e} controller steps, above \
             the limit of {MAX_STEPS:.0e}"
        ));
    }
    Ok(())
}

/// Most cells of the grid of f a trace stores at each function switch (64 MB of FLOAT32): the
/// recorder coarsens its cell ([`grid_cell`]) to stay below it, so a scaled-up arena keeps a
/// viewable field instead of a grid of billions of cells.
pub const MAX_GRID_CELLS: usize = 1 << 24;

/// The cell (m) of a grid over `width` × `height` m: `resolution`, coarsened just enough that
/// the grid has at most [`MAX_GRID_CELLS`] cells.
pub fn grid_cell(width: f64, height: f64, resolution: f64) -> f64 {
    let cells = |r: f64| (width / r).ceil().max(1.0) * (height / r).ceil().max(1.0);
    let mut r = resolution;
    if cells(r) > MAX_GRID_CELLS as f64 {
        r = (width * height / MAX_GRID_CELLS as f64).sqrt();
        while cells(r) > MAX_GRID_CELLS as f64 {
            r *= 1.001;
        }
    }
    r
}

/// Cells of the grid [`grid_cell`] lays over `width` × `height` m.
pub fn grid_cells(width: f64, height: f64, resolution: f64) -> usize {
    let r = grid_cell(width, height, resolution);
    ((width / r).ceil().max(1.0) * (height / r).ceil().max(1.0)) as usize
}

/// Most seeds of one `isoswarm seeds` run or one sweep.
pub const MAX_SEEDS: usize = 100_000;

/// Most values of one axis of a sweep (a range's steps or a list).
pub const MAX_SWEEP_VALUES: usize = 100_000;

/// Most runs of one sweep (grid points × seeds): each leaves a file in its `runs/` folder.
pub const MAX_SWEEP_RUNS: usize = 1_000_000;

/// Checks a count of seeds; `what` names where they came from (e.g. `--seeds 1..100`).
pub fn check_seeds(what: &str, n: u128) -> Result<(), String> {
    if n > MAX_SEEDS as u128 {
        return Err(format!(
            "{what} makes {n} seeds, above the limit of {MAX_SEEDS} seeds of one run"
        ));
    }
    Ok(())
}

/// Most bytes of one text input (a scenario, a shape, a sweep file, a trace's metadata),
/// checked before it is read: the largest shipped file is a few kB.
pub const MAX_INPUT_BYTES: u64 = 16 << 20;

/// Reads the text file `path` whole, refusing what is not a regular file (a device, a FIFO,
/// a folder) and anything above [`MAX_INPUT_BYTES`], before reading it. The error does not
/// repeat the path (callers name it): "not a regular file (a FIFO)", "… bytes, above the limit".
pub fn read_text(path: &std::path::Path) -> std::io::Result<String> {
    use std::io::{Error, ErrorKind, Read as _};
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(Error::new(
            ErrorKind::InvalidInput,
            format!("not a regular file ({}): give a file", file_kind(&meta)),
        ));
    }
    let too_big = |len: u64| {
        Error::new(
            ErrorKind::InvalidData,
            format!("{len} bytes, above the limit of {MAX_INPUT_BYTES} bytes for a text input"),
        )
    };
    if meta.len() > MAX_INPUT_BYTES {
        return Err(too_big(meta.len()));
    }
    let f = std::fs::File::open(path)?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    // The file can grow between the check and the read (one being written): bounded anyway.
    f.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_big(bytes.len() as u64));
    }
    String::from_utf8(bytes).map_err(|e| {
        Error::new(
            ErrorKind::InvalidData,
            format!(
                "not UTF-8 text (byte {} is not)",
                e.utf8_error().valid_up_to()
            ),
        )
    })
}

/// What kind of file `meta` describes, in words.
pub fn file_kind(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a folder"
    } else if t.is_file() {
        "a regular file"
    } else {
        "a special file"
    }
}

/// The counts a run's memory grows with, for an estimate before anything is allocated.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Footprint {
    /// Robots.
    pub robots: usize,
    /// Neighbours sensed per robot.
    pub neighbours: usize,
    /// Whether the robots are ER1 bodies in the rapier world (point masses otherwise).
    pub physics: bool,
    /// Cells of the function grids the run samples (the trace's grid and the contour's).
    pub grid_cells: usize,
    /// Constraints of the largest fit.
    pub constraints: usize,
}

// The constants below are upper bounds fitted to the peak resident memory of
// `isoswarm run SCENARIO --robots N --duration 0.3` (`/usr/bin/time -f %M`, ci profile):
// grasp_point_mass 123 MB at N = 20,000 and 397 MB at 100,000; grasp (ER1) 176 MB and 556 MB.
// The estimate is 138/505 MB and 232/719 MB there: within a third above, never below.

/// Bytes of a run whatever its counts: the program, the shapes, the trace writer's buffers.
pub const BASE_BYTES: f64 = 64e6;
/// Bytes per robot of the controller, the point-mass plant, the metrics and the trace.
pub const BYTES_PER_ROBOT: f64 = 2500.0;
/// Bytes per robot added by an ER1 body in the rapier world (body, collider, wheel model).
pub const BYTES_PER_ER1: f64 = 1500.0;
/// Bytes per neighbour slot: the sensed offsets in the world's frame and the controller's copy.
pub const BYTES_PER_NEIGHBOUR_SLOT: f64 = 48.0;
/// Bytes per grid cell: the samples, their FLOAT32 copy and its base64 text in the trace.
pub const BYTES_PER_GRID_CELL: f64 = 12.0;

impl Footprint {
    /// The estimated peak memory (bytes) of these counts.
    pub fn bytes(&self) -> f64 {
        let n = self.robots as f64;
        let per_robot = BYTES_PER_ROBOT + if self.physics { BYTES_PER_ER1 } else { 0.0 };
        let m = self.constraints as f64 + 3.0;
        // A fit holds its dense (n+3)² system and its LU factors.
        let fit = if self.constraints > 0 {
            2.0 * 8.0 * m * m
        } else {
            0.0
        };
        BASE_BYTES
            + n * per_robot
            + n * self.neighbours as f64 * BYTES_PER_NEIGHBOUR_SLOT
            + self.grid_cells as f64 * BYTES_PER_GRID_CELL
            + fit
    }
}

/// Memory (bytes) one run may be estimated to need: `ISOSWARM_MAX_MEMORY` (bytes, or with a
/// `K`, `M`, `G` or `T` suffix) when set, otherwise the machine's physical memory (16 GiB
/// where it cannot be read).
pub fn max_memory() -> Result<u64, String> {
    static LIMIT: std::sync::OnceLock<Result<u64, String>> = std::sync::OnceLock::new();
    LIMIT
        .get_or_init(|| match std::env::var("ISOSWARM_MAX_MEMORY") {
            Ok(v) => parse_bytes(&v).ok_or_else(|| {
                format!("ISOSWARM_MAX_MEMORY = {v:?} is not a positive size in bytes (e.g. 8G)")
            }),
            Err(_) => Ok(physical_memory().unwrap_or(16 << 30)),
        })
        .clone()
}

fn parse_bytes(v: &str) -> Option<u64> {
    let v = v.trim();
    let (num, mult) = match v.char_indices().last()? {
        (i, c) if c.is_ascii_alphabetic() => {
            let m: u64 = match c.to_ascii_uppercase() {
                'K' => 1 << 10,
                'M' => 1 << 20,
                'G' => 1 << 30,
                'T' => 1 << 40,
                _ => return None,
            };
            (&v[..i], m)
        }
        _ => (v, 1),
    };
    let n: f64 = num.trim().parse().ok()?;
    let b = n * mult as f64;
    (b.is_finite() && b >= 1.0 && b < u64::MAX as f64).then_some(b as u64)
}

/// The machine's physical memory (Linux: `MemTotal` of /proc/meminfo).
fn physical_memory() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = text.lines().find(|l| l.starts_with("MemTotal:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// A size in bytes for people: `3.1 GB`.
pub fn human_bytes(b: f64) -> String {
    if b >= 1e9 {
        format!("{:.1} GB", b / 1e9)
    } else if b >= 1e6 {
        format!("{:.1} MB", b / 1e6)
    } else {
        format!("{:.0} kB", b / 1e3)
    }
}

/// Refuses counts whose estimated memory ([`Footprint::bytes`]) is above [`max_memory`];
/// `what` names the input (e.g. `scenario 'grasp'`). The error names the estimate and the
/// counts it came from.
pub fn check_memory(what: &str, f: &Footprint) -> Result<(), String> {
    let limit = max_memory()?;
    let need = f.bytes();
    if need > limit as f64 {
        let mut counts = Vec::new();
        if f.robots > 0 {
            counts.push(format!(
                "{} {} robots × {} neighbours",
                f.robots,
                if f.physics { "ER1" } else { "point-mass" },
                f.neighbours
            ));
        }
        if f.grid_cells > 0 {
            counts.push(format!("{} grid cells", f.grid_cells));
        }
        if f.constraints > 0 {
            counts.push(format!("a fit of {} constraints", f.constraints));
        }
        return Err(format!(
            "{what}: {} would need an estimated {} of memory, above the {} this process may use \
             (ISOSWARM_MAX_MEMORY sets it)",
            counts.join(", "),
            human_bytes(need),
            human_bytes(limit as f64)
        ));
    }
    Ok(())
}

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
    check_memory(
        what,
        &Footprint {
            constraints: n,
            ..Footprint::default()
        },
    )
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

/// [`check_robots`], [`check_neighbours`] and [`check_memory`] for a swarm of `robots` robots
/// sensing `k` neighbours each (no robots is fine: a swarm may start empty and grow); `what`
/// names the face (e.g. `the world`).
pub fn check_swarm(what: &str, robots: usize, k: usize, physics: bool) -> Result<(), String> {
    if robots > 0 {
        check_robots("robots", robots).map_err(|e| format!("{what}: {e}"))?;
    }
    check_neighbours("max_neighbours", k, robots).map_err(|e| format!("{what}: {e}"))?;
    check_memory(
        what,
        &Footprint {
            robots,
            neighbours: k,
            physics,
            ..Footprint::default()
        },
    )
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

    #[test]
    fn a_grid_is_coarsened_to_the_cell_limit_and_no_further() {
        assert_eq!(grid_cell(24.0, 24.0, 0.2), 0.2);
        assert_eq!(grid_cells(24.0, 24.0, 0.2), 120 * 120);
        // The grasp arena grown for a million robots: 3,236 m a side.
        let r = grid_cell(3236.0, 3236.0, 0.2);
        let cells = grid_cells(3236.0, 3236.0, 0.2);
        assert!(
            cells <= MAX_GRID_CELLS && cells as f64 > 0.99 * MAX_GRID_CELLS as f64,
            "{cells}"
        );
        assert!(r > 0.7 && r < 0.8, "{r}");
    }

    #[test]
    fn rates_and_run_lengths_beyond_the_limits_are_refused() {
        assert!(check_solver_iterations(1).is_ok());
        assert!(check_solver_iterations(64).is_ok());
        for bad in [0, -1, 65] {
            let e = check_solver_iterations(bad).unwrap_err();
            assert!(e.starts_with("must be 1 to 64"), "{e}");
            assert!(e.ends_with(&format!("got {bad}")), "{e}");
        }
        assert!(check_rates(10.0, 60.0).is_ok());
        let e = check_rates(10.0, 1e9).unwrap_err();
        assert!(
            e.contains("physics_hz 1000000000 Hz is above the limit"),
            "{e}"
        );
        let e = check_rates(1e5, 2e5 * 100.0).unwrap_err();
        assert!(e.contains("physics_hz"), "{e}");
        assert!(check_rate("x", f64::NAN).is_err() && check_rate("x", 0.0).is_err());
        assert!(check_run_length("until", 300.0, 10.0).is_ok());
        let e = check_run_length("until", 1e12, 10.0).unwrap_err();
        assert!(
            e.contains("until 1000000000000 s") && e.contains("1e9"),
            "{e}"
        );
        assert!(check_seeds("s", MAX_SEEDS as u128).is_ok());
        assert!(
            check_seeds("s", 1 << 40)
                .unwrap_err()
                .contains("1099511627776 seeds")
        );
    }

    #[test]
    fn a_memory_estimate_grows_with_every_count() {
        let base = Footprint {
            robots: 1000,
            neighbours: 8,
            physics: false,
            grid_cells: 10_000,
            constraints: 100,
        };
        let more = |f: Footprint| assert!(f.bytes() > base.bytes(), "{f:?}");
        more(Footprint {
            robots: 2000,
            ..base
        });
        more(Footprint {
            neighbours: 16,
            ..base
        });
        more(Footprint {
            physics: true,
            ..base
        });
        more(Footprint {
            grid_cells: 20_000,
            ..base
        });
        more(Footprint {
            constraints: 200,
            ..base
        });
        // A fit of n constraints holds two dense (n+3)² systems of f64.
        let fit = Footprint {
            constraints: 4096,
            ..Footprint::default()
        };
        assert!((fit.bytes() - BASE_BYTES - 16.0 * 4099f64.powi(2)).abs() < 1.0);
        assert_eq!(parse_bytes("8G"), Some(8 << 30));
        assert_eq!(parse_bytes(" 512m "), Some(512 << 20));
        assert_eq!(parse_bytes("1000"), Some(1000));
        assert_eq!(parse_bytes("lots"), None);
        assert_eq!(parse_bytes("0"), None);
        assert_eq!(human_bytes(6.4e9), "6.4 GB");
    }

    #[test]
    fn special_and_oversized_files_are_refused_before_they_are_read() {
        let e = read_text(std::path::Path::new("/dev/zero")).unwrap_err();
        assert!(
            e.to_string().contains("not a regular file (a device)"),
            "{e}"
        );
        let e = read_text(std::path::Path::new("/")).unwrap_err();
        assert!(e.to_string().contains("(a folder)"), "{e}");
        let dir = std::env::temp_dir().join(format!("isoswarm-read-text-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let big = dir.join("big.toml");
        std::fs::File::create(&big)
            .unwrap()
            .set_len(MAX_INPUT_BYTES + 1)
            .unwrap();
        let e = read_text(&big).unwrap_err();
        assert!(
            e.to_string().contains("16777217 bytes, above the limit"),
            "{e}"
        );
        let bad = dir.join("bad.toml");
        std::fs::write(&bad, b"name = \"\xff\"").unwrap();
        assert!(
            read_text(&bad)
                .unwrap_err()
                .to_string()
                .contains("not UTF-8")
        );
        std::fs::write(&bad, "name = 'ok'").unwrap();
        assert_eq!(read_text(&bad).unwrap(), "name = 'ok'");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
