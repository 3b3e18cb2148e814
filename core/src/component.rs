//! The stepping-component contract shared by the controller and the world.
//!
//! A component has a table of variables fixed when it is instantiated. Each variable has one
//! value reference (arrays included: an array variable is read and written whole, or element by
//! element through [`VariableTable::flat`]). FMI's `modelDescription.xml`, the Python
//! `inputs`/`outputs` listings and the MCAP channel schemas are all generated from this table.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::ComponentError;

/// How a variable relates to the outside (FMI's causality).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// Set before initialisation (or, if tunable, between steps).
    Parameter,
    /// A parameter that fixes array sizes (the robot count).
    StructuralParameter,
    /// Set by the master before each step.
    Input,
    /// Read by the master after each step.
    Output,
    /// Internal, observable.
    Local,
}

impl Causality {
    /// The name FMI uses.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Parameter => "parameter",
            Self::StructuralParameter => "structuralParameter",
            Self::Input => "input",
            Self::Output => "output",
            Self::Local => "local",
        }
    }
}

/// When a variable may change (FMI's variability).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// Never after instantiation.
    Fixed,
    /// Only between steps, by the master.
    Tunable,
    /// Changes at step boundaries only.
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

impl Variability {
    /// The name FMI uses.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Fixed => "fixed",
            Self::Tunable => "tunable",
            Self::Discrete => "discrete",
            Self::Continuous => "continuous",
        }
    }
}

/// The value type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum ValueType {
    /// 64-bit float.
    Real,
    /// 64-bit signed integer.
    Integer,
    /// Boolean.
    Boolean,
}

impl ValueType {
    /// Lower-case name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Real => "real",
            Self::Integer => "integer",
            Self::Boolean => "boolean",
        }
    }
}

/// One row of the variable table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Variable {
    /// Dotted name, e.g. `repulsion.range` or `x` (an array over robots).
    pub name: String,
    /// Value reference, unique in the table.
    pub value_reference: u32,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Type.
    pub value_type: ValueType,
    /// SI unit, if any (`m`, `m/s`, `rad`, `1/s2` …).
    pub unit: Option<String>,
    /// Start value (the same for every element of an array).
    pub start: f64,
    /// What it is.
    pub description: String,
    /// Array dimensions; empty for a scalar.
    pub dims: Vec<usize>,
    /// For array dimensions, the name of the structural parameter that sets each one.
    pub dim_names: Vec<String>,
}

impl Variable {
    /// Number of elements (1 for a scalar).
    pub fn len(&self) -> usize {
        self.dims.iter().product()
    }

    /// Whether the variable has no elements (an array over zero robots).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Whether it is an array.
    pub fn is_array(&self) -> bool {
        !self.dims.is_empty()
    }
}

/// The variable table: rows in value-reference order, with lookup by name and reference.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct VariableTable {
    vars: Vec<Variable>,
    #[serde(skip)]
    by_name: BTreeMap<String, usize>,
}

impl VariableTable {
    /// Builds a table; value references are assigned in order starting at 1 (0 is reserved:
    /// FMI 3 uses it for time).
    pub fn new(mut vars: Vec<Variable>) -> Self {
        for (i, v) in vars.iter_mut().enumerate() {
            v.value_reference = i as u32 + 1;
        }
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.clone(), i))
            .collect();
        Self { vars, by_name }
    }

    /// Every variable, in value-reference order.
    pub fn variables(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable with this value reference.
    pub fn get(&self, vr: u32) -> Result<&Variable, ComponentError> {
        self.index_of(vr).map(|i| &self.vars[i])
    }

    /// Index into [`Self::variables`] of the variable with this value reference.
    pub fn index_of(&self, vr: u32) -> Result<usize, ComponentError> {
        let i = (vr as usize).wrapping_sub(1);
        if i < self.vars.len() {
            Ok(i)
        } else {
            Err(ComponentError::UnknownValueReference(vr))
        }
    }

    /// The variable with this name.
    pub fn by_name(&self, name: &str) -> Option<&Variable> {
        self.by_name.get(name).map(|&i| &self.vars[i])
    }

    /// Variables of one causality.
    pub fn with_causality(&self, c: Causality) -> impl Iterator<Item = &Variable> {
        self.vars.iter().filter(move |v| v.causality == c)
    }

    /// Total number of scalar elements (the size of an FMI 2 flattening).
    pub fn flat_len(&self) -> usize {
        self.vars.iter().map(Variable::len).sum()
    }

    /// Flattening for FMI 2 style scalar access: for each variable, the first flat index of its
    /// elements. Element `e` of variable `i` has flat index `flat()[i] + e`.
    pub fn flat(&self) -> Vec<usize> {
        let mut out = Vec::with_capacity(self.vars.len());
        let mut acc = 0;
        for v in &self.vars {
            out.push(acc);
            acc += v.len();
        }
        out
    }
}

/// The contract every stepping component fulfils (the controller, the world, their coupling).
///
/// Values are read and written a whole variable at a time, starting at element `start`: pass
/// `start = 0` and a slice of [`Variable::len`] values for an array, or a single-element slice
/// for one element. Setting a variable of the wrong causality, type or length is an error value,
/// never a panic.
pub trait Component {
    /// The variable table, fixed at instantiation.
    fn table(&self) -> &VariableTable;
    /// Reads reals of variable `vr` from element `start`.
    fn get_real(&self, vr: u32, start: usize, out: &mut [f64]) -> Result<(), ComponentError>;
    /// Writes reals of variable `vr` from element `start`.
    fn set_real(&mut self, vr: u32, start: usize, values: &[f64]) -> Result<(), ComponentError>;
    /// Reads integers of variable `vr` from element `start`.
    fn get_integer(&self, vr: u32, start: usize, out: &mut [i64]) -> Result<(), ComponentError>;
    /// Writes integers of variable `vr` from element `start`.
    fn set_integer(&mut self, vr: u32, start: usize, values: &[i64]) -> Result<(), ComponentError>;
    /// Reads booleans of variable `vr` from element `start`.
    fn get_boolean(&self, vr: u32, start: usize, out: &mut [bool]) -> Result<(), ComponentError>;
    /// Writes booleans of variable `vr` from element `start`.
    fn set_boolean(&mut self, vr: u32, start: usize, values: &[bool])
    -> Result<(), ComponentError>;
    /// Advances from `t` to `t + dt`.
    fn do_step(&mut self, t: f64, dt: f64) -> Result<(), ComponentError>;
    /// Back to the state right after instantiation.
    fn reset(&mut self);
    /// The whole state, serialised (restorable in another process).
    fn snapshot(&self) -> Vec<u8>;
    /// Restores a state from [`Component::snapshot`].
    fn restore(&mut self, bytes: &[u8]) -> Result<(), ComponentError>;

    /// Looks a variable up by name.
    fn variable(&self, name: &str) -> Option<&Variable> {
        self.table().by_name(name)
    }
}

/// Checks a get/set range against a variable; shared by every component.
pub fn check_access(
    var: &Variable,
    ty: ValueType,
    start: usize,
    len: usize,
) -> Result<(), ComponentError> {
    if var.value_type != ty {
        return Err(ComponentError::WrongType {
            name: var.name.clone(),
            actual: var.value_type.as_str(),
            requested: ty.as_str(),
        });
    }
    // A scalar is read or written whole: an access of no element of it (start 1, count 0)
    // would leave nothing to read it into.
    let scalar_part = !var.is_array() && (start != 0 || len != 1);
    if scalar_part || start.checked_add(len).is_none_or(|end| end > var.len()) {
        return Err(ComponentError::WrongLength {
            name: var.name.clone(),
            expected: var.len(),
            got: start.saturating_add(len),
        });
    }
    Ok(())
}

/// A builder for variable rows, so that component tables read as a list.
#[derive(Debug, Default)]
pub struct TableBuilder {
    vars: Vec<Variable>,
}

impl TableBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a row and returns its future value reference.
    #[allow(clippy::too_many_arguments)]
    pub fn add(
        &mut self,
        name: &str,
        causality: Causality,
        variability: Variability,
        value_type: ValueType,
        unit: Option<&str>,
        start: f64,
        description: &str,
        dims: &[(usize, &str)],
    ) -> u32 {
        self.vars.push(Variable {
            name: name.to_string(),
            value_reference: 0,
            causality,
            variability,
            value_type,
            unit: unit.map(str::to_string),
            start,
            description: description.to_string(),
            dims: dims.iter().map(|d| d.0).collect(),
            dim_names: dims.iter().map(|d| d.1.to_string()).collect(),
        });
        self.vars.len() as u32
    }

    /// The finished table.
    pub fn build(self) -> VariableTable {
        VariableTable::new(self.vars)
    }
}
