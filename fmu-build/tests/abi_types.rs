//! The exported functions have exactly the types of the official FMI 2.0 headers, as the
//! `fmi` crate's bindgen bindings state them (a mismatch does not compile).
// Unsafe code allowed: compares the exported functions with the fmi crate's bindings.
#![allow(unsafe_code)]

use fmi::fmi2::binding;
use softfinger_fmu::abi;

macro_rules! same_type {
    ($($function:ident: $type:ident),* $(,)?) => {
        $( let _: binding::$type = Some(abi::$function); )*
    };
}

#[test]
fn exported_functions_match_the_official_headers() {
    same_type!(
        fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
        fmi2GetVersion: fmi2GetVersionTYPE,
        fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
        fmi2FreeInstance: fmi2FreeInstanceTYPE,
        fmi2SetupExperiment: fmi2SetupExperimentTYPE,
        fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
        fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
        fmi2Terminate: fmi2TerminateTYPE,
        fmi2Reset: fmi2ResetTYPE,
        fmi2GetReal: fmi2GetRealTYPE,
        fmi2GetInteger: fmi2GetIntegerTYPE,
        fmi2GetBoolean: fmi2GetBooleanTYPE,
        fmi2GetString: fmi2GetStringTYPE,
        fmi2SetReal: fmi2SetRealTYPE,
        fmi2SetInteger: fmi2SetIntegerTYPE,
        fmi2SetBoolean: fmi2SetBooleanTYPE,
        fmi2SetString: fmi2SetStringTYPE,
        fmi2GetFMUstate: fmi2GetFMUstateTYPE,
        fmi2SetFMUstate: fmi2SetFMUstateTYPE,
        fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
        fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
        fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
        fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
        fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
        fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
        fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
        fmi2DoStep: fmi2DoStepTYPE,
        fmi2CancelStep: fmi2CancelStepTYPE,
        fmi2GetStatus: fmi2GetStatusTYPE,
        fmi2GetRealStatus: fmi2GetRealStatusTYPE,
        fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
        fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
        fmi2GetStringStatus: fmi2GetStringStatusTYPE,
    );
}

#[test]
fn instantiate_and_callbacks_match_the_official_headers() {
    // fmi2Instantiate takes our callbacks struct; it must have the header's layout.
    let _: unsafe extern "C" fn(
        binding::fmi2String,
        binding::fmi2Type,
        binding::fmi2String,
        binding::fmi2String,
        *const softfinger_fmu::ffi::fmi2CallbackFunctions,
        binding::fmi2Boolean,
        binding::fmi2Boolean,
    ) -> binding::fmi2Component = abi::fmi2Instantiate;
    assert_eq!(
        std::mem::size_of::<softfinger_fmu::ffi::fmi2CallbackFunctions>(),
        std::mem::size_of::<binding::fmi2CallbackFunctions>()
    );
    assert_eq!(
        std::mem::align_of::<softfinger_fmu::ffi::fmi2CallbackFunctions>(),
        std::mem::align_of::<binding::fmi2CallbackFunctions>()
    );
    let logger: softfinger_fmu::ffi::fmi2CallbackLogger = None;
    let _: binding::fmi2CallbackLogger = logger;
}
