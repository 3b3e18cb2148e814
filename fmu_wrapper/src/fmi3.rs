//! The FMI 3.0 co-simulation C API. Every entry goes through [`guard`]; arrays are accessed
//! whole, in row-major order, with `nValues` checked against the variables' sizes.
#![allow(
    non_snake_case,
    missing_docs,
    clippy::missing_safety_doc,
    clippy::too_many_arguments
)]
// The entry points are the standard's functions, documented there.

use std::ffi::c_char;
use std::ptr;

use crate::bindings::fmi3::*;

use crate::config::FmiVersion;
use crate::error::FmuError;
use crate::instance::{
    self, Call, Instance, Logger, Status, c_str, guard, resource_dir, slice, slice_mut,
};

/// How FMI 3 spells the FMU-state argument in its messages.
const FMU_STATE: &str = "FMUState";

fn st(s: Status) -> fmi3Status {
    s as fmi3Status
}

#[unsafe(no_mangle)]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    _nCategories: usize,
    _categories: *const fmi3String,
) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3SetDebugLogging", Call::Anywhere, |i| {
            i.debug = loggingOn;
            Ok(Status::Ok)
        })
    })
}

fn log_early(cb: fmi3LogMessageCallback, env: fmi3InstanceEnvironment, msg: &str) {
    eprintln!("isoswarm-fmu: fmi3Instantiate: {msg}");
    if let Some(cb) = cb {
        let text = std::ffi::CString::new(msg.replace('\0', "")).unwrap_or_default();
        // SAFETY: the importer's callback with its own environment.
        unsafe {
            cb(
                env,
                fmi3Status_fmi3Error,
                c"logStatusError".as_ptr(),
                text.as_ptr(),
            )
        };
    }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    _nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _intermediateUpdate: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let build = || -> Result<Instance, FmuError> {
        let bad = |message: &str| FmuError::BadArgument {
            function: "fmi3InstantiateCoSimulation",
            message: message.into(),
        };
        let name = unsafe { c_str(instanceName) }.ok_or_else(|| bad("instanceName is null"))?;
        let token = unsafe { c_str(instantiationToken) }
            .ok_or_else(|| bad("instantiationToken is null"))?;
        let path = unsafe { c_str(resourcePath) }
            .ok_or_else(|| bad("resourcePath is null: the FMU needs its resources"))?;
        if eventModeUsed {
            return Err(FmuError::Unsupported("event mode (hasEventMode=\"false\")"));
        }
        Instance::new(
            &name,
            &token,
            &resource_dir(&path),
            FmiVersion::Fmi3,
            Logger::Fmi3 {
                callback: logMessage,
                env: instanceEnvironment,
            },
            loggingOn,
        )
    };
    instance::instantiate(build, |msg| log_early(logMessage, instanceEnvironment, msg))
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
) -> fmi3Instance {
    log_early(
        logMessage,
        instanceEnvironment,
        "model exchange is not supported by this FMU (co-simulation only)",
    );
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: fmi3LogMessageCallback,
    _clockUpdate: fmi3ClockUpdateCallback,
    _lockPreemption: fmi3LockPreemptionCallback,
    _unlockPreemption: fmi3UnlockPreemptionCallback,
) -> fmi3Instance {
    log_early(
        logMessage,
        instanceEnvironment,
        "scheduled execution is not supported by this FMU (co-simulation only)",
    );
    ptr::null_mut()
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeInstance(instance: fmi3Instance) {
    unsafe { instance::free(instance, "fmi3FreeInstance") }
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    instance: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    _stopTimeDefined: fmi3Boolean,
    _stopTime: fmi3Float64,
) -> fmi3Status {
    st(unsafe {
        guard(
            instance,
            "fmi3EnterInitializationMode",
            Call::EnterInitializationMode,
            |i| {
                i.set_start_time("fmi3EnterInitializationMode", startTime)?;
                Ok(Status::Ok)
            },
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status {
    st(unsafe {
        instance::transition(
            instance,
            "fmi3ExitInitializationMode",
            Call::ExitInitializationMode,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status {
    st(unsafe { instance::transition(instance, "fmi3EnterStepMode", Call::EnterStepMode) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status {
    st(unsafe { instance::transition(instance, "fmi3Terminate", Call::Terminate) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3Reset(instance: fmi3Instance) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3Reset", Call::Reset, |i| {
            i.reset();
            Ok(Status::Ok)
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DoStep(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3DoStep", Call::DoStep, |i| {
            let r = i.step(currentCommunicationPoint, communicationStepSize);
            for p in [eventHandlingNeeded, terminateSimulation, earlyReturn] {
                if !p.is_null() {
                    *p = false;
                }
            }
            if !lastSuccessfulTime.is_null() {
                *lastSuccessfulTime = i.time;
            }
            r.map(|_| Status::Ok)
        })
    })
}

macro_rules! access {
    ($get:ident, $set:ident, $cty:ty, $raw:ty, $native:ty, $fmi3:literal, $to_c:expr, $from_c:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *mut $cty,
            nValues: usize,
        ) -> fmi3Status {
            st(unsafe {
                guard(instance, stringify!($get), Call::GetValues, |i| {
                    let vrs = slice(
                        valueReferences,
                        nValueReferences,
                        stringify!($get),
                        "valueReferences",
                    )?;
                    let out = slice_mut(values, nValues, stringify!($get), "values")?;
                    let mut buf: Vec<$native> = vec![Default::default(); nValues];
                    i.fmi3_read(vrs, &mut buf, $fmi3)?;
                    for (o, b) in out.iter_mut().zip(buf) {
                        *o = $to_c(b);
                    }
                    Ok(Status::Ok)
                })
            })
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            values: *const $cty,
            nValues: usize,
        ) -> fmi3Status {
            st(unsafe {
                guard(instance, stringify!($set), Call::SetValues, |i| {
                    let vrs = slice(
                        valueReferences,
                        nValueReferences,
                        stringify!($set),
                        "valueReferences",
                    )?;
                    let vals = slice(values as *const $raw, nValues, stringify!($set), "values")?;
                    let buf = vals
                        .iter()
                        .map(|v| $from_c(v))
                        .collect::<Result<Vec<$native>, FmuError>>()?;
                    i.fmi3_write(vrs, &buf, $fmi3)?;
                    Ok(Status::Ok)
                })
            })
        }
    };
}

access!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    fmi3Float64,
    f64,
    f64,
    "Float64",
    |v: f64| v,
    |v: &f64| Ok(*v)
);
access!(
    fmi3GetInt64,
    fmi3SetInt64,
    fmi3Int64,
    i64,
    i64,
    "Int64",
    |v: i64| v,
    |v: &i64| Ok(*v)
);
access!(
    fmi3GetUInt64,
    fmi3SetUInt64,
    fmi3UInt64,
    u64,
    i64,
    "UInt64",
    |v: i64| v as u64,
    |v: &u64| i64::try_from(*v).map_err(|_| FmuError::BadArgument {
        function: "fmi3SetUInt64",
        message: format!("{v} is out of range"),
    })
);
// fmi3Boolean is C's bool: read it as a byte so that a non-canonical value is not UB.
access!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    fmi3Boolean,
    u8,
    bool,
    "Boolean",
    |v: bool| v,
    |v: &u8| Ok(*v != 0)
);

/// Typed get/set of types this FMU has no variables of: an error naming the type (or OK for
/// an empty call).
macro_rules! no_type {
    ($get:ident, $set:ident, $cty:ty) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $get(
            instance: fmi3Instance,
            _valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *mut $cty,
            _nValues: usize,
        ) -> fmi3Status {
            st(unsafe {
                guard(instance, stringify!($get), Call::GetValues, |_| {
                    none_of(nValueReferences, stringify!($get))
                })
            })
        }

        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $set(
            instance: fmi3Instance,
            _valueReferences: *const fmi3ValueReference,
            nValueReferences: usize,
            _values: *const $cty,
            _nValues: usize,
        ) -> fmi3Status {
            st(unsafe {
                guard(instance, stringify!($set), Call::SetValues, |_| {
                    none_of(nValueReferences, stringify!($set))
                })
            })
        }
    };
}

fn none_of(n: usize, function: &'static str) -> Result<Status, FmuError> {
    if n == 0 {
        Ok(Status::Ok)
    } else {
        Err(FmuError::BadArgument {
            function,
            message: "this FMU has no variables of this type (it uses Float64, Int64, UInt64 \
                      and Boolean)"
                .into(),
        })
    }
}

no_type!(fmi3GetFloat32, fmi3SetFloat32, fmi3Float32);
no_type!(fmi3GetInt8, fmi3SetInt8, fmi3Int8);
no_type!(fmi3GetUInt8, fmi3SetUInt8, fmi3UInt8);
no_type!(fmi3GetInt16, fmi3SetInt16, fmi3Int16);
no_type!(fmi3GetUInt16, fmi3SetUInt16, fmi3UInt16);
no_type!(fmi3GetInt32, fmi3SetInt32, fmi3Int32);
no_type!(fmi3GetUInt32, fmi3SetUInt32, fmi3UInt32);
no_type!(fmi3GetString, fmi3SetString, fmi3String);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetBinary(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *mut usize,
    _values: *mut fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3GetBinary", Call::GetValues, |_| {
            none_of(nValueReferences, "fmi3GetBinary")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetBinary(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _valueSizes: *const usize,
    _values: *const fmi3Binary,
    _nValues: usize,
) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3SetBinary", Call::SetValues, |_| {
            none_of(nValueReferences, "fmi3SetBinary")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetClock(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *mut fmi3Clock,
) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3GetClock", Call::Anywhere, |_| {
            none_of(nValueReferences, "fmi3GetClock")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetClock(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    _values: *const fmi3Clock,
) -> fmi3Status {
    st(unsafe {
        guard(instance, "fmi3SetClock", Call::Anywhere, |_| {
            none_of(nValueReferences, "fmi3SetClock")
        })
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3GetFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    st(unsafe { instance::get_fmu_state(instance, "fmi3GetFMUState", FMU_STATE, FMUState) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SetFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    st(unsafe { instance::set_fmu_state(instance, "fmi3SetFMUState", FMU_STATE, FMUState) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3FreeFMUState(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    st(unsafe { instance::free_fmu_state(instance, "fmi3FreeFMUState", FMUState) })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    st(unsafe {
        instance::serialized_fmu_state_size(
            instance,
            "fmi3SerializedFMUStateSize",
            FMU_STATE,
            FMUState,
            size,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    st(unsafe {
        instance::serialize_fmu_state(
            instance,
            "fmi3SerializeFMUState",
            FMU_STATE,
            FMUState,
            serializedState,
            size,
        )
    })
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    st(unsafe {
        instance::deserialize_fmu_state(
            instance,
            "fmi3DeserializeFMUState",
            FMU_STATE,
            serializedState,
            size,
            FMUState,
        )
    })
}

/// Entry points of the standard this FMU does not support: an error status and a message.
macro_rules! unsupported {
    ($name:ident ( $($arg:ident : $ty:ty),* ) $why:literal) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            $(let _ = $arg;)*
            st(unsafe {
                guard(instance, stringify!($name), Call::Anywhere, |_| {
                    Err(FmuError::Unsupported(concat!(stringify!($name), " (", $why, ")")))
                })
            })
        }
    };
}

unsupported!(fmi3GetNumberOfVariableDependencies(_vr: fmi3ValueReference, _n: *mut usize) "the model structure lists no dependencies: every output may depend on every input");
unsupported!(fmi3GetVariableDependencies(_d: fmi3ValueReference, _e: *mut usize, _i: *mut fmi3ValueReference, _ei: *mut usize, _k: *mut fmi3DependencyKind, _n: usize) "the model structure lists no dependencies");
unsupported!(fmi3GetDirectionalDerivative(_u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference, _nk: usize, _s: *const fmi3Float64, _ns: usize, _o: *mut fmi3Float64, _no: usize) "providesDirectionalDerivative=\"false\"");
unsupported!(fmi3GetAdjointDerivative(_u: *const fmi3ValueReference, _nu: usize, _k: *const fmi3ValueReference, _nk: usize, _s: *const fmi3Float64, _ns: usize, _o: *mut fmi3Float64, _no: usize) "providesAdjointDerivatives=\"false\"");
unsupported!(fmi3EnterConfigurationMode() "the robot count is fixed when the FMU is packaged");
unsupported!(fmi3ExitConfigurationMode() "no configuration mode");
unsupported!(fmi3EnterEventMode() "hasEventMode=\"false\"");
unsupported!(fmi3GetIntervalDecimal(_v: *const fmi3ValueReference, _n: usize, _i: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier) "no clocks");
unsupported!(fmi3GetIntervalFraction(_v: *const fmi3ValueReference, _n: usize, _c: *mut fmi3UInt64, _r: *mut fmi3UInt64, _q: *mut fmi3IntervalQualifier) "no clocks");
unsupported!(fmi3GetShiftDecimal(_v: *const fmi3ValueReference, _n: usize, _s: *mut fmi3Float64) "no clocks");
unsupported!(fmi3GetShiftFraction(_v: *const fmi3ValueReference, _n: usize, _c: *mut fmi3UInt64, _r: *mut fmi3UInt64) "no clocks");
unsupported!(fmi3SetIntervalDecimal(_v: *const fmi3ValueReference, _n: usize, _i: *const fmi3Float64) "no clocks");
unsupported!(fmi3SetIntervalFraction(_v: *const fmi3ValueReference, _n: usize, _c: *const fmi3UInt64, _r: *const fmi3UInt64) "no clocks");
unsupported!(fmi3SetShiftDecimal(_v: *const fmi3ValueReference, _n: usize, _s: *const fmi3Float64) "no clocks");
unsupported!(fmi3SetShiftFraction(_v: *const fmi3ValueReference, _n: usize, _c: *const fmi3UInt64, _r: *const fmi3UInt64) "no clocks");
unsupported!(fmi3EvaluateDiscreteStates() "no event mode");
unsupported!(fmi3UpdateDiscreteStates(_a: *mut fmi3Boolean, _b: *mut fmi3Boolean, _c: *mut fmi3Boolean, _d: *mut fmi3Boolean, _e: *mut fmi3Boolean, _t: *mut fmi3Float64) "no event mode");
unsupported!(fmi3EnterContinuousTimeMode() "co-simulation only");
unsupported!(fmi3CompletedIntegratorStep(_n: fmi3Boolean, _e: *mut fmi3Boolean, _t: *mut fmi3Boolean) "co-simulation only");
unsupported!(fmi3SetTime(_t: fmi3Float64) "co-simulation only");
unsupported!(fmi3SetContinuousStates(_x: *const fmi3Float64, _n: usize) "co-simulation only");
unsupported!(fmi3GetContinuousStateDerivatives(_x: *mut fmi3Float64, _n: usize) "co-simulation only");
unsupported!(fmi3GetEventIndicators(_x: *mut fmi3Float64, _n: usize) "co-simulation only");
unsupported!(fmi3GetContinuousStates(_x: *mut fmi3Float64, _n: usize) "co-simulation only");
unsupported!(fmi3GetNominalsOfContinuousStates(_x: *mut fmi3Float64, _n: usize) "co-simulation only");
unsupported!(fmi3GetNumberOfEventIndicators(_n: *mut usize) "co-simulation only");
unsupported!(fmi3GetNumberOfContinuousStates(_n: *mut usize) "co-simulation only");
unsupported!(fmi3GetOutputDerivatives(_v: *const fmi3ValueReference, _n: usize, _o: *const fmi3Int32, _x: *mut fmi3Float64, _nx: usize) "maxOutputDerivativeOrder=0");
unsupported!(fmi3ActivateModelPartition(_c: fmi3ValueReference, _t: fmi3Float64) "scheduled execution is not supported");

// Every signature checked against the standard's header at compile time.
const _: () = {
    let _: fmi3GetVersionTYPE = Some(fmi3GetVersion);
    let _: fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);
    let _: fmi3InstantiateModelExchangeTYPE = Some(fmi3InstantiateModelExchange);
    let _: fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);
    let _: fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);
    let _: fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);
    let _: fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);
    let _: fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);
    let _: fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);
    let _: fmi3TerminateTYPE = Some(fmi3Terminate);
    let _: fmi3ResetTYPE = Some(fmi3Reset);
    let _: fmi3GetFloat32TYPE = Some(fmi3GetFloat32);
    let _: fmi3GetFloat64TYPE = Some(fmi3GetFloat64);
    let _: fmi3GetInt8TYPE = Some(fmi3GetInt8);
    let _: fmi3GetUInt8TYPE = Some(fmi3GetUInt8);
    let _: fmi3GetInt16TYPE = Some(fmi3GetInt16);
    let _: fmi3GetUInt16TYPE = Some(fmi3GetUInt16);
    let _: fmi3GetInt32TYPE = Some(fmi3GetInt32);
    let _: fmi3GetUInt32TYPE = Some(fmi3GetUInt32);
    let _: fmi3GetInt64TYPE = Some(fmi3GetInt64);
    let _: fmi3GetUInt64TYPE = Some(fmi3GetUInt64);
    let _: fmi3GetBooleanTYPE = Some(fmi3GetBoolean);
    let _: fmi3GetStringTYPE = Some(fmi3GetString);
    let _: fmi3GetBinaryTYPE = Some(fmi3GetBinary);
    let _: fmi3GetClockTYPE = Some(fmi3GetClock);
    let _: fmi3SetFloat32TYPE = Some(fmi3SetFloat32);
    let _: fmi3SetFloat64TYPE = Some(fmi3SetFloat64);
    let _: fmi3SetInt8TYPE = Some(fmi3SetInt8);
    let _: fmi3SetUInt8TYPE = Some(fmi3SetUInt8);
    let _: fmi3SetInt16TYPE = Some(fmi3SetInt16);
    let _: fmi3SetUInt16TYPE = Some(fmi3SetUInt16);
    let _: fmi3SetInt32TYPE = Some(fmi3SetInt32);
    let _: fmi3SetUInt32TYPE = Some(fmi3SetUInt32);
    let _: fmi3SetInt64TYPE = Some(fmi3SetInt64);
    let _: fmi3SetUInt64TYPE = Some(fmi3SetUInt64);
    let _: fmi3SetBooleanTYPE = Some(fmi3SetBoolean);
    let _: fmi3SetStringTYPE = Some(fmi3SetString);
    let _: fmi3SetBinaryTYPE = Some(fmi3SetBinary);
    let _: fmi3SetClockTYPE = Some(fmi3SetClock);
    let _: fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);
    let _: fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);
    let _: fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);
    let _: fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);
    let _: fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);
    let _: fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);
    let _: fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);
    let _: fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);
    let _: fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);
    let _: fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);
    let _: fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);
    let _: fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);
    let _: fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);
    let _: fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);
    let _: fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);
    let _: fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);
    let _: fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);
    let _: fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);
    let _: fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);
    let _: fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);
    let _: fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);
    let _: fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);
    let _: fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);
    let _: fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);
    let _: fmi3SetTimeTYPE = Some(fmi3SetTime);
    let _: fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);
    let _: fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);
    let _: fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);
    let _: fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);
    let _: fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);
    let _: fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);
    let _: fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
    let _: fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);
    let _: fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);
    let _: fmi3DoStepTYPE = Some(fmi3DoStep);
    let _: fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
};
