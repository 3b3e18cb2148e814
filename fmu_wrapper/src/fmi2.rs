//! The FMI 2.0 co-simulation C API. Every entry goes through [`guard`]; arrays are flattened
//! (value reference `1 + flat index`, 0 is time).
#![allow(non_snake_case, missing_docs, clippy::missing_safety_doc)]
// The entry points are the standard's functions, documented there.

use std::ffi::c_char;

use crate::bindings::fmi2::*;

use crate::config::FmiVersion;
use crate::error::FmuError;
use crate::instance::{
    self, Call, Instance, Logger, Status, c_str, guard, resource_dir, slice, slice_mut,
};

/// How FMI 2 spells the FMU-state argument in its messages.
const FMU_STATE: &str = "FMUstate";

fn st(s: Status) -> fmi2Status {
    s as fmi2Status
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    _nCategories: usize,
    _categories: *const fmi2String,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2SetDebugLogging", Call::Anywhere, |i| {
            i.debug = loggingOn != 0;
            Ok(Status::Ok)
        })
    })
}

/// Logs through the importer's callbacks before an instance exists.
unsafe fn log_early(functions: *const fmi2CallbackFunctions, name: *const c_char, msg: &str) {
    eprintln!("isoswarm-fmu: fmi2Instantiate: {msg}");
    if functions.is_null() {
        return;
    }
    // SAFETY: non-null pointer from the importer.
    let f = unsafe { &*functions };
    if let Some(cb) = f.logger {
        let text =
            std::ffi::CString::new(msg.replace('\0', "").replace('%', "%%")).unwrap_or_default();
        let name = if name.is_null() { c"?".as_ptr() } else { name };
        // SAFETY: the importer's logger with its own environment.
        unsafe {
            cb(
                f.componentEnvironment,
                name,
                fmi2Status_fmi2Error,
                c"logStatusError".as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    let build = || -> Result<Instance, FmuError> {
        let name = unsafe { c_str(instanceName) }.ok_or(FmuError::BadArgument {
            function: "fmi2Instantiate",
            message: "instanceName is null".into(),
        })?;
        if fmuType != fmi2Type_fmi2CoSimulation {
            return Err(FmuError::Unsupported("model exchange (fmi2ModelExchange)"));
        }
        let guid = unsafe { c_str(fmuGUID) }.ok_or(FmuError::BadArgument {
            function: "fmi2Instantiate",
            message: "fmuGUID is null".into(),
        })?;
        let loc = unsafe { c_str(fmuResourceLocation) }.ok_or(FmuError::BadArgument {
            function: "fmi2Instantiate",
            message: "fmuResourceLocation is null: the FMU needs its resources".into(),
        })?;
        let logger = if functions.is_null() {
            Logger::None
        } else {
            let f = unsafe { &*functions };
            Logger::Fmi2 {
                callback: f.logger,
                env: f.componentEnvironment,
            }
        };
        Instance::new(
            &name,
            &guid,
            &resource_dir(&loc),
            FmiVersion::Fmi2,
            logger,
            loggingOn != 0,
        )
    };
    instance::instantiate(build, |msg| unsafe {
        log_early(functions, instanceName, msg)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    unsafe { instance::free(c, "fmi2FreeInstance") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2SetupExperiment", Call::SetupExperiment, |i| {
            i.set_start_time("fmi2SetupExperiment", startTime)?;
            Ok(Status::Ok)
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    st(unsafe {
        instance::transition(
            c,
            "fmi2EnterInitializationMode",
            Call::EnterInitializationMode,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    st(unsafe {
        instance::transition(
            c,
            "fmi2ExitInitializationMode",
            Call::ExitInitializationMode,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    st(unsafe { instance::transition(c, "fmi2Terminate", Call::Terminate) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2Reset", Call::Reset, |i| {
            i.reset();
            Ok(Status::Ok)
        })
    })
}

macro_rules! getter {
    ($fname:ident, $cty:ty, $native:ty, $to_c:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *mut $cty,
        ) -> fmi2Status {
            st(unsafe {
                guard(c, stringify!($fname), Call::GetValues, |i| {
                    let vrs = slice(vr, nvr, stringify!($fname), "vr")?;
                    let out = slice_mut(value, nvr, stringify!($fname), "value")?;
                    let mut buf: Vec<$native> = vec![Default::default(); nvr];
                    i.fmi2_read(vrs, &mut buf)?;
                    for (o, b) in out.iter_mut().zip(buf) {
                        *o = $to_c(b);
                    }
                    Ok(Status::Ok)
                })
            })
        }
    };
}

macro_rules! setter {
    ($fname:ident, $cty:ty, $native:ty, $from_c:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $fname(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            nvr: usize,
            value: *const $cty,
        ) -> fmi2Status {
            st(unsafe {
                guard(c, stringify!($fname), Call::SetValues, |i| {
                    let vrs = slice(vr, nvr, stringify!($fname), "vr")?;
                    let vals = slice(value, nvr, stringify!($fname), "value")?;
                    let buf: Vec<$native> = vals.iter().map(|&v| $from_c(v)).collect();
                    i.fmi2_write(vrs, &buf)?;
                    Ok(Status::Ok)
                })
            })
        }
    };
}

// Reading into a Vec keeps the importer's buffer untouched on error.
getter!(fmi2GetReal, fmi2Real, f64, |v: f64| v);
getter!(fmi2GetInteger, fmi2Integer, i64, |v: i64| v as fmi2Integer);
getter!(fmi2GetBoolean, fmi2Boolean, bool, |v: bool| v
    as fmi2Boolean);
setter!(fmi2SetReal, fmi2Real, f64, |v: f64| v);
setter!(fmi2SetInteger, fmi2Integer, i64, |v: fmi2Integer| v as i64);
setter!(fmi2SetBoolean, fmi2Boolean, bool, |v: fmi2Boolean| v != 0);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *mut fmi2String,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetString", Call::GetValues, |_| {
            if nvr == 0 {
                Ok(Status::Ok)
            } else {
                Err(FmuError::Unsupported(
                    "fmi2GetString (the FMU has no string variables)",
                ))
            }
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    nvr: usize,
    _value: *const fmi2String,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2SetString", Call::SetValues, |_| {
            if nvr == 0 {
                Ok(Status::Ok)
            } else {
                Err(FmuError::Unsupported(
                    "fmi2SetString (the FMU has no string variables)",
                ))
            }
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    st(unsafe { instance::get_fmu_state(c, "fmi2GetFMUstate", FMU_STATE, state) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    st(unsafe { instance::set_fmu_state(c, "fmi2SetFMUstate", FMU_STATE, state) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    st(unsafe { instance::free_fmu_state(c, "fmi2FreeFMUstate", state) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    st(unsafe {
        instance::serialized_fmu_state_size(c, "fmi2SerializedFMUstateSize", FMU_STATE, state, size)
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // fmi2Byte is C's char: the same bytes as u8.
    st(unsafe {
        instance::serialize_fmu_state(
            c,
            "fmi2SerializeFMUstate",
            FMU_STATE,
            state,
            serializedState.cast(),
            size,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    st(unsafe {
        instance::deserialize_fmu_state(
            c,
            "fmi2DeSerializeFMUstate",
            FMU_STATE,
            serializedState.cast(),
            size,
            state,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetDirectionalDerivative", Call::Anywhere, |_| {
            Err(FmuError::Unsupported("fmi2GetDirectionalDerivative"))
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2SetRealInputDerivatives", Call::Anywhere, |_| {
            Err(FmuError::Unsupported(
                "fmi2SetRealInputDerivatives (canInterpolateInputs=\"false\")",
            ))
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetRealOutputDerivatives", Call::Anywhere, |_| {
            Err(FmuError::Unsupported(
                "fmi2GetRealOutputDerivatives (maxOutputDerivativeOrder=0)",
            ))
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2DoStep", Call::DoStep, |i| {
            i.step(currentCommunicationPoint, communicationStepSize)?;
            Ok(Status::Ok)
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2CancelStep", Call::CancelStep, |_| {
            Err(FmuError::Unsupported(
                "fmi2CancelStep (steps are synchronous: nothing to cancel)",
            ))
        })
    })
}

fn no_status(name: &'static str) -> Result<Status, FmuError> {
    Err(FmuError::Unsupported(name))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetStatus", Call::Anywhere, |_| {
            // Steps complete synchronously: a DoStep is never pending.
            if s == fmi2StatusKind_fmi2DoStepStatus && !value.is_null() {
                *value = fmi2Status_fmi2OK;
                return Ok(Status::Ok);
            }
            no_status("fmi2GetStatus for this status kind")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetRealStatus", Call::Anywhere, |i| {
            if s == fmi2StatusKind_fmi2LastSuccessfulTime && !value.is_null() {
                *value = i.time;
                return Ok(Status::Ok);
            }
            no_status("fmi2GetRealStatus for this status kind")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetIntegerStatus", Call::Anywhere, |_| {
            no_status("fmi2GetIntegerStatus")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetBooleanStatus", Call::Anywhere, |_| {
            if s == fmi2StatusKind_fmi2Terminated && !value.is_null() {
                *value = 0;
                return Ok(Status::Ok);
            }
            no_status("fmi2GetBooleanStatus for this status kind")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    st(unsafe {
        guard(c, "fmi2GetStringStatus", Call::Anywhere, |_| {
            no_status("fmi2GetStringStatus")
        })
    })
}

// Every signature checked against the standard's header at compile time.
const _: () = {
    let _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);
    let _: fmi2GetVersionTYPE = Some(fmi2GetVersion);
    let _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);
    let _: fmi2InstantiateTYPE = Some(fmi2Instantiate);
    let _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);
    let _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);
    let _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);
    let _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);
    let _: fmi2TerminateTYPE = Some(fmi2Terminate);
    let _: fmi2ResetTYPE = Some(fmi2Reset);
    let _: fmi2GetRealTYPE = Some(fmi2GetReal);
    let _: fmi2GetIntegerTYPE = Some(fmi2GetInteger);
    let _: fmi2GetBooleanTYPE = Some(fmi2GetBoolean);
    let _: fmi2GetStringTYPE = Some(fmi2GetString);
    let _: fmi2SetRealTYPE = Some(fmi2SetReal);
    let _: fmi2SetIntegerTYPE = Some(fmi2SetInteger);
    let _: fmi2SetBooleanTYPE = Some(fmi2SetBoolean);
    let _: fmi2SetStringTYPE = Some(fmi2SetString);
    let _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);
    let _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);
    let _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);
    let _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);
    let _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);
    let _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    let _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);
    let _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);
    let _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);
    let _: fmi2DoStepTYPE = Some(fmi2DoStep);
    let _: fmi2CancelStepTYPE = Some(fmi2CancelStep);
    let _: fmi2GetStatusTYPE = Some(fmi2GetStatus);
    let _: fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);
    let _: fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);
    let _: fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);
    let _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
};
