//! Packaging: the built cdylib, the generated description and the resources, zipped into an
//! `.fmu`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

use zip::write::SimpleFileOptions;

use crate::config::{CONFIG_FILE, FmiVersion, FmuConfig, ModelKind};
use crate::error::FmuError;
use crate::model::{LIBRARY_FILE, fit_library, instantiate};

/// The workspace this crate was built in (its `models/` and `target/`).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("fmu_wrapper sits in the workspace")
        .to_path_buf()
}

/// File name of the cdylib cargo builds on this platform.
pub const CDYLIB_NAME: &str = "libisoswarm_fmu.so";

/// Where `cargo build --release -p isoswarm-fmu` puts the cdylib, or, when the environment
/// variable `ISOSWARM_RELEASE_DIR` names a directory of prebuilt optimised artefacts (as
/// `scripts/test-all.sh` sets it for the tests), the cdylib there.
pub fn release_cdylib() -> PathBuf {
    if let Some(dir) = std::env::var_os("ISOSWARM_RELEASE_DIR") {
        return PathBuf::from(dir).join(CDYLIB_NAME);
    }
    let target = std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"));
    target.join("release").join(CDYLIB_NAME)
}

fn newest_source(dir: &Path, newest: &mut SystemTime) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            newest_source(&p, newest);
        } else if p.extension().is_some_and(|x| x == "rs" || x == "toml")
            && let Ok(m) = e.metadata().and_then(|m| m.modified())
        {
            *newest = (*newest).max(m);
        }
    }
}

/// The release cdylib, built first if it is missing or older than a source of the crates it
/// contains.
pub fn locate_cdylib() -> Result<PathBuf, FmuError> {
    let lib = release_cdylib();
    if std::env::var_os("ISOSWARM_RELEASE_DIR").is_some() {
        // Prebuilt by whoever set the variable: never rebuilt here, into another directory.
        return if lib.exists() {
            Ok(lib)
        } else {
            Err(FmuError::Package(format!(
                "{} does not exist (ISOSWARM_RELEASE_DIR is set, so it is not built here)",
                lib.display()
            )))
        };
    }
    let root = workspace_root();
    let mut newest = SystemTime::UNIX_EPOCH;
    for d in ["fmu_wrapper/src", "core/src", "rapier_world/src"] {
        newest_source(&root.join(d), &mut newest);
    }
    let fresh = std::fs::metadata(&lib)
        .and_then(|m| m.modified())
        .is_ok_and(|m| m >= newest);
    if !fresh {
        let status = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()))
            .args(["build", "--release", "-p", "isoswarm-fmu"])
            .current_dir(&root)
            .status()
            .map_err(|e| FmuError::Package(format!("could not run cargo: {e}")))?;
        if !status.success() {
            return Err(FmuError::Package(format!(
                "cargo build --release -p isoswarm-fmu failed ({status})"
            )));
        }
    }
    if !lib.exists() {
        return Err(FmuError::Package(format!(
            "{} was not built",
            lib.display()
        )));
    }
    Ok(lib)
}

/// Options of [`build_fmu_with`].
#[derive(Debug, Clone, Default)]
pub struct PackageOptions {
    /// Use this cdylib instead of locating (and building) the release one.
    pub cdylib: Option<PathBuf>,
    /// Neighbours each robot senses; the default if `None`.
    pub max_neighbours: Option<usize>,
}

/// Packages `model` as an FMI `fmi_version` (2 or 3) co-simulation FMU for `robots` robots
/// at `out_path`, building the cdylib first if needed.
pub fn build_fmu(
    model: ModelKind,
    fmi_version: u32,
    robots: usize,
    out_path: &Path,
) -> Result<(), FmuError> {
    build_fmu_with(
        model,
        FmiVersion::from_number(fmi_version)?,
        robots,
        out_path,
        &PackageOptions::default(),
    )
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> FmuError + '_ {
    move |source| FmuError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// [`build_fmu`] with options.
pub fn build_fmu_with(
    model: ModelKind,
    version: FmiVersion,
    robots: usize,
    out_path: &Path,
    options: &PackageOptions,
) -> Result<(), FmuError> {
    let mut config = FmuConfig::new(model, robots);
    if let Some(k) = options.max_neighbours {
        config.max_neighbours = k;
    }
    config.validate().map_err(FmuError::Package)?;
    let library = fit_library(&config, None)?;
    let component = instantiate(&config, library.clone())?;
    let xml = crate::description::model_description(&config, version, component.table());
    let lib = match &options.cdylib {
        Some(p) => p.clone(),
        None => locate_cdylib()?,
    };
    let binary = std::fs::read(&lib).map_err(io(&lib))?;

    let file = std::fs::File::create(out_path).map_err(io(out_path))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let zerr = |e: zip::result::ZipError| FmuError::Package(format!("{}: {e}", out_path.display()));
    let mut add = |name: &str, bytes: &[u8]| -> Result<(), FmuError> {
        zip.start_file(name, opts).map_err(zerr)?;
        zip.write_all(bytes).map_err(io(out_path))
    };
    add("modelDescription.xml", xml.as_bytes())?;
    let platform = match version {
        FmiVersion::Fmi2 => "linux64",
        FmiVersion::Fmi3 => "x86_64-linux",
    };
    add(
        &format!("binaries/{platform}/{}.so", model.identifier()),
        &binary,
    )?;
    add(
        &format!("resources/{CONFIG_FILE}"),
        config.to_toml().as_bytes(),
    )?;
    let json =
        serde_json::to_string(&library).map_err(|e| FmuError::Package(format!("library: {e}")))?;
    add(&format!("resources/{LIBRARY_FILE}"), json.as_bytes())?;
    let shapes = workspace_root().join("models").join("shapes");
    for name in &config.shapes {
        let p = shapes.join(format!("{name}.toml"));
        let text = std::fs::read(&p).map_err(io(&p))?;
        add(&format!("resources/shapes/{name}.toml"), &text)?;
    }
    if model == ModelKind::Swarm {
        // The scenario the instance reads back (the shipped one, as text).
        let s = crate::swarm_model::base_scenario(None)?;
        add(
            &format!("resources/{}", crate::swarm_model::SCENARIO_FILE),
            s.source_text.as_bytes(),
        )?;
    }
    let er1 = workspace_root().join("models").join("er1.toml");
    if model == ModelKind::Swarm || er1.exists() {
        let text = std::fs::read(&er1).map_err(io(&er1))?;
        add("resources/er1.toml", &text)?;
    }
    zip.finish().map_err(zerr)?;
    Ok(())
}
