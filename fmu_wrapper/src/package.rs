//! Packaging: the built cdylib, the generated description and the resources, zipped into an
//! `.fmu`.

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::config::{CONFIG_FILE, FmiVersion, FmuConfig, ModelKind};
use crate::error::FmuError;
use crate::model::{LIBRARY_FILE, fit_library, instantiate};
use isoswarm_core::shapes::Shape;

/// File name of the cdylib cargo builds on this platform.
pub const CDYLIB_NAME: &str = "libisoswarm_fmu.so";

/// The folders searched for the FMU's shared library, in order: `ISOSWARM_RELEASE_DIR` when
/// set (a directory of prebuilt optimised artefacts, as `scripts/test-all.sh` sets it), then
/// the running executable's own folder (where `cargo build` puts both, and where an
/// installation puts the library beside the `isoswarm` binary), `../lib/isoswarm/` from it,
/// and for an executable cargo keeps in `deps/` or `examples/`, the folder above.
pub fn cdylib_dirs() -> Vec<PathBuf> {
    let mut dirs = Vec::new();
    if let Some(dir) = std::env::var_os("ISOSWARM_RELEASE_DIR") {
        dirs.push(PathBuf::from(dir));
    }
    if let Some(exe_dir) = std::env::current_exe()
        .ok()
        .and_then(|e| e.canonicalize().ok())
        .and_then(|e| e.parent().map(Path::to_path_buf))
    {
        dirs.push(exe_dir.clone());
        dirs.push(exe_dir.join("../lib/isoswarm"));
        if exe_dir
            .file_name()
            .is_some_and(|n| n == "deps" || n == "examples")
            && let Some(up) = exe_dir.parent()
        {
            dirs.push(up.to_path_buf());
        }
    }
    dirs
}

/// The FMU's shared library: the first [`CDYLIB_NAME`] in [`cdylib_dirs`]. Nothing is
/// built: a missing library is an error naming where it was looked for.
pub fn locate_cdylib() -> Result<PathBuf, FmuError> {
    let dirs = cdylib_dirs();
    dirs.iter()
        .map(|d| d.join(CDYLIB_NAME))
        .find(|p| p.is_file())
        .ok_or_else(|| {
            FmuError::Package(format!(
                "{CDYLIB_NAME} is not in {}: install it beside the isoswarm binary \
                 (cargo build --release -p isoswarm-fmu builds it), or set ISOSWARM_RELEASE_DIR \
                 to its folder",
                dirs.iter()
                    .map(|d| d.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })
}

/// The ER1 parameters every FMU carries (the instance reads them back).
const ER1_TOML: &str = include_str!("../../models/er1.toml");

/// Options of [`build_fmu_with`].
#[derive(Debug, Clone, Default)]
pub struct PackageOptions {
    /// Use this cdylib instead of locating (and building) the release one.
    pub cdylib: Option<PathBuf>,
    /// Neighbours each robot senses; the default if `None`.
    pub max_neighbours: Option<usize>,
    /// Shape files packaged after the shipped shapes, in order: `shape` index 8 is the first
    /// (each is fitted here and carried as its text, under its `name`).
    pub shape_files: Vec<PathBuf>,
}

/// The user's shapes of `files`, each with its file's text, checked to be packageable: a
/// name no other shape of the library has, usable as a file name in the FMU.
fn user_shapes(files: &[PathBuf]) -> Result<Vec<(Shape, String)>, FmuError> {
    let mut out: Vec<(Shape, String)> = Vec::with_capacity(files.len());
    for path in files {
        let text = isoswarm_core::limits::read_text(path).map_err(io(path))?;
        let shown = path.display().to_string();
        let shape = Shape::from_toml_str(&text, &shown)?;
        let name = shape.name.clone();
        let safe = !name.is_empty()
            && !name.starts_with('.')
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'));
        if !safe {
            return Err(FmuError::Package(format!(
                "{shown}: shape name {name:?} cannot name a file in the FMU: use letters, \
                 digits, '_', '-' and '.'"
            )));
        }
        if Shape::builtin_names().contains(&name.as_str()) {
            return Err(FmuError::Package(format!(
                "{shown}: shape name {name:?} is a shipped shape's, which the FMU carries \
                 already: give the file another name"
            )));
        }
        if let Some(j) = out.iter().position(|(s, _)| s.name == name) {
            return Err(FmuError::Package(format!(
                "{shown}: shape name {name:?} is also {}'s: give each shape its own name",
                files[j].display()
            )));
        }
        out.push((shape, text));
    }
    Ok(out)
}

/// Packages `model` as an FMI `fmi_version` (2 or 3) co-simulation FMU for `robots` robots
/// at `out_path`, with the shared library [`locate_cdylib`] finds.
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
    .map(|_| ())
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> FmuError + '_ {
    move |source| FmuError::Io {
        path: path.display().to_string(),
        source,
    }
}

/// [`build_fmu`] with options. Returns the packaged shape library's names, in `shape` index
/// order.
pub fn build_fmu_with(
    model: ModelKind,
    version: FmiVersion,
    robots: usize,
    out_path: &Path,
    options: &PackageOptions,
) -> Result<Vec<String>, FmuError> {
    // Before seconds of fitting: an output that could never be written is refused first.
    isoswarm_core::output::check_output(out_path).map_err(io(out_path))?;
    let mut config = FmuConfig::new(model, robots);
    if let Some(k) = options.max_neighbours {
        config.max_neighbours = k;
    }
    config.validate().map_err(FmuError::Package)?;
    let extra = user_shapes(&options.shape_files)?;
    let mut library = fit_library(&config, None)?;
    for (shape, _) in &extra {
        config.shapes.push(shape.name.clone());
        library.push(isoswarm_core::LibraryEntry {
            name: shape.name.clone(),
            function: shape.function.clone(),
        });
    }
    let component = instantiate(&config, library.clone())?;
    let xml = crate::description::model_description(&config, version, component.table());
    let lib = match &options.cdylib {
        Some(p) => p.clone(),
        None => locate_cdylib()?,
    };
    let binary = std::fs::read(&lib).map_err(io(&lib))?;

    // Written under a temporary name in --out's folder and renamed into place once complete:
    // a kill or a full disk leaves an existing FMU as it was, and nothing else is written.
    // The archive is built in memory (a few MB), so that a failed write is one error of ours,
    // never the zip writer's own report as it is dropped half-written.
    let (partial, mut file) =
        isoswarm_core::output::Partial::create(out_path).map_err(io(out_path))?;
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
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
    // The shipped shapes' texts are in the binary: no source tree is read.
    for name in &config.shapes {
        let text = match extra.iter().find(|(s, _)| s.name == *name) {
            Some((_, text)) => text.as_str(),
            None => {
                isoswarm_core::shapes::BUILTIN
                    .iter()
                    .find(|(n, _)| *n == name.as_str())
                    .ok_or_else(|| FmuError::Package(format!("{name} is not a shipped shape")))?
                    .1
            }
        };
        add(&format!("resources/shapes/{name}.toml"), text.as_bytes())?;
    }
    if model == ModelKind::Swarm {
        // The scenario the instance reads back (the shipped one, as text).
        let s = crate::swarm_model::base_scenario(None)?;
        add(
            &format!("resources/{}", crate::swarm_model::SCENARIO_FILE),
            s.source_text.as_bytes(),
        )?;
    }
    add("resources/er1.toml", ER1_TOML.as_bytes())?;
    let bytes = zip.finish().map_err(zerr)?.into_inner();
    file.write_all(&bytes)
        .and_then(|()| file.sync_all())
        .and_then(|()| partial.commit().map(|_| ()))
        .map_err(io(out_path))?;
    Ok(config.shapes)
}
