//! The controller FMU's component: [`SwarmController`] with neighbour sensing inside.
//!
//! An importer couples only poses and velocities; each robot's neighbours within the sensing
//! range R (the repulsion range) are found here as a local sensor would report them: with the
//! core's exact neighbour sensing (`isoswarm_core::sensing`), nearest first, turned into the
//! robot's own frame. The neighbour variables of the inner controller are therefore not part of
//! this table.

use isoswarm_core::component::{Causality, Component, Variable, VariableTable};
use isoswarm_core::grid::UniformGrid;
use isoswarm_core::sensing::{NearestNeighbours, Neighbours, Swarm, Walk};
use isoswarm_core::{ComponentError, ControllerParams, LibraryEntry, RobotKind, SwarmController};

const HIDDEN: &[&str] = &["neighbour_count", "neighbour_dx", "neighbour_dy"];

/// The controller with built-in neighbour sensing (a [`Component`]).
#[derive(Debug, Clone)]
pub struct SensedController {
    inner: SwarmController,
    table: VariableTable,
    /// Inner value reference of each of this table's variables (index = own vr − 1).
    inner_vr: Vec<u32>,
    initial: ControllerParams,
    grid: UniformGrid,
    nearest: NearestNeighbours,
}

impl SensedController {
    /// A controller for `robots` ER1-type (unicycle) robots sensing `max_neighbours` each.
    pub fn new(
        robots: usize,
        max_neighbours: usize,
        params: ControllerParams,
        library: Vec<LibraryEntry>,
    ) -> Result<Self, ComponentError> {
        let inner = SwarmController::new(robots, max_neighbours, params, library)?;
        let mut vars: Vec<Variable> = Vec::new();
        let mut inner_vr = Vec::new();
        for v in inner.table().variables() {
            if HIDDEN.contains(&v.name.as_str()) {
                continue;
            }
            let mut v = v.clone();
            inner_vr.push(v.value_reference);
            match v.name.as_str() {
                "robots" => {
                    v.description = "number of robot slots (fixed when the FMU is packaged; \
                                     use active to add or remove robots)"
                        .into()
                }
                "max_neighbours" => {
                    v.description = "neighbours sensed per robot within repulsion.range (K)".into()
                }
                "shape" => {
                    v.description = format!(
                        "index of the broadcast shape: {}",
                        inner
                            .library()
                            .iter()
                            .enumerate()
                            .map(|(i, e)| format!("{i} = {}", e.name))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                }
                _ => {}
            }
            vars.push(v);
        }
        Ok(Self {
            inner,
            table: VariableTable::new(vars),
            inner_vr,
            initial: params,
            grid: UniformGrid::new(params.repulsion.range),
            nearest: NearestNeighbours::default(),
        })
    }

    /// The wrapped controller.
    pub fn controller(&self) -> &SwarmController {
        &self.inner
    }

    fn map(&self, vr: u32) -> Result<(u32, &Variable), ComponentError> {
        let i = self.table.index_of(vr)?;
        Ok((self.inner_vr[i], &self.table.variables()[i]))
    }

    /// Replaces the inner controller by one with other fixed parameters (robot kind, seed),
    /// keeping inputs, gains, shape and transform. Only meaningful before the first step.
    fn rebuild(&mut self, params: ControllerParams) -> Result<(), ComponentError> {
        let old = &self.inner;
        let mut new = SwarmController::new(
            old.robots(),
            old.inputs.max_neighbours,
            params,
            old.library().to_vec(),
        )?;
        new.inputs = old.inputs.clone();
        new.select(old.shape_index().max(0), old.transform())?;
        self.inner = new;
        Ok(())
    }

    /// Fills the inner controller's neighbour inputs from the current poses.
    fn sense(&mut self) {
        let r = self.inner.params().repulsion.range;
        let fr = &mut self.inner.inputs;
        self.grid.rebuild(r, &fr.x, &fr.y, &fr.active);
        let at = Swarm {
            x: &fr.x,
            y: &fr.y,
            active: &fr.active,
            theta: Some(&fr.theta),
        };
        let out = Neighbours {
            stride: fr.max_neighbours,
            count: &mut fr.neighbour_count,
            dx: &mut fr.neighbour_dx,
            dy: &mut fr.neighbour_dy,
        };
        self.nearest
            .sense(&self.grid, at, r, fr.max_neighbours, out, Walk::Serial);
    }
}

impl Component for SensedController {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn get_real(&self, vr: u32, start: usize, out: &mut [f64]) -> Result<(), ComponentError> {
        let (ivr, _) = self.map(vr)?;
        self.inner.get_real(ivr, start, out)
    }

    fn set_real(&mut self, vr: u32, start: usize, values: &[f64]) -> Result<(), ComponentError> {
        let (ivr, _) = self.map(vr)?;
        self.inner.set_real(ivr, start, values)
    }

    fn get_integer(&self, vr: u32, start: usize, out: &mut [i64]) -> Result<(), ComponentError> {
        let (ivr, _) = self.map(vr)?;
        self.inner.get_integer(ivr, start, out)
    }

    fn set_integer(&mut self, vr: u32, start: usize, values: &[i64]) -> Result<(), ComponentError> {
        let (ivr, var) = self.map(vr)?;
        let name = var.name.clone();
        let fixed = var.causality == Causality::StructuralParameter
            || matches!(name.as_str(), "seed" | "robot_kind");
        if !fixed {
            return self.inner.set_integer(ivr, start, values);
        }
        isoswarm_core::component::check_access(
            var,
            isoswarm_core::component::ValueType::Integer,
            start,
            values.len(),
        )?;
        let mut current = [0i64];
        self.inner.get_integer(ivr, 0, &mut current)?;
        let v = values[0];
        if v == current[0] {
            return Ok(());
        }
        let mut p = *self.inner.params();
        match name.as_str() {
            "seed" => {
                p.seed = u64::try_from(v).map_err(|_| ComponentError::InvalidValue {
                    name,
                    message: format!("{v} is negative"),
                })?
            }
            "robot_kind" => {
                p.robot = match v {
                    0 => RobotKind::PointMass,
                    1 => RobotKind::Unicycle,
                    _ => {
                        return Err(ComponentError::InvalidValue {
                            name,
                            message: format!("{v} is not 0 (point mass) or 1 (unicycle)"),
                        });
                    }
                }
            }
            _ => {
                return Err(ComponentError::InvalidValue {
                    message: format!(
                        "{v}: it is fixed at {} when the FMU is packaged \
                         (isoswarm fmu --robots N)",
                        current[0]
                    ),
                    name,
                });
            }
        }
        self.rebuild(p)
    }

    fn get_boolean(&self, vr: u32, start: usize, out: &mut [bool]) -> Result<(), ComponentError> {
        let (ivr, _) = self.map(vr)?;
        self.inner.get_boolean(ivr, start, out)
    }

    fn set_boolean(
        &mut self,
        vr: u32,
        start: usize,
        values: &[bool],
    ) -> Result<(), ComponentError> {
        let (ivr, _) = self.map(vr)?;
        self.inner.set_boolean(ivr, start, values)
    }

    fn do_step(&mut self, t: f64, dt: f64) -> Result<(), ComponentError> {
        if !(dt.is_finite() && dt > 0.0 && t.is_finite()) {
            return Err(ComponentError::InvalidStep(format!(
                "t = {t}, dt = {dt}: both must be finite and dt > 0"
            )));
        }
        self.sense();
        self.inner.do_step(t, dt)
    }

    fn reset(&mut self) {
        if self.inner.params().seed != self.initial.seed
            || self.inner.params().robot != self.initial.robot
        {
            // Cannot fail: the same parameters built the first controller.
            let _ = self.rebuild(self.initial);
        }
        self.inner.reset();
    }

    fn snapshot(&self) -> Vec<u8> {
        self.inner.snapshot()
    }

    fn restore(&mut self, bytes: &[u8]) -> Result<(), ComponentError> {
        // The inner controller validates the whole snapshot before changing anything, and the
        // snapshot carries the seed and robot kind.
        self.inner.restore(bytes)
    }
}
