//! What an FMU is: its model, robot count and shape library, written to
//! `resources/isoswarm.toml` when the FMU is packaged and read back at instantiation.

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::FmuError;

/// The two models this crate packages.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// The controller alone: poses in, wheel commands out.
    Controller,
    /// Controller and ER1 world coupled inside.
    Swarm,
}

impl ModelKind {
    /// The FMI `modelIdentifier` (and `modelName`).
    pub fn identifier(self) -> &'static str {
        match self {
            Self::Controller => "isoswarm_controller",
            Self::Swarm => "isoswarm_swarm",
        }
    }

    /// Parses `controller` or `swarm`.
    pub fn parse(s: &str) -> Result<Self, FmuError> {
        match s {
            "controller" => Ok(Self::Controller),
            "swarm" => Ok(Self::Swarm),
            other => Err(FmuError::Config(format!(
                "unknown model '{other}' (models: controller, swarm)"
            ))),
        }
    }
}

/// The FMI standard version of a package.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum FmiVersion {
    /// FMI 2.0 co-simulation (arrays flattened to scalars).
    Fmi2,
    /// FMI 3.0 co-simulation (arrays with dimensions).
    Fmi3,
}

impl FmiVersion {
    /// From 2 or 3.
    pub fn from_number(n: u32) -> Result<Self, FmuError> {
        match n {
            2 => Ok(Self::Fmi2),
            3 => Ok(Self::Fmi3),
            _ => Err(FmuError::Config(format!(
                "FMI version {n} is not supported (2 or 3)"
            ))),
        }
    }
}

/// Name of the configuration file inside `resources/`.
pub const CONFIG_FILE: &str = "isoswarm.toml";

/// Default number of neighbours each robot senses.
pub const DEFAULT_MAX_NEIGHBOURS: usize = 8;

/// The configuration of one packaged FMU.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FmuConfig {
    /// Which model.
    pub model: ModelKind,
    /// Robot slots (fixed for the FMU: FMI 2 flattens arrays over them).
    pub robots: usize,
    /// Neighbours each robot senses (K).
    pub max_neighbours: usize,
    /// The shape library, in `shape` index order: file stems in `resources/shapes/`.
    pub shapes: Vec<String>,
}

impl FmuConfig {
    /// The default configuration of `model` for `robots` robots: every shipped shape.
    pub fn new(model: ModelKind, robots: usize) -> Self {
        Self {
            model,
            robots,
            max_neighbours: DEFAULT_MAX_NEIGHBOURS,
            shapes: isoswarm_core::shapes::Shape::builtin_names()
                .iter()
                .map(|s| s.to_string())
                .collect(),
        }
    }

    /// Reads `resources/isoswarm.toml`.
    pub fn read(resources: &Path) -> Result<Self, FmuError> {
        let p = resources.join(CONFIG_FILE);
        let text = isoswarm_core::limits::read_text(&p).map_err(|source| FmuError::Io {
            path: p.display().to_string(),
            source,
        })?;
        let c: Self =
            toml::from_str(&text).map_err(|e| FmuError::Config(format!("{}: {e}", p.display())))?;
        c.validate()
            .map_err(|e| FmuError::Config(format!("{}: {e}", p.display())))?;
        Ok(c)
    }

    /// Refuses robot and neighbour counts beyond [`isoswarm_core::limits`], before anything
    /// is sized by them.
    pub fn validate(&self) -> Result<(), String> {
        let physics = self.model == ModelKind::Swarm;
        isoswarm_core::limits::check_robots("robots", self.robots)?;
        isoswarm_core::limits::check_swarm("FMU", self.robots, self.max_neighbours, physics)
    }

    /// The TOML text written into the FMU.
    pub fn to_toml(&self) -> String {
        format!(
            "# Written by isoswarm-fmu when this FMU was packaged; read at instantiation.\n{}",
            toml::to_string(self).expect("config serialises")
        )
    }
}
