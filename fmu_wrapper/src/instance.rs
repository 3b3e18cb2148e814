//! The FMU instance behind both standards' C API: its state machine, the one guard every
//! `extern "C"` function goes through, value access by reference, and FMU states.

use std::ffi::{CString, c_void};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::ptr;

use isoswarm_core::component::{Causality, Component, ValueType, Variability, Variable};
use isoswarm_core::{ComponentError, VariableTable};

use crate::config::{FmiVersion, FmuConfig};
use crate::error::FmuError;

/// FMI status codes (the same numbers in FMI 2 and 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
#[repr(u32)]
pub enum Status {
    /// All well.
    Ok = 0,
    /// Something to note.
    Warning = 1,
    /// The call did not complete; the instance is unchanged.
    Discard = 2,
    /// The call failed.
    Error = 3,
    /// The instance is unusable.
    Fatal = 4,
}

/// The states of the co-simulation state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After instantiation (or reset): parameters and inputs may be set.
    Instantiated,
    /// Between enter and exit initialisation mode.
    InitializationMode,
    /// Stepping.
    StepMode,
    /// After terminate: values may be read.
    Terminated,
    /// After a failure the instance cannot recover from by itself: reset, free, get or set the
    /// FMU state.
    Error,
}

impl State {
    /// Name for messages.
    pub fn name(self) -> &'static str {
        match self {
            Self::Instantiated => "Instantiated",
            Self::InitializationMode => "InitializationMode",
            Self::StepMode => "StepMode",
            Self::Terminated => "Terminated",
            Self::Error => "Error",
        }
    }

    fn bit(self) -> u8 {
        1 << (self as u8)
    }
}

/// A set of states in which a function is allowed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct States(u8);

impl States {
    /// Every state.
    pub const ANY: States = States(0x1f);
    /// Only after instantiation.
    pub const INSTANTIATED: States = States(1);
    /// Initialisation mode only.
    pub const INIT: States = States(2);
    /// Step mode only.
    pub const STEP: States = States(4);
    /// Where values may be set.
    pub const SETTABLE: States = States(1 | 2 | 4);
    /// Where values may be read.
    pub const READABLE: States = States(2 | 4 | 8 | 16);

    fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }

    fn names(self) -> String {
        [
            State::Instantiated,
            State::InitializationMode,
            State::StepMode,
            State::Terminated,
            State::Error,
        ]
        .iter()
        .filter(|s| self.contains(**s))
        .map(|s| s.name())
        .collect::<Vec<_>>()
        .join(", ")
    }
}

/// An FMI function as the state machine sees it; both standards map theirs onto these. This FMU
/// has neither FMI 3's event mode nor its configuration mode, so FMI 3 goes from initialisation
/// straight to step mode as FMI 2 does, and its mode-changing extras are [`Call::Anywhere`]
/// calls that answer "not supported".
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// Allowed in every state and changes none: logging, freeing, FMU states, status queries,
    /// and the functions this FMU does not support.
    Anywhere,
    /// FMI 2's experiment setup (FMI 3 passes the start time on entering initialisation).
    SetupExperiment,
    /// Enter initialisation mode.
    EnterInitializationMode,
    /// Exit initialisation mode, into step mode.
    ExitInitializationMode,
    /// FMI 3's enter step mode: without event mode the instance is in step mode already.
    EnterStepMode,
    /// A communication step.
    DoStep,
    /// FMI 2's cancel step.
    CancelStep,
    /// Terminate.
    Terminate,
    /// Back to instantiated, from any state.
    Reset,
    /// Reading values.
    GetValues,
    /// Writing values (which variable may be set in which state is checked per variable).
    SetValues,
}

impl Call {
    /// The state machine: where each call is allowed and where a successful one leads.
    const fn rule(self) -> (States, Option<State>) {
        match self {
            Self::Anywhere => (States::ANY, None),
            Self::SetupExperiment => (States::INSTANTIATED, None),
            Self::EnterInitializationMode => {
                (States::INSTANTIATED, Some(State::InitializationMode))
            }
            Self::ExitInitializationMode => (States::INIT, Some(State::StepMode)),
            Self::EnterStepMode | Self::DoStep | Self::CancelStep => (States::STEP, None),
            Self::Terminate => (States::STEP, Some(State::Terminated)),
            Self::Reset => (States::ANY, Some(State::Instantiated)),
            Self::GetValues => (States::READABLE, None),
            Self::SetValues => (States::SETTABLE, None),
        }
    }

    /// The states in which the call is allowed.
    pub const fn allowed(self) -> States {
        self.rule().0
    }

    /// The state a successful call leads to, if it changes the state.
    pub const fn next(self) -> Option<State> {
        self.rule().1
    }
}

/// The importer's logger.
#[derive(Debug, Clone, Copy)]
pub enum Logger {
    /// No logger given.
    None,
    /// FMI 2's variadic logger and its environment.
    Fmi2 {
        /// The callback.
        callback: crate::bindings::fmi2::fmi2CallbackLogger,
        /// Its first argument.
        env: *mut c_void,
    },
    /// FMI 3's log-message callback and its environment.
    Fmi3 {
        /// The callback.
        callback: crate::bindings::fmi3::fmi3LogMessageCallback,
        /// Its first argument.
        env: *mut c_void,
    },
}

const MAGIC: u64 = 0x6973_6f73_7761_726d; // "isoswarm"
const STATE_TAG: [u8; 4] = *b"ISWS";
const STATE_FORMAT: u32 = 2;

/// One FMU instance.
pub struct Instance {
    magic: u64,
    /// The instance name given by the importer.
    pub name: CString,
    /// Where the state machine is.
    pub state: State,
    /// The model.
    pub component: Box<dyn Component>,
    /// What this FMU is.
    pub config: FmuConfig,
    /// The standard this instance was created through.
    pub version: FmiVersion,
    logger: Logger,
    /// Whether debug messages are passed to the logger (errors always are).
    pub debug: bool,
    /// Current communication point (s).
    pub time: f64,
    /// FMI 2: flat index → (variable index, element).
    flat_map: Vec<(u32, u32)>,
}

/// A saved FMU state.
pub struct SavedState {
    magic: u64,
    time: f64,
    state: State,
    snapshot: Vec<u8>,
}

/// Maps a Rust value type to the component's accessors.
pub trait Access: Copy + Default {
    /// The table type.
    const TYPE: ValueType;
    /// Reads.
    fn get(
        c: &dyn Component,
        vr: u32,
        start: usize,
        out: &mut [Self],
    ) -> Result<(), ComponentError>;
    /// Writes.
    fn set(c: &mut dyn Component, vr: u32, start: usize, v: &[Self]) -> Result<(), ComponentError>;
    /// The value of `time` (vr 0) in this type, if it has it.
    fn time(t: f64) -> Option<Self>;
}

impl Access for f64 {
    const TYPE: ValueType = ValueType::Real;
    fn get(c: &dyn Component, vr: u32, s: usize, o: &mut [f64]) -> Result<(), ComponentError> {
        c.get_real(vr, s, o)
    }
    fn set(c: &mut dyn Component, vr: u32, s: usize, v: &[f64]) -> Result<(), ComponentError> {
        c.set_real(vr, s, v)
    }
    fn time(t: f64) -> Option<f64> {
        Some(t)
    }
}

impl Access for i64 {
    const TYPE: ValueType = ValueType::Integer;
    fn get(c: &dyn Component, vr: u32, s: usize, o: &mut [i64]) -> Result<(), ComponentError> {
        c.get_integer(vr, s, o)
    }
    fn set(c: &mut dyn Component, vr: u32, s: usize, v: &[i64]) -> Result<(), ComponentError> {
        c.set_integer(vr, s, v)
    }
    fn time(_: f64) -> Option<i64> {
        None
    }
}

impl Access for bool {
    const TYPE: ValueType = ValueType::Boolean;
    fn get(c: &dyn Component, vr: u32, s: usize, o: &mut [bool]) -> Result<(), ComponentError> {
        c.get_boolean(vr, s, o)
    }
    fn set(c: &mut dyn Component, vr: u32, s: usize, v: &[bool]) -> Result<(), ComponentError> {
        c.set_boolean(vr, s, v)
    }
    fn time(_: f64) -> Option<bool> {
        None
    }
}

/// A resource location as the importer passed it (an FMI 2 `file:` URI or an FMI 3 path) as a
/// directory path.
pub fn resource_dir(location: &str) -> PathBuf {
    let rest = match location.strip_prefix("file://") {
        Some(r) => r.strip_prefix("localhost").unwrap_or(r),
        None => location.strip_prefix("file:").unwrap_or(location),
    };
    let bytes = rest.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%'
            && i + 2 < bytes.len()
            && let Some(b) = std::str::from_utf8(&bytes[i + 1..i + 3])
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok())
        {
            out.push(b);
            i += 3;
            continue;
        }
        out.push(bytes[i]);
        i += 1;
    }
    PathBuf::from(String::from_utf8_lossy(&out).into_owned())
}

impl Instance {
    /// Reads the FMU's configuration from `resources`, builds the model and checks that the
    /// importer's token is the one this build would write for it.
    pub fn new(
        name: &str,
        token: &str,
        resources: &Path,
        version: FmiVersion,
        logger: Logger,
        debug: bool,
    ) -> Result<Self, FmuError> {
        let config = FmuConfig::read(resources)?;
        let library = crate::model::load_library(&config, Some(resources))?;
        let component = crate::model::instantiate_in(&config, library, Some(resources))?;
        let expected = crate::description::guid(&config, version, component.table());
        if token != expected {
            return Err(FmuError::Config(format!(
                "token {token} does not match this binary's {expected} for {}: \
                 the description and the binary come from different builds",
                resources.display()
            )));
        }
        Ok(Self::from_parts(
            name, config, component, version, logger, debug,
        ))
    }

    /// An instance around an already built component (tests, the native reference).
    pub fn from_parts(
        name: &str,
        config: FmuConfig,
        component: Box<dyn Component>,
        version: FmiVersion,
        logger: Logger,
        debug: bool,
    ) -> Self {
        let mut flat_map = Vec::with_capacity(component.table().flat_len());
        for (i, v) in component.table().variables().iter().enumerate() {
            for e in 0..v.len() {
                flat_map.push((i as u32, e as u32));
            }
        }
        Self {
            magic: MAGIC,
            name: CString::new(name.replace('\0', "")).unwrap_or_default(),
            state: State::Instantiated,
            component,
            config,
            version,
            logger,
            debug,
            time: 0.0,
            flat_map,
        }
    }

    /// The variable table.
    pub fn table(&self) -> &VariableTable {
        self.component.table()
    }

    /// Sends a message to the importer's logger (errors always; the rest when debug is on).
    pub fn log(&self, status: Status, message: &str) {
        if status < Status::Error && !self.debug {
            return;
        }
        let category = match status {
            Status::Ok => c"logAll",
            Status::Warning => c"logStatusWarning",
            Status::Discard => c"logStatusDiscard",
            Status::Error => c"logStatusError",
            Status::Fatal => c"logStatusFatal",
        };
        match self.logger {
            Logger::None => {}
            Logger::Fmi2 { callback, env } => {
                // The FMI 2 logger is printf-like and importers pass it to printf or cannot
                // expand it at all: hand over the finished text with '%' escaped.
                let text =
                    CString::new(message.replace('\0', "").replace('%', "%%")).unwrap_or_default();
                if let Some(cb) = callback {
                    // SAFETY: the importer gave this callback and environment for this use.
                    unsafe {
                        cb(
                            env,
                            self.name.as_ptr(),
                            status as u32,
                            category.as_ptr(),
                            text.as_ptr(),
                        )
                    };
                }
            }
            Logger::Fmi3 { callback, env } => {
                let text = CString::new(message.replace('\0', "")).unwrap_or_default();
                if let Some(cb) = callback {
                    // SAFETY: as above.
                    unsafe { cb(env, status as u32, category.as_ptr(), text.as_ptr()) };
                }
            }
        }
    }

    fn check_settable(&self, var: &Variable) -> Result<(), FmuError> {
        let ok = match (var.causality, self.state) {
            (Causality::Output | Causality::Local, _) => false,
            (Causality::Input, _) => true,
            (_, State::Instantiated | State::InitializationMode) => true,
            (Causality::Parameter, State::StepMode) => var.variability == Variability::Tunable,
            _ => false,
        };
        if ok {
            Ok(())
        } else {
            Err(ComponentError::InvalidValue {
                name: var.name.clone(),
                message: format!(
                    "a {} {} variable cannot be set in state {}",
                    var.variability.as_str(),
                    var.causality.as_str(),
                    self.state.name()
                ),
            }
            .into())
        }
    }

    fn flat(&self, vr: u32) -> Result<(usize, usize), FmuError> {
        let i = (vr as usize).wrapping_sub(1);
        self.flat_map
            .get(i)
            .map(|&(v, e)| (v as usize, e as usize))
            .ok_or(FmuError::Component(ComponentError::UnknownValueReference(
                vr,
            )))
    }

    /// FMI 2: reads scalars by flat value reference.
    pub fn fmi2_read<T: Access>(&self, vrs: &[u32], out: &mut [T]) -> Result<(), FmuError> {
        let mut i = 0;
        while i < vrs.len() {
            if vrs[i] == 0 {
                out[i] = T::time(self.time).ok_or_else(|| type_error("time", T::TYPE))?;
                i += 1;
                continue;
            }
            let (v, e) = self.flat(vrs[i])?;
            let run = run_length(vrs, i, &self.table().variables()[v], e);
            T::get(&*self.component, v as u32 + 1, e, &mut out[i..i + run])?;
            i += run;
        }
        Ok(())
    }

    /// FMI 2: writes scalars by flat value reference.
    pub fn fmi2_write<T: Access>(&mut self, vrs: &[u32], vals: &[T]) -> Result<(), FmuError> {
        let mut i = 0;
        while i < vrs.len() {
            if vrs[i] == 0 {
                return Err(FmuError::Component(ComponentError::NotSettable {
                    name: "time".into(),
                    causality: "independent",
                }));
            }
            let (v, e) = self.flat(vrs[i])?;
            let var = &self.table().variables()[v];
            self.check_settable(var)?;
            let run = run_length(vrs, i, var, e);
            T::set(&mut *self.component, v as u32 + 1, e, &vals[i..i + run])?;
            i += run;
        }
        Ok(())
    }

    fn fmi3_var(&self, vr: u32, fmi3_type: &str) -> Result<&Variable, FmuError> {
        let var = self.table().get(vr)?;
        let declared = crate::description::fmi3_type(var);
        if declared != fmi3_type {
            return Err(ComponentError::WrongType {
                name: var.name.clone(),
                actual: declared,
                requested: leak_free_name(fmi3_type),
            }
            .into());
        }
        Ok(var)
    }

    /// FMI 3: reads whole variables (arrays in row-major order), checking the value count.
    pub fn fmi3_read<T: Access>(
        &self,
        vrs: &[u32],
        out: &mut [T],
        fmi3_type: &str,
    ) -> Result<(), FmuError> {
        let mut off = 0;
        for &vr in vrs {
            if vr == 0 && fmi3_type == "Float64" {
                let slot = out
                    .get_mut(off)
                    .ok_or_else(|| count_error(vrs.len(), off + 1))?;
                *slot = T::time(self.time).ok_or_else(|| type_error("time", T::TYPE))?;
                off += 1;
                continue;
            }
            let len = self.fmi3_var(vr, fmi3_type)?.len();
            let given = out.len();
            let dst = out
                .get_mut(off..off + len)
                .ok_or_else(|| count_error(given, off + len))?;
            T::get(&*self.component, vr, 0, dst)?;
            off += len;
        }
        if off != out.len() {
            return Err(count_error(out.len(), off));
        }
        Ok(())
    }

    /// FMI 3: writes whole variables.
    pub fn fmi3_write<T: Access>(
        &mut self,
        vrs: &[u32],
        vals: &[T],
        fmi3_type: &str,
    ) -> Result<(), FmuError> {
        let mut off = 0;
        for &vr in vrs {
            if vr == 0 {
                return Err(FmuError::Component(ComponentError::NotSettable {
                    name: "time".into(),
                    causality: "independent",
                }));
            }
            let var = self.fmi3_var(vr, fmi3_type)?;
            self.check_settable(var)?;
            let len = var.len();
            let src = vals
                .get(off..off + len)
                .ok_or_else(|| count_error(vals.len(), off + len))?;
            T::set(&mut *self.component, vr, 0, src)?;
            off += len;
        }
        if off != vals.len() {
            return Err(count_error(vals.len(), off));
        }
        Ok(())
    }

    /// Sets the start time (FMI 2 at experiment setup, FMI 3 on entering initialisation mode).
    pub fn set_start_time(&mut self, function: &'static str, start: f64) -> Result<(), FmuError> {
        if !start.is_finite() {
            return Err(FmuError::BadArgument {
                function,
                message: format!("startTime {start} is not finite"),
            });
        }
        self.time = start;
        Ok(())
    }

    /// Advances the model by one communication step.
    pub fn step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        self.component.do_step(t, h)?;
        self.time = t + h;
        Ok(())
    }

    /// The model and time as after instantiation ([`Call::Reset`] sets the state).
    pub fn reset(&mut self) {
        self.component.reset();
        self.time = 0.0;
    }

    /// The current FMU state.
    pub fn save(&self) -> SavedState {
        SavedState {
            magic: MAGIC,
            time: self.time,
            state: self.state,
            snapshot: self.component.snapshot(),
        }
    }

    /// Restores a saved state.
    pub fn load(&mut self, s: &SavedState) -> Result<(), FmuError> {
        if s.magic != MAGIC {
            return Err(FmuError::Component(ComponentError::BadSnapshot(
                "not an FMU state of this FMU".into(),
            )));
        }
        self.component.restore(&s.snapshot)?;
        self.time = s.time;
        self.state = match s.state {
            State::Error => State::StepMode,
            st => st,
        };
        Ok(())
    }
}

impl SavedState {
    /// The serialised bytes (restorable in another process).
    pub fn serialize(&self) -> Vec<u8> {
        let mut o = isoswarm_core::sealed::begin(STATE_TAG, STATE_FORMAT);
        o.reserve(self.snapshot.len() + 13);
        o.extend_from_slice(&self.time.to_le_bytes());
        o.push(self.state as u8);
        o.extend_from_slice(&self.snapshot);
        isoswarm_core::sealed::finish(o)
    }

    /// Reads bytes written by [`SavedState::serialize`].
    pub fn deserialize(b: &[u8]) -> Result<Self, FmuError> {
        let bad = |m: String| FmuError::Component(ComponentError::BadSnapshot(m));
        let b = isoswarm_core::sealed::open(STATE_TAG, STATE_FORMAT, "isoswarm FMU state", b)
            .map_err(bad)?;
        if b.len() < 9 {
            return Err(bad(format!(
                "a serialised FMU state of {} bytes is too short",
                b.len()
            )));
        }
        let time = f64::from_le_bytes(b[..8].try_into().expect("8 bytes"));
        let state = match b[8] {
            0 => State::Instantiated,
            1 => State::InitializationMode,
            2 => State::StepMode,
            3 => State::Terminated,
            _ => State::Error,
        };
        Ok(Self {
            magic: MAGIC,
            time,
            state,
            snapshot: b[9..].to_vec(),
        })
    }
}

fn leak_free_name(t: &str) -> &'static str {
    match t {
        "Float64" => "Float64",
        "Int64" => "Int64",
        "UInt64" => "UInt64",
        "Boolean" => "Boolean",
        _ => "another type",
    }
}

fn type_error(name: &str, ty: ValueType) -> FmuError {
    FmuError::Component(ComponentError::WrongType {
        name: name.into(),
        actual: "real",
        requested: ty.as_str(),
    })
}

fn count_error(given: usize, needed: usize) -> FmuError {
    FmuError::BadArgument {
        function: "value access",
        message: format!("{given} values passed, the value references need {needed}"),
    }
}

/// How many of `vrs[i..]` are consecutive elements of `var` starting at element `e`.
fn run_length(vrs: &[u32], i: usize, var: &Variable, e: usize) -> usize {
    let mut run = 1;
    while i + run < vrs.len() && e + run < var.len() && vrs[i + run] == vrs[i] + run as u32 {
        run += 1;
    }
    run
}

/// The one guard of every `extern "C"` entry: null and identity checks of the instance, the
/// state machine (whether `call` is allowed, and its transition once `f` succeeds),
/// `catch_unwind`, error to status, and the message to the importer's logger.
///
/// # Safety
/// `ptr` is null or a pointer this library returned from an instantiate function and has not
/// freed.
pub unsafe fn guard(
    ptr: *mut c_void,
    function: &'static str,
    call: Call,
    f: impl FnOnce(&mut Instance) -> Result<Status, FmuError>,
) -> Status {
    let allowed = call.allowed();
    if ptr.is_null() {
        eprintln!("isoswarm-fmu: {function} called with a null instance");
        return Status::Error;
    }
    // SAFETY: the caller guarantees ptr came from Box::into_raw in an instantiate function.
    let inst = unsafe { &mut *(ptr as *mut Instance) };
    if inst.magic != MAGIC {
        eprintln!("isoswarm-fmu: {function} called with a pointer that is not an instance");
        return Status::Error;
    }
    if !allowed.contains(inst.state) {
        let e = FmuError::WrongState {
            function,
            state: inst.state.name(),
            allowed: allowed.names(),
        };
        inst.log(Status::Error, &e.to_string());
        return Status::Error;
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(Ok(s)) => {
            if let Some(next) = call.next() {
                inst.state = next;
            }
            s
        }
        Ok(Err(e)) => {
            inst.log(Status::Error, &format!("{function}: {e}"));
            Status::Error
        }
        Err(panic) => {
            let msg = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            inst.state = State::Error;
            inst.log(
                Status::Error,
                &format!("{function}: internal error (panic: {msg}); the instance is now in the Error state"),
            );
            Status::Error
        }
    }
}

/// A call that only moves the state machine ([`Call::next`]), after the guard's checks.
///
/// # Safety
/// As for [`guard`].
pub unsafe fn transition(ptr: *mut c_void, function: &'static str, call: Call) -> Status {
    unsafe { guard(ptr, function, call, |_| Ok(Status::Ok)) }
}

/// Instantiation's common part: `build` runs without letting a panic out; a failure goes to
/// `log_early` (the importer's logger, as no instance exists) and gives a null instance.
pub fn instantiate(
    build: impl FnOnce() -> Result<Instance, FmuError>,
    log_early: impl FnOnce(&str),
) -> *mut c_void {
    match catch_unwind(AssertUnwindSafe(build)) {
        Ok(Ok(inst)) => Box::into_raw(Box::new(inst)).cast(),
        Ok(Err(e)) => {
            log_early(&e.to_string());
            ptr::null_mut()
        }
        Err(_) => {
            log_early("internal error (panic)");
            ptr::null_mut()
        }
    }
}

/// Frees an instance [`instantiate`] made; anything else is reported and left alone.
///
/// # Safety
/// As for [`guard`].
pub unsafe fn free(ptr: *mut c_void, function: &'static str) {
    let s = unsafe { guard(ptr, function, Call::Anywhere, |_| Ok(Status::Ok)) };
    if s == Status::Ok {
        // SAFETY: the guard checked this is a live instance of ours.
        drop(unsafe { Box::from_raw(ptr as *mut Instance) });
    }
}

// The FMU-state functions of both standards. They differ only in names: `function` is the
// entry point's, `arg` the standard's spelling of its state argument ("FMUstate", "FMUState").

fn null_state(function: &'static str, what: String) -> FmuError {
    FmuError::BadArgument {
        function,
        message: format!("{what} is null"),
    }
}

/// Stores a saved state into `*slot`: a new one if it is null, else over the one it holds.
///
/// # Safety
/// `*slot` is null or a state this library made and has not freed.
unsafe fn put_state(slot: &mut *mut c_void, saved: SavedState) {
    if slot.is_null() {
        *slot = Box::into_raw(Box::new(saved)).cast();
    } else {
        // SAFETY: by the caller.
        unsafe { *slot.cast::<SavedState>() = saved };
    }
}

/// Get FMU state: saves the instance into `*slot`.
///
/// # Safety
/// As for [`guard`]; `slot` is null or points to null or to a state this library made.
pub unsafe fn get_fmu_state(
    ptr: *mut c_void,
    function: &'static str,
    arg: &'static str,
    slot: *mut *mut c_void,
) -> Status {
    unsafe {
        guard(ptr, function, Call::Anywhere, |i| {
            if slot.is_null() {
                return Err(null_state(function, arg.into()));
            }
            put_state(&mut *slot, i.save());
            Ok(Status::Ok)
        })
    }
}

/// Set FMU state: restores the instance from `state`.
///
/// # Safety
/// As for [`guard`]; `state` is null or a state this library made.
pub unsafe fn set_fmu_state(
    ptr: *mut c_void,
    function: &'static str,
    arg: &'static str,
    state: *mut c_void,
) -> Status {
    unsafe {
        guard(ptr, function, Call::Anywhere, |i| {
            if state.is_null() {
                return Err(null_state(function, arg.into()));
            }
            i.load(&*(state as *const SavedState))?;
            Ok(Status::Ok)
        })
    }
}

/// Free FMU state: frees `*slot` (if any) and nulls it.
///
/// # Safety
/// As for [`guard`]; `slot` is null or points to null or to a state this library made.
pub unsafe fn free_fmu_state(
    ptr: *mut c_void,
    function: &'static str,
    slot: *mut *mut c_void,
) -> Status {
    unsafe {
        guard(ptr, function, Call::Anywhere, |_| {
            if !slot.is_null() && !(*slot).is_null() {
                drop(Box::from_raw(*slot as *mut SavedState));
                *slot = ptr::null_mut();
            }
            Ok(Status::Ok)
        })
    }
}

/// Serialized FMU state size: the byte count of `state` serialised.
///
/// # Safety
/// As for [`guard`]; `state` is null or a state this library made; `size` is null or writable.
pub unsafe fn serialized_fmu_state_size(
    ptr: *mut c_void,
    function: &'static str,
    arg: &'static str,
    state: *mut c_void,
    size: *mut usize,
) -> Status {
    unsafe {
        guard(ptr, function, Call::Anywhere, |_| {
            if state.is_null() || size.is_null() {
                return Err(null_state(function, format!("{arg} or size")));
            }
            *size = (*(state as *const SavedState)).serialize().len();
            Ok(Status::Ok)
        })
    }
}

/// Serialize FMU state: writes `state` into the importer's buffer of `size` bytes.
///
/// # Safety
/// As for [`guard`]; `state` is null or a state this library made; a non-null `out` has `size`
/// writable bytes.
pub unsafe fn serialize_fmu_state(
    ptr: *mut c_void,
    function: &'static str,
    arg: &'static str,
    state: *mut c_void,
    out: *mut u8,
    size: usize,
) -> Status {
    unsafe {
        guard(ptr, function, Call::Anywhere, |_| {
            if state.is_null() {
                return Err(null_state(function, arg.into()));
            }
            let bytes = (*(state as *const SavedState)).serialize();
            if size < bytes.len() {
                return Err(FmuError::BadArgument {
                    function,
                    message: format!("buffer of {size} bytes, the state needs {}", bytes.len()),
                });
            }
            slice_mut(out, bytes.len(), function, "serializedState")?.copy_from_slice(&bytes);
            Ok(Status::Ok)
        })
    }
}

/// Deserialize FMU state: reads `size` bytes into `*slot`.
///
/// # Safety
/// As for [`guard`]; a non-null `bytes` has `size` readable bytes; `slot` is null or points to
/// null or to a state this library made.
pub unsafe fn deserialize_fmu_state(
    ptr: *mut c_void,
    function: &'static str,
    arg: &'static str,
    bytes: *const u8,
    size: usize,
    slot: *mut *mut c_void,
) -> Status {
    unsafe {
        guard(ptr, function, Call::Anywhere, |_| {
            if slot.is_null() {
                return Err(null_state(function, arg.into()));
            }
            let bytes = slice(bytes, size, function, "serializedState")?;
            put_state(&mut *slot, SavedState::deserialize(bytes)?);
            Ok(Status::Ok)
        })
    }
}

/// A slice from an importer's pointer and count; null is an error unless the count is 0.
///
/// # Safety
/// A non-null `p` points to `n` valid elements.
pub unsafe fn slice<'a, T>(
    p: *const T,
    n: usize,
    function: &'static str,
    what: &str,
) -> Result<&'a [T], FmuError> {
    if n == 0 {
        return Ok(&[]);
    }
    if p.is_null() {
        return Err(FmuError::BadArgument {
            function,
            message: format!("{what} is null but {n} values are announced"),
        });
    }
    // SAFETY: by the caller.
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// Mutable counterpart of [`slice()`].
///
/// # Safety
/// A non-null `p` points to `n` valid, writable elements.
pub unsafe fn slice_mut<'a, T>(
    p: *mut T,
    n: usize,
    function: &'static str,
    what: &str,
) -> Result<&'a mut [T], FmuError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if p.is_null() {
        return Err(FmuError::BadArgument {
            function,
            message: format!("{what} is null but {n} values are announced"),
        });
    }
    // SAFETY: by the caller.
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string argument, `None` if null.
///
/// # Safety
/// A non-null `p` is a NUL-terminated string.
pub unsafe fn c_str<'a>(p: *const std::ffi::c_char) -> Option<std::borrow::Cow<'a, str>> {
    if p.is_null() {
        None
    } else {
        // SAFETY: by the caller.
        Some(unsafe { std::ffi::CStr::from_ptr(p) }.to_string_lossy())
    }
}
