//! Building a model's component from its configuration and resources.

use std::path::Path;

use isoswarm_core::component::Component;
use isoswarm_core::shapes::Shape;
use isoswarm_core::{ControllerParams, LibraryEntry};

use crate::config::{FmuConfig, ModelKind};
use crate::controller_model::SensedController;
use crate::error::FmuError;
use crate::swarm_model::{SwarmModel, base_scenario};

/// Name of the fitted shape library inside `resources/` (written at packaging so that an
/// instance does not refit every shape).
pub const LIBRARY_FILE: &str = "library.json";

/// The shape library: `resources/library.json` if present, else each
/// `resources/shapes/<name>.toml` fitted, else (no resources) the shipped shapes.
pub fn load_library(
    config: &FmuConfig,
    resources: Option<&Path>,
) -> Result<Vec<LibraryEntry>, FmuError> {
    if let Some(dir) = resources {
        let cached = dir.join(LIBRARY_FILE);
        if cached.exists() {
            let text =
                isoswarm_core::limits::read_text(&cached).map_err(|source| FmuError::Io {
                    path: cached.display().to_string(),
                    source,
                })?;
            let lib: Vec<LibraryEntry> = serde_json::from_str(&text)
                .map_err(|e| FmuError::Config(format!("{}: {e}", cached.display())))?;
            let names: Vec<&str> = lib.iter().map(|e| e.name.as_str()).collect();
            if names != config.shapes.iter().map(String::as_str).collect::<Vec<_>>() {
                return Err(FmuError::Config(format!(
                    "{} holds shapes {names:?}, the configuration lists {:?}",
                    cached.display(),
                    config.shapes
                )));
            }
            return Ok(lib);
        }
    }
    fit_library(config, resources)
}

/// Fits each shape of the configuration (from `resources/shapes/`, or the shipped shapes).
pub fn fit_library(
    config: &FmuConfig,
    resources: Option<&Path>,
) -> Result<Vec<LibraryEntry>, FmuError> {
    if config.shapes.is_empty() {
        return Err(FmuError::Config("the shape library is empty".into()));
    }
    config
        .shapes
        .iter()
        .map(|name| {
            let shape = match resources {
                Some(dir) => Shape::from_file(dir.join("shapes").join(format!("{name}.toml")))?,
                None => Shape::builtin(name)?,
            };
            Ok(LibraryEntry {
                name: name.clone(),
                function: shape.function,
            })
        })
        .collect()
}

/// Default controller parameters of the FMUs: the ER1 (unicycle) law.
pub fn default_params() -> ControllerParams {
    ControllerParams::unicycle()
}

/// The component behind an FMU, without resources (the shipped scenario for the swarm).
pub fn instantiate(
    config: &FmuConfig,
    library: Vec<LibraryEntry>,
) -> Result<Box<dyn Component>, FmuError> {
    instantiate_in(config, library, None)
}

/// The component behind an FMU whose resources are at `resources` (the swarm reads its
/// scenario there).
pub fn instantiate_in(
    config: &FmuConfig,
    library: Vec<LibraryEntry>,
    resources: Option<&Path>,
) -> Result<Box<dyn Component>, FmuError> {
    match config.model {
        ModelKind::Controller => Ok(Box::new(SensedController::new(
            config.robots,
            config.max_neighbours,
            default_params(),
            library,
        )?)),
        ModelKind::Swarm => Ok(Box::new(SwarmModel::new(
            config,
            &base_scenario(resources)?,
            library,
        )?)),
    }
}
