//! Every gain, threshold and limit of the controller, in one serde struct with documented
//! defaults and units.
//!
//! The defaults assume functions that approximate a signed distance in metres near their zero
//! contour (|∇f| ≈ 1 there), which is how the shipped shapes are fitted: then `∇(f²) ≈ 2 d n`
//! and the gradient term of eq. (3) is a spring of stiffness `2k` towards the curve.
//!
//! Two sets of defaults ([`Law`]): `spreading` (the default) adds the terms that spread
//! physical robots along the curve (`repulsion.along_contour`, the jam watch) and, for ER1s,
//! the gains that hold the curve in crowds; `paper` is the paper's law alone. A scenario's
//! `[controller] law = "paper"` picks the second; the fields it sets override either.

use serde::{Deserialize, Serialize};

use crate::error::ComponentError;

/// Which plant the controller drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum RobotKind {
    /// A fully actuated point mass, eq. (1)–(2): the command is an acceleration.
    #[default]
    PointMass,
    /// A differential-drive robot such as the ER1, eq. (10): the command is forward speed and
    /// yaw rate, and the wheel rim speeds derived from them.
    Unicycle,
}

/// Which defaults the controller's unset fields take.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Law {
    /// The paper's law with the terms that spread robots along the curve: repulsion only along
    /// the contour with a slide past blocking neighbours, the jam watch, and (ER1s) a range
    /// above the contour length per robot and a stiffer heading loop.
    #[default]
    Spreading,
    /// The paper's law alone: isotropic repulsion, no jam watch, the paper's turning law.
    Paper,
}

/// Repulsion between neighbours near the curve (the paper's `F_r`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RepulsionParams {
    /// Whether robots repel each other at all (the ER1 experiments of §V had none).
    pub enabled: bool,
    /// Gain `k_r` (m²/s²) of `F_r = k_r (1/d − 1/R) û`.
    pub gain: f64,
    /// Sensing range `R` (m): neighbours farther than this exert no force.
    pub range: f64,
    /// Band `ε` (units of f, m for distance-like functions): repulsion acts only while
    /// `|f(q_i)| < ε`.
    pub epsilon: f64,
    /// Cap on the magnitude of one neighbour's force (m/s²), so two robots that touch do not
    /// launch each other.
    pub max: f64,
    /// Spread along the contour: in the band, neighbours push only along the contour's
    /// tangent, and one nearer the curve (in the way) also slides the robot along it (see
    /// `control`). Off (the default): the paper's isotropic repulsion, which point masses
    /// slip through but physical robots stack behind.
    pub along_contour: bool,
    /// Gain of that slide (dimensionless): its magnitude per unit of the neighbour's `F_r`.
    pub slide: f64,
}

impl Default for RepulsionParams {
    fn default() -> Self {
        Self {
            enabled: true,
            gain: 0.4,
            range: 0.8,
            epsilon: 1.0,
            max: 1.5,
            along_contour: false,
            slide: 2.0,
        }
    }
}

/// Gains of the nonholonomic law, eq. (11).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UnicycleGains {
    /// `K_v` (dimensionless): forward acceleration per unit of the holonomic command projected
    /// on the heading.
    pub k_v: f64,
    /// `C_v` (1/s): damping of forward speed.
    pub c_v: f64,
    /// `K_w` (1/s²): yaw acceleration per radian of heading error `ψ − θ`.
    pub k_w: f64,
    /// `C_w` (1/s): damping of yaw rate.
    pub c_w: f64,
    /// Drive backwards when the descent direction is behind (|ψ − θ| > π/2) instead of turning
    /// round. Off by default: the paper's law turns towards ψ.
    pub bidirectional: bool,
}

impl Default for UnicycleGains {
    fn default() -> Self {
        Self {
            k_v: 1.0,
            c_v: 1.5,
            k_w: 8.0,
            c_w: 4.0,
            bidirectional: false,
        }
    }
}

/// Trap detection and random escape (§IV: robots "trapped into plain regions where the gradient
/// is close to zero" detect it and "perform some random movements to escape").
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrapParams {
    /// Whether trapped robots escape.
    pub enabled: bool,
    /// A robot is trapped when |∇f| is below this (dimensionless for distance-like f)…
    pub gradient_threshold: f64,
    /// …while |f| is above this (m).
    pub value_threshold: f64,
    /// Magnitude of the escape acceleration (m/s²), in a random direction.
    pub escape_acceleration: f64,
    /// How long one escape lasts (s).
    pub escape_duration: f64,
}

impl Default for TrapParams {
    fn default() -> Self {
        Self {
            enabled: true,
            gradient_threshold: 0.02,
            value_threshold: 0.2,
            escape_acceleration: 0.5,
            escape_duration: 2.0,
        }
    }
}

/// Jam detection and the slide along the contour: a robot that sees neighbours, is still away
/// from the curve and has made no progress in |f| for a while is blocked by them, so it slides
/// along the contour (the tangent of its level set) towards the side with fewer neighbours.
/// Like the repulsion it needs neighbour sensing, so it is off whenever the repulsion is.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct JamParams {
    /// Whether blocked robots slide (off by default: the paper has no such rule).
    pub enabled: bool,
    /// A robot farther than this from the curve (|f|, m) can be jammed…
    pub value_threshold: f64,
    /// …when |f| has not fallen by this much (m)…
    pub progress: f64,
    /// …over this long (s) with neighbours in sensing range.
    pub window: f64,
    /// Magnitude of the slide acceleration along the tangent (m/s²).
    pub acceleration: f64,
    /// How long one slide lasts (s).
    pub duration: f64,
}

impl Default for JamParams {
    fn default() -> Self {
        Self {
            enabled: false,
            value_threshold: 0.15,
            progress: 0.05,
            window: 1.5,
            acceleration: 1.5,
            duration: 3.0,
        }
    }
}

/// Moving between the pieces of a contour of several pieces, so that each piece holds robots
/// in proportion to its length (beyond the paper, where a robot stays on the piece whose
/// catchment it reaches first; off by default).
///
/// Every robot computes the contour's pieces and their lengths from the broadcast function,
/// and the even spacing `L / N` from the total length and the swarm size the broadcast is
/// addressed to. A robot that has held the curve for `settle` seconds measures its spacing
/// from the neighbours it senses on the curve ahead and behind; below `(1 − margin)` of the
/// even spacing it leaves, with the probability `1 − s / (L/N)` that would bring its piece to
/// the even spacing, for a point drawn along another piece (pieces weighted by their length
/// over their distance), drives there, and descends the function again on arrival. A robot
/// that senses no neighbour on the curve on one side is at a gap and stays.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BalanceParams {
    /// Whether robots move between pieces.
    pub enabled: bool,
    /// A robot leaves only when its spacing is below `1 − margin` of the even spacing.
    pub margin: f64,
    /// Time (s) on the curve after a broadcast or an arrival before a robot first decides.
    pub settle: f64,
    /// Time (s) between two decisions of a robot that stayed.
    pub period: f64,
    /// A robot is on the curve while |f| is below this (m).
    pub band: f64,
    /// Acceleration towards the chosen point on the other piece (m/s²).
    pub acceleration: f64,
    /// Within this distance (m) of that point the robot descends the function again.
    pub arrival: f64,
}

impl Default for BalanceParams {
    fn default() -> Self {
        Self {
            enabled: false,
            margin: 0.2,
            settle: 5.0,
            period: 12.0,
            band: 0.2,
            acceleration: 1.0,
            arrival: 0.5,
        }
    }
}

/// Saturation from the robot model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Limits {
    /// Maximum speed (m/s).
    pub speed: f64,
    /// Maximum acceleration magnitude (m/s²).
    pub acceleration: f64,
    /// Maximum yaw rate (rad/s), unicycle only.
    pub yaw_rate: f64,
    /// Maximum wheel rim speed (m/s), unicycle only.
    pub wheel_speed: f64,
    /// Distance between the wheels (m), unicycle only.
    pub track: f64,
}

impl Limits {
    /// No saturation at all (for checking the unsaturated law, e.g. its Lyapunov function).
    pub const NONE: Self = Self {
        speed: f64::INFINITY,
        acceleration: f64::INFINITY,
        yaw_rate: f64::INFINITY,
        wheel_speed: f64::INFINITY,
        track: 0.38,
    };
}

impl Default for Limits {
    fn default() -> Self {
        // ER1 figures: track 0.38 m (Player's ER1 driver), wheel speed 0.5 m/s (the driver's
        // cap of 500, read as mm/s; an estimate, see models/er1.toml).
        Self {
            speed: 0.5,
            acceleration: 1.0,
            yaw_rate: 2.5,
            wheel_speed: 0.5,
            track: 0.38,
        }
    }
}

/// All controller parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControllerParams {
    /// Which plant is driven.
    pub robot: RobotKind,
    /// Which defaults the fields a scenario does not set were taken from (see [`Law`]);
    /// the step reads the fields, not this.
    pub law: Law,
    /// Gradient gain `k` (1/s² for distance-like f) of `−k ∇(f²)`.
    pub k: f64,
    /// Damping `C` (1/s) of `−C q̇`.
    pub c: f64,
    /// Neighbour repulsion.
    pub repulsion: RepulsionParams,
    /// Nonholonomic gains.
    pub unicycle: UnicycleGains,
    /// Trap escape.
    pub trap: TrapParams,
    /// Jam detection and slide along the contour.
    pub jam: JamParams,
    /// Moving between contour pieces so that density follows their length.
    pub balance: BalanceParams,
    /// Saturation.
    pub limits: Limits,
    /// Seed of the escape RNG.
    pub seed: u64,
}

impl Default for ControllerParams {
    /// Point-mass defaults of the `spreading` law ([`ControllerParams::preset`]).
    fn default() -> Self {
        Self::preset(RobotKind::PointMass, Law::Spreading)
    }
}

impl ControllerParams {
    /// The paper's law for point masses: the base every other preset changes.
    fn paper_point_mass() -> Self {
        Self {
            robot: RobotKind::PointMass,
            law: Law::Paper,
            // A spring of 4 1/s² towards the curve, damped at ζ = 0.7.
            k: 2.0,
            c: 2.8,
            repulsion: RepulsionParams::default(),
            unicycle: UnicycleGains::default(),
            trap: TrapParams::default(),
            jam: JamParams::default(),
            balance: BalanceParams::default(),
            limits: Limits::default(),
            seed: 0,
        }
    }

    /// The defaults of one robot kind and law.
    ///
    /// `spreading` for ER1s is the setting that forms the letters on 55 ER1s (and the shape
    /// test set of `models/shapes/`): repulsion range R = 1.2 m (above the contour length per
    /// robot, so robots along a contour stay in range and push until the spacing evens out),
    /// k_r = 1, spreading along the contour with slide gain 4, the jam watch, k = 2.5, C = 3,
    /// and a heading loop K_w = 12, C_w = 5 that drives backwards when the descent direction
    /// is behind. For point masses it spreads along the contour over the paper's gains
    /// (point masses slip past each other, so they need no jam watch).
    pub fn preset(robot: RobotKind, law: Law) -> Self {
        let base = Self {
            robot,
            law,
            ..Self::paper_point_mass()
        };
        match (robot, law) {
            (_, Law::Paper) => base,
            (RobotKind::PointMass, Law::Spreading) => Self {
                repulsion: RepulsionParams {
                    along_contour: true,
                    ..base.repulsion
                },
                ..base
            },
            (RobotKind::Unicycle, Law::Spreading) => Self {
                k: 2.5,
                c: 3.0,
                unicycle: UnicycleGains {
                    k_w: 12.0,
                    c_w: 5.0,
                    bidirectional: true,
                    ..base.unicycle
                },
                repulsion: RepulsionParams {
                    range: 1.2,
                    gain: 1.0,
                    along_contour: true,
                    slide: 4.0,
                    ..base.repulsion
                },
                jam: JamParams {
                    enabled: true,
                    ..base.jam
                },
                ..base
            },
        }
    }

    /// The defaults of `robot` and of the table's `law` (`spreading` when absent), with the
    /// table's values over them: how a scenario's `[controller]` section, a Python `params`
    /// dict or an FMU's parameters are read. The table's `robot`, if any, is ignored (the robot
    /// model sets it).
    pub fn from_table(robot: RobotKind, table: &toml::Table) -> Result<Self, String> {
        let law = match table.get("law") {
            None => Law::default(),
            Some(v) => v
                .clone()
                .try_into::<Law>()
                .map_err(|_| format!("law = {v}: must be \"spreading\" or \"paper\""))?,
        };
        let mut merged = toml::Value::try_from(Self::preset(robot, law))
            .map_err(|e| format!("cannot write the defaults: {e}"))?;
        overlay(&mut merged, table);
        let mut p: Self = merged
            .try_into()
            .map_err(|e: toml::de::Error| e.message().trim().to_string())?;
        p.robot = robot;
        Ok(p)
    }
}

/// Sets every value of `over` into `base`, table by table.
fn overlay(base: &mut toml::Value, over: &toml::Table) {
    let toml::Value::Table(b) = base else {
        return;
    };
    for (k, v) in over {
        if let (Some(inner @ toml::Value::Table(_)), toml::Value::Table(t)) = (b.get_mut(k), v) {
            overlay(inner, t);
            continue;
        }
        b.insert(k.clone(), v.clone());
    }
}

fn check(field: &'static str, v: f64, ok: bool, what: &str) -> Result<(), ComponentError> {
    if v.is_nan() || !ok {
        return Err(ComponentError::InvalidParameter {
            field,
            message: format!("{v} {what}"),
        });
    }
    Ok(())
}

impl ControllerParams {
    /// Defaults for a unicycle (ER1) controller: [`Law::Spreading`].
    pub fn unicycle() -> Self {
        Self::preset(RobotKind::Unicycle, Law::Spreading)
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), ComponentError> {
        let finite_nonneg =
            |f, v: f64| check(f, v, v.is_finite() && v >= 0.0, "must be finite and >= 0");
        let positive = |f, v: f64| check(f, v, v > 0.0, "must be > 0 (infinity allowed)");
        let finite_positive =
            |f, v: f64| check(f, v, v.is_finite() && v > 0.0, "must be finite and > 0");
        finite_nonneg("k", self.k)?;
        finite_nonneg("c", self.c)?;
        finite_nonneg("repulsion.gain", self.repulsion.gain)?;
        finite_positive("repulsion.range", self.repulsion.range)?;
        positive("repulsion.epsilon", self.repulsion.epsilon)?;
        positive("repulsion.max", self.repulsion.max)?;
        finite_nonneg("repulsion.slide", self.repulsion.slide)?;
        finite_nonneg("unicycle.k_v", self.unicycle.k_v)?;
        finite_nonneg("unicycle.c_v", self.unicycle.c_v)?;
        finite_nonneg("unicycle.k_w", self.unicycle.k_w)?;
        finite_nonneg("unicycle.c_w", self.unicycle.c_w)?;
        finite_nonneg("trap.gradient_threshold", self.trap.gradient_threshold)?;
        finite_nonneg("trap.value_threshold", self.trap.value_threshold)?;
        finite_nonneg("trap.escape_acceleration", self.trap.escape_acceleration)?;
        finite_nonneg("trap.escape_duration", self.trap.escape_duration)?;
        finite_nonneg("jam.value_threshold", self.jam.value_threshold)?;
        finite_nonneg("jam.progress", self.jam.progress)?;
        positive("jam.window", self.jam.window)?;
        finite_nonneg("jam.acceleration", self.jam.acceleration)?;
        finite_nonneg("jam.duration", self.jam.duration)?;
        let b = &self.balance;
        check(
            "balance.margin",
            b.margin,
            (0.0..1.0).contains(&b.margin),
            "must be in [0, 1)",
        )?;
        finite_nonneg("balance.settle", b.settle)?;
        finite_positive("balance.period", b.period)?;
        positive("balance.band", b.band)?;
        positive("balance.acceleration", b.acceleration)?;
        finite_positive("balance.arrival", b.arrival)?;
        positive("limits.speed", self.limits.speed)?;
        positive("limits.acceleration", self.limits.acceleration)?;
        positive("limits.yaw_rate", self.limits.yaw_rate)?;
        positive("limits.wheel_speed", self.limits.wheel_speed)?;
        finite_positive("limits.track", self.limits.track)?;
        Ok(())
    }
}
