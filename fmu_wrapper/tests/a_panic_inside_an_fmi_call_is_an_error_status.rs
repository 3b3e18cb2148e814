//! A panic inside any FMI call never unwinds into the importer: the call returns Error, the
//! importer's logger gets the panic's message, the instance is in the Error state (so further
//! steps are refused), and it can still be freed. A panic while instantiating gives a null
//! instance and a message.

use std::ffi::{CStr, c_void};
use std::sync::Mutex;

use isoswarm_core::component::{Component, VariableTable};
use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use isoswarm_core::params::ControllerParams;
use isoswarm_core::{ComponentError, LibraryEntry, SwarmController};
use isoswarm_fmu::bindings::fmi3::{fmi3InstanceEnvironment, fmi3Status, fmi3String};
use isoswarm_fmu::fmi3::{
    fmi3DoStep, fmi3EnterInitializationMode, fmi3ExitInitializationMode, fmi3FreeInstance,
    fmi3GetFloat64,
};
use isoswarm_fmu::instance::{Instance, Logger, instantiate};
use isoswarm_fmu::{FmiVersion, FmuConfig, ModelKind};

/// A controller whose step panics: the model of a bug.
struct Panicking(SwarmController);

impl Component for Panicking {
    fn table(&self) -> &VariableTable {
        self.0.table()
    }
    fn get_real(&self, vr: u32, start: usize, out: &mut [f64]) -> Result<(), ComponentError> {
        self.0.get_real(vr, start, out)
    }
    fn set_real(&mut self, vr: u32, start: usize, values: &[f64]) -> Result<(), ComponentError> {
        self.0.set_real(vr, start, values)
    }
    fn get_integer(&self, vr: u32, start: usize, out: &mut [i64]) -> Result<(), ComponentError> {
        self.0.get_integer(vr, start, out)
    }
    fn set_integer(&mut self, vr: u32, start: usize, values: &[i64]) -> Result<(), ComponentError> {
        self.0.set_integer(vr, start, values)
    }
    fn get_boolean(&self, vr: u32, start: usize, out: &mut [bool]) -> Result<(), ComponentError> {
        self.0.get_boolean(vr, start, out)
    }
    fn set_boolean(
        &mut self,
        vr: u32,
        start: usize,
        values: &[bool],
    ) -> Result<(), ComponentError> {
        self.0.set_boolean(vr, start, values)
    }
    fn do_step(&mut self, _t: f64, _dt: f64) -> Result<(), ComponentError> {
        panic!("index 7 out of range for a model of 3 robots")
    }
    fn reset(&mut self) {
        self.0.reset()
    }
    fn snapshot(&self) -> Vec<u8> {
        self.0.snapshot()
    }
    fn restore(&mut self, bytes: &[u8]) -> Result<(), ComponentError> {
        self.0.restore(bytes)
    }
}

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _env: fmi3InstanceEnvironment,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the FMU passes a NUL-terminated message.
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push(m);
}

fn controller() -> SwarmController {
    let mut c: Vec<Constraint> = (0..10)
        .map(|i| {
            let a = i as f64 / 10.0 * std::f64::consts::TAU;
            Constraint::new(2.0 * a.cos(), 2.0 * a.sin(), 0.0)
        })
        .collect();
    c.push(Constraint::new(0.0, 0.0, -2.0));
    let library = vec![LibraryEntry {
        name: "ring".into(),
        function: ImplicitFunction::fit(&c).unwrap().0,
    }];
    SwarmController::new(3, 2, ControllerParams::default(), library).unwrap()
}

#[test]
fn a_panicking_step_returns_error_logs_the_message_and_leaves_the_instance_freeable() {
    let logger = Logger::Fmi3 {
        callback: Some(logger),
        env: std::ptr::null_mut::<c_void>(),
    };
    let ptr = instantiate(
        || {
            Ok(Instance::from_parts(
                "panicking",
                FmuConfig::new(ModelKind::Controller, 3),
                Box::new(Panicking(controller())),
                FmiVersion::Fmi3,
                logger,
                false,
            ))
        },
        |_| {},
    );
    assert!(!ptr.is_null());
    let ok = isoswarm_fmu::bindings::fmi3::fmi3Status_fmi3OK;
    let error = isoswarm_fmu::bindings::fmi3::fmi3Status_fmi3Error;
    let (mut event, mut terminate, mut early, mut last) = (false, false, false, 0.0);
    // SAFETY: ptr is a live instance from `instantiate`; the out-pointers are valid.
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(ptr, false, 0.0, 0.0, false, 0.0),
            ok
        );
        assert_eq!(fmi3ExitInitializationMode(ptr), ok);
        let mut step = |t: f64| {
            fmi3DoStep(
                ptr,
                t,
                0.1,
                false,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        assert_eq!(step(0.0), error);
        let log = LOG.lock().unwrap().clone();
        assert!(
            log.iter().any(|m| m.contains("fmi3DoStep")
                && m.contains("panic")
                && m.contains("index 7 out of range")),
            "{log:?}"
        );
        // The Error state refuses further steps (with a message), but not a read.
        assert_eq!(step(0.1), error);
        let log = LOG.lock().unwrap().clone();
        assert!(log.last().is_some_and(|m| m.contains("Error")), "{log:?}");
        let vr = 0u32;
        let mut x = [0.0; 3];
        let _ = fmi3GetFloat64(ptr, &vr, 1, x.as_mut_ptr(), 3);
        fmi3FreeInstance(ptr);
    }
}

#[test]
fn a_panic_while_instantiating_gives_a_null_instance_and_a_message() {
    let mut said = String::new();
    let ptr = instantiate(
        || -> Result<Instance, isoswarm_fmu::FmuError> { panic!("resources unreadable") },
        |m| said = m.to_string(),
    );
    assert!(ptr.is_null());
    assert!(said.contains("internal error"), "{said}");
}
