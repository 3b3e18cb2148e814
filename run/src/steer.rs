//! Changes asked for while a run goes on (a live viewer's request, a Python call), applied
//! between two controller steps, so that they take effect at the next controller period as a
//! scheduled switch does, and are recorded as one: new parameters on
//! `/controller/parameters`, a switch as a function broadcast (a shape the run did not know
//! carried in full), so the run replays bit for bit.
//!
//! Every change is checked before anything is touched: a refused one changes nothing.

use isoswarm_core::component::{Causality, Component, ValueType, Variability};
use isoswarm_core::implicit::Similarity;
use isoswarm_core::pointmass::PointMassWorld;
use isoswarm_core::shapes::Shape;
use isoswarm_core::sim::{Plant, Runner};
use isoswarm_core::{LibraryEntry, SwarmController};
use isoswarm_trace::live::{Steer, TunableParameter};
use isoswarm_world::{Er1Plant, RobotId, RobotPose};

use crate::draw::Drawings;
use isoswarm_core::contour::Bounds;

/// The run setting listed with the controller's tunable parameters: δ of the metrics (m).
pub const DELTA: &str = "metrics.delta";

/// Robots joining and leaving a plant's slots.
pub trait Slots {
    /// Puts a robot at rest at (`x`, `y`) heading `theta` in a free slot; returns the slot.
    /// With `grow`, a plant with no free slot gets a new one (the controller grows with it);
    /// without, it is refused (a trace holds one robot count).
    fn add_robot(&mut self, x: f64, y: f64, theta: f64, grow: bool) -> Result<usize, String>;
    /// Takes the robot out of `slot` (the slot becomes free).
    fn remove_robot(&mut self, slot: usize) -> Result<(), String>;
    /// Whether `slot` holds a robot now (the plant's truth may say so only after a step).
    fn occupied(&self, slot: usize) -> bool;
    /// A robot's size across (m): no drawn outline may be narrower.
    fn robot_diameter(&self) -> f64;
}

fn check_pose(x: f64, y: f64, theta: f64) -> Result<(), String> {
    if x.is_finite() && y.is_finite() && theta.is_finite() {
        Ok(())
    } else {
        Err(format!("the pose ({x}, {y}, {theta}) must be finite"))
    }
}

fn no_free_slot() -> String {
    "no free slot: every slot holds a robot, and a new slot would change the recorded robot \
     count; remove a robot first"
        .into()
}

fn check_slot(slot: usize, n: usize) -> Result<(), String> {
    if slot < n {
        Ok(())
    } else {
        Err(format!("slot {slot} is not a robot slot (0..{n})"))
    }
}

impl Slots for Runner<PointMassWorld> {
    fn add_robot(&mut self, x: f64, y: f64, theta: f64, grow: bool) -> Result<usize, String> {
        check_pose(x, y, theta)?;
        if !grow && self.plant.truth().active.iter().all(|&a| a) {
            return Err(no_free_slot());
        }
        let slot = self.plant.add_robot(x, y);
        if self.plant.len() > self.controller.robots() {
            self.controller.resize(self.plant.len());
        }
        Ok(slot)
    }

    fn remove_robot(&mut self, slot: usize) -> Result<(), String> {
        check_slot(slot, self.plant.len())?;
        self.plant.remove_robot(slot);
        Ok(())
    }

    fn occupied(&self, slot: usize) -> bool {
        self.plant
            .truth()
            .active
            .get(slot)
            .copied()
            .unwrap_or(false)
    }

    fn robot_diameter(&self) -> f64 {
        2.0 * self.plant.params.radius
    }
}

impl Slots for Runner<Er1Plant> {
    fn add_robot(&mut self, x: f64, y: f64, theta: f64, grow: bool) -> Result<usize, String> {
        check_pose(x, y, theta)?;
        let w = &self.plant.world;
        if !grow && (0..w.slot_count()).all(|i| w.is_active(RobotId(i as u32))) {
            return Err(no_free_slot());
        }
        let id = self
            .plant
            .world
            .add_robot(RobotPose::new(x, y, theta))
            .map_err(|e| e.to_string())?;
        if self.plant.world.slot_count() > self.controller.robots() {
            self.controller.resize(self.plant.world.slot_count());
        }
        Ok(id.index())
    }

    fn remove_robot(&mut self, slot: usize) -> Result<(), String> {
        check_slot(slot, self.plant.world.slot_count())?;
        self.plant
            .world
            .remove_robot(RobotId(slot as u32))
            .map_err(|e| e.to_string())
    }

    fn occupied(&self, slot: usize) -> bool {
        slot < self.plant.world.slot_count() && self.plant.world.is_active(RobotId(slot as u32))
    }

    fn robot_diameter(&self) -> f64 {
        let r = &self.plant.world.config().robot;
        r.footprint_length.max(r.footprint_width)
    }
}

/// The tunable parameters of the run: the controller's (by variable name) and [`DELTA`].
pub fn tunable_parameters<P>(r: &Runner<P>) -> Vec<TunableParameter> {
    let c = &r.controller;
    let mut out: Vec<TunableParameter> = c
        .table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        .filter_map(|v| {
            let mut x = [0.0];
            let mut b = [false];
            let (value, boolean) = match v.value_type {
                ValueType::Real => (
                    c.get_real(v.value_reference, 0, &mut x)
                        .ok()
                        .map(|_| x[0])?,
                    false,
                ),
                ValueType::Boolean => (
                    c.get_boolean(v.value_reference, 0, &mut b)
                        .ok()
                        .map(|_| f64::from(u8::from(b[0])))?,
                    true,
                ),
                ValueType::Integer => return None,
            };
            Some(TunableParameter {
                name: v.name.clone(),
                value,
                boolean,
            })
        })
        .collect();
    out.push(TunableParameter {
        name: DELTA.into(),
        value: r.settings.delta,
        boolean: false,
    });
    out
}

/// Sets each named value (all or none): the controller's tunable parameters through its
/// variable table (so the same checks as every face), and [`DELTA`].
fn set_parameters<P>(r: &mut Runner<P>, values: &[(String, f64)]) -> Result<String, String> {
    let before = *r.controller.params();
    let delta = r.settings.delta;
    let result = values.iter().try_for_each(|(name, v)| set_one(r, name, *v));
    match result {
        Ok(()) => Ok(values
            .iter()
            .map(|(n, v)| format!("{n} = {v}"))
            .collect::<Vec<_>>()
            .join(", ")),
        Err(e) => {
            r.controller
                .set_params(before)
                .expect("the parameters in force were valid");
            r.settings.delta = delta;
            Err(e)
        }
    }
}

fn set_one<P>(r: &mut Runner<P>, name: &str, v: f64) -> Result<(), String> {
    if name == DELTA {
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("{DELTA} = {v} must be finite and > 0 (m)"));
        }
        r.settings.delta = v;
        return Ok(());
    }
    let c: &mut SwarmController = &mut r.controller;
    let Some(var) = c.table().by_name(name).cloned() else {
        let tunable: Vec<String> = tunable_names(c);
        return Err(format!(
            "unknown parameter '{name}': the tunable ones are {}, {DELTA}",
            tunable.join(", ")
        ));
    };
    if var.causality != Causality::Parameter || var.variability != Variability::Tunable {
        return Err(format!(
            "parameter '{name}' is not tunable ({} {}): it is fixed when the run starts",
            var.causality.as_str(),
            var.variability.as_str()
        ));
    }
    if !v.is_finite() {
        return Err(format!("parameter '{name}' = {v} must be finite"));
    }
    let done = match var.value_type {
        ValueType::Real => c.set_real(var.value_reference, 0, &[v]),
        ValueType::Boolean if v == 0.0 || v == 1.0 => {
            c.set_boolean(var.value_reference, 0, &[v == 1.0])
        }
        ValueType::Boolean => return Err(format!("parameter '{name}' is a boolean, got {v}")),
        ValueType::Integer => return Err(format!("parameter '{name}' is not tunable")),
    };
    done.map_err(|e| format!("parameter '{name}': {e}"))
}

fn tunable_names(c: &SwarmController) -> Vec<String> {
    c.table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable)
        .map(|v| v.name.clone())
        .collect()
}

/// The shape `name` as a library entry: one of the run's library, else a shipped shape.
/// Names only: a viewer never makes the run read a file.
fn find_shape(c: &SwarmController, name: &str) -> Result<(i64, Option<LibraryEntry>), String> {
    if let Some(i) = c.library().iter().position(|e| e.name == name) {
        return Ok((i as i64, None));
    }
    if Shape::builtin_names().contains(&name) {
        let s = Shape::builtin(name).map_err(|e| e.to_string())?;
        return Ok((
            c.library().len() as i64,
            Some(LibraryEntry {
                name: name.to_string(),
                function: s.function,
            }),
        ));
    }
    Err(format!(
        "unknown shape '{name}': the shapes are {}",
        shape_names(c).join(", ")
    ))
}

/// Every shape a viewer may switch to: the run's library, then the shipped shapes.
pub fn shape_names(c: &SwarmController) -> Vec<String> {
    let mut names: Vec<String> = c.library().iter().map(|e| e.name.clone()).collect();
    for n in Shape::builtin_names() {
        if !names.iter().any(|m| m == n) {
            names.push((*n).to_string());
        }
    }
    names
}

/// The drawings of a run with no folder: kept in its library and trace, within the run's
/// metric bounds (or anywhere, when it has none).
pub fn drawings_in_memory<P>(r: &Runner<P>, run: &str) -> Drawings
where
    Runner<P>: Slots,
{
    let arena = r.settings.metric_bounds.unwrap_or(Bounds {
        min_x: -1e6,
        min_y: -1e6,
        max_x: 1e6,
        max_y: 1e6,
    });
    Drawings::new(None, arena, r.robot_diameter(), run)
}

/// A warning when the swarm is too many for an outline `length` m long: robots spread to
/// about three quarters of the repulsion range apart (two robot sizes without repulsion).
fn crowding<P>(r: &Runner<P>, length: f64) -> Option<String>
where
    Runner<P>: Slots,
{
    let robots = (0..r.controller.robots())
        .filter(|&i| r.occupied(i))
        .count();
    let p = r.controller.params();
    let apart = if p.repulsion.enabled {
        0.75 * p.repulsion.range
    } else {
        2.0 * r.robot_diameter()
    };
    let need = robots as f64 * apart;
    (length < need).then(|| {
        format!(
            "the outline is {length:.1} m long; {robots} robots about {apart:.1} m apart need \
             about {need:.0} m: some will not reach it (draw it larger, or remove robots)"
        )
    })
}

/// Applies `steer` to the run; what it changes takes effect at the next step. Returns what
/// was done, or why nothing was. A drawing is kept in memory ([`drawings_in_memory`]).
pub fn apply<P: Plant>(r: &mut Runner<P>, steer: &Steer) -> Result<String, String>
where
    Runner<P>: Slots,
{
    let drawings = drawings_in_memory(r, "");
    apply_with(r, steer, &drawings)
}

/// [`apply`], with drawings fitted within and kept as `drawings` say.
pub fn apply_with<P: Plant>(
    r: &mut Runner<P>,
    steer: &Steer,
    drawings: &Drawings,
) -> Result<String, String>
where
    Runner<P>: Slots,
{
    match steer {
        Steer::Draw { outlines, stroke } => {
            let taken: Vec<String> = r
                .controller
                .library()
                .iter()
                .map(|e| e.name.clone())
                .collect();
            let drawn = drawings.fit(r.time(), outlines, *stroke, &taken)?;
            let name = drawn.shape.name.clone();
            let index = r.controller.add_shape(LibraryEntry {
                name: name.clone(),
                function: drawn.shape.function.clone(),
            });
            // A drawing is in world coordinates: no formation transform applies to it.
            let t = Similarity::default();
            r.switch_now(name.clone(), index, t);
            let pieces = drawn.shape.check.pieces;
            let mut done = format!(
                "switching to {name} ({} outline{}, {} constraints, {pieces} contour piece{})",
                outlines.len(),
                if outlines.len() == 1 { "" } else { "s" },
                drawn.shape.constraints.len(),
                if pieces == 1 { "" } else { "s" }
            );
            if let Some(f) = &drawn.file {
                done.push_str(&format!("; kept as {}", f.display()));
            }
            for w in drawn
                .shape
                .check
                .warnings
                .iter()
                .cloned()
                .chain(crowding(r, drawn.shape.outline_length()))
            {
                done.push_str("; warning: ");
                done.push_str(&w);
            }
            Ok(done)
        }
        Steer::SetParameters(values) => set_parameters(r, values),
        Steer::Switch { shape } => {
            let (index, entry) = find_shape(&r.controller, shape)?;
            if let Some(e) = entry {
                r.controller.add_shape(e);
            }
            let t = r.controller.transform();
            r.switch_now(shape.clone(), index, t);
            Ok(format!("switching to {shape}"))
        }
        Steer::Transform {
            x,
            y,
            rotation,
            scale,
        } => {
            let now = r.controller.transform();
            let t = Similarity {
                tx: x.unwrap_or(now.tx),
                ty: y.unwrap_or(now.ty),
                rotation: rotation.unwrap_or(now.rotation),
                scale: scale.unwrap_or(now.scale),
            };
            if !t.is_valid() {
                return Err(format!(
                    "transform x {} y {} rotation {} scale {}: the scale must be > 0 and every \
                     part finite",
                    t.tx, t.ty, t.rotation, t.scale
                ));
            }
            let index = r.controller.shape_index();
            if index < 0 {
                return Err(
                    "the robots follow a custom function, which has no formation transform".into(),
                );
            }
            let name = r.controller.library()[index as usize].name.clone();
            r.switch_now(name, index, t);
            Ok(format!(
                "formation at ({}, {}), rotation {} rad, scale {}",
                t.tx, t.ty, t.rotation, t.scale
            ))
        }
        Steer::AddRobot { x, y, theta } => {
            let slot = r.add_robot(*x, *y, *theta, false)?;
            Ok(format!("robot added in slot {slot}"))
        }
        Steer::RemoveRobot { slot } => {
            if !r.occupied(*slot) {
                return Err(format!("slot {slot} holds no robot"));
            }
            r.remove_robot(*slot)?;
            Ok(format!("robot in slot {slot} removed"))
        }
    }
}
