//! A safe co-simulation instance (libcosim: "slave"): one `fmi2Component`, freed on drop.

use super::logger::{callbacks, LogSink};
use super::Fmu;
use crate::error::{Error, FmuError, Result};
use fmi2_export::ffi::*;
use std::ffi::CString;
use std::sync::atomic::Ordering;
use std::sync::Arc;

/// One instance of an [`Fmu`]. Holds the Fmu alive; `fmi2FreeInstance` on drop.
pub struct Instance {
    fmu: Arc<Fmu>,
    c: fmi2Component,
    f: Fmi2Functions,
    name: String,
    /// The one saved state (`fmi2GetFMUstate` reuses it); null when none is saved.
    state: fmi2FMUstate,
    // Both must outlive `c`: the FMU keeps pointers to them.
    _callbacks: Box<fmi2CallbackFunctions>,
    sink: Box<LogSink>,
}

impl Instance {
    /// `fmi2Instantiate` as Co-Simulation, with the resource location of `fmu`.
    /// An FMU with `canBeInstantiatedOnlyOncePerProcess` allows one live instance per loaded
    /// copy: a second one is refused (load the archive again for another copy).
    pub fn new(fmu: &Arc<Fmu>, name: &str, verbose: bool) -> Result<Instance> {
        let live = fmu.live.fetch_add(1, Ordering::SeqCst);
        if live > 0 && fmu.once_per_process() {
            fmu.live.fetch_sub(1, Ordering::SeqCst);
            return Err(Error::config(format!(
                "instance {name}: {} can be instantiated only once per process \
                 (canBeInstantiatedOnlyOncePerProcess) and already has a live instance; \
                 load its archive again for another copy (Fmu::load never shares such an FMU)",
                fmu.model_description.model_name
            )));
        }
        let inst = Self::instantiate(fmu, name, verbose);
        if inst.is_err() {
            fmu.live.fetch_sub(1, Ordering::SeqCst);
        }
        inst
    }

    fn instantiate(fmu: &Arc<Fmu>, name: &str, verbose: bool) -> Result<Instance> {
        let f = fmu.binary.functions;
        let sink = Box::new(LogSink {
            verbose,
            ..Default::default()
        });
        let cbs = Box::new(callbacks(&*sink));
        let cname = CString::new(name).map_err(|_| Error::config("instance name contains NUL"))?;
        let guid = CString::new(fmu.model_description.guid.as_str())
            .map_err(|_| Error::config("GUID contains NUL"))?;
        let res = CString::new(fmu.resource_uri.as_str())
            .map_err(|_| Error::config("resource URI contains NUL"))?;
        // SAFETY: all pointers are valid NUL-terminated strings / a callback table that
        // lives as long as the instance.
        let c = unsafe {
            (f.instantiate)(
                cname.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                res.as_ptr(),
                &*cbs,
                fmi2False,
                fmi2_bool(verbose),
            )
        };
        if c.is_null() {
            return Err(Error::Instantiate {
                instance: name.into(),
                last_message: sink.last_error.lock().ok().and_then(|l| l.clone()),
            });
        }
        Ok(Instance {
            fmu: fmu.clone(),
            c,
            f,
            name: name.into(),
            state: std::ptr::null_mut(),
            _callbacks: cbs,
            sink,
        })
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// The raw component and function table, for benchmarks of the bare FMI calls.
    pub fn raw(&self) -> (fmi2Component, &Fmi2Functions) {
        (self.c, &self.f)
    }

    fn check(&self, function: &'static str, status: fmi2Status) -> Result<(), FmuError> {
        self.check_at(function, status, None)
    }

    fn check_at(
        &self,
        function: &'static str,
        status: fmi2Status,
        time: Option<f64>,
    ) -> Result<(), FmuError> {
        if status == fmi2OK || status == fmi2Warning {
            return Ok(());
        }
        Err(FmuError {
            instance: self.name.clone(),
            function,
            status,
            last_message: self.last_message(),
            time,
        })
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The FMU's last logged Warning-or-worse message, if any.
    pub fn last_message(&self) -> Option<String> {
        self.sink.last_error.lock().ok().and_then(|l| l.clone())
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), FmuError> {
        // SAFETY: c is a live component of this binary.
        let s = unsafe {
            (self.f.setup_experiment)(
                self.c,
                fmi2_bool(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                fmi2_bool(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmuError> {
        // SAFETY: live component.
        let s = unsafe { (self.f.enter_initialization_mode)(self.c) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmuError> {
        // SAFETY: live component.
        let s = unsafe { (self.f.exit_initialization_mode)(self.c) };
        self.check("fmi2ExitInitializationMode", s)
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = true)`.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), FmuError> {
        // SAFETY: live component.
        let s = unsafe { (self.f.do_step)(self.c, t, h, fmi2True) };
        self.check_at("fmi2DoStep", s, Some(t))
    }

    /// `fmi2GetFMUstate` into the instance's one state slot: the first call lets the FMU
    /// allocate it, later calls pass it back to be overwritten (FMI 2.0 §2.1.8).
    pub fn save_state(&mut self) -> Result<(), FmuError> {
        // SAFETY: live component; `state` is null or a state this component returned.
        let s = unsafe { (self.f.get_fmu_state)(self.c, &mut self.state) };
        self.check("fmi2GetFMUstate", s)?;
        if self.state.is_null() {
            return Err(FmuError {
                instance: self.name.clone(),
                function: "fmi2GetFMUstate",
                status: fmi2Error,
                last_message: Some("fmi2GetFMUstate returned OK but no state".into()),
                time: None,
            });
        }
        Ok(())
    }

    /// `fmi2SetFMUstate` with the state [`Instance::save_state`] saved last.
    pub fn restore_state(&mut self) -> Result<(), FmuError> {
        if self.state.is_null() {
            return Err(FmuError {
                instance: self.name.clone(),
                function: "fmi2SetFMUstate",
                status: fmi2Error,
                last_message: Some("no state saved".into()),
                time: None,
            });
        }
        // SAFETY: live component, a state it returned.
        let s = unsafe { (self.f.set_fmu_state)(self.c, self.state) };
        self.check("fmi2SetFMUstate", s)
    }

    /// `fmi2FreeFMUstate` of the saved state, if any.
    pub fn free_state(&mut self) -> Result<(), FmuError> {
        if self.state.is_null() {
            return Ok(());
        }
        // SAFETY: live component, a state it returned; nulled by the FMU (and here).
        let s = unsafe { (self.f.free_fmu_state)(self.c, &mut self.state) };
        self.state = std::ptr::null_mut();
        self.check("fmi2FreeFMUstate", s)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), FmuError> {
        // SAFETY: live component.
        let s = unsafe { (self.f.terminate)(self.c) };
        self.check("fmi2Terminate", s)
    }

    /// `fmi2SetReal`; `vrs` and `values` have the same length.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both slices have vrs.len() elements.
        let s = unsafe { (self.f.set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// `fmi2GetReal` into `out` (same length as `vrs`).
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: both slices have vrs.len() elements.
        let s = unsafe { (self.f.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both slices have vrs.len() elements.
        let s = unsafe { (self.f.set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: both slices have vrs.len() elements.
        let s = unsafe { (self.f.get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetInteger", s)
    }

    /// `fmi2SetBoolean` (values as fmi2Boolean 0/1).
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both slices have vrs.len() elements.
        let s = unsafe { (self.f.set_boolean)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetBoolean", s)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), FmuError> {
        assert_eq!(vrs.len(), out.len());
        // SAFETY: both slices have vrs.len() elements.
        let s = unsafe { (self.f.get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetBoolean", s)
    }

    /// `fmi2SetString` for one variable.
    pub fn set_string(&mut self, vr: u32, value: &str) -> Result<(), FmuError> {
        let v = CString::new(value).unwrap_or_default();
        let p = v.as_ptr();
        // SAFETY: one vr, one valid string pointer.
        let s = unsafe { (self.f.set_string)(self.c, &vr, 1, &p) };
        self.check("fmi2SetString", s)
    }

    /// `fmi2GetString` for one variable, copied out (the FMU's pointer is valid only until
    /// its next call); a null pointer reads as the empty string, invalid UTF-8 lossily.
    pub fn get_string(&mut self, vr: u32) -> Result<String, FmuError> {
        let mut p: fmi2String = std::ptr::null();
        // SAFETY: one vr, one output pointer.
        let s = unsafe { (self.f.get_string)(self.c, &vr, 1, &mut p) };
        self.check("fmi2GetString", s)?;
        if p.is_null() {
            return Ok(String::new());
        }
        // SAFETY: on success the FMU returned a NUL-terminated string, valid until its next call.
        Ok(unsafe { std::ffi::CStr::from_ptr(p) }
            .to_string_lossy()
            .into_owned())
    }
}

fn fmi2_bool(b: bool) -> fmi2Boolean {
    if b {
        fmi2True
    } else {
        fmi2False
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        if !self.state.is_null() {
            // SAFETY: live component, a state it returned, freed once before the instance.
            unsafe { (self.f.free_fmu_state)(self.c, &mut self.state) };
        }
        // SAFETY: c is live and freed exactly once.
        unsafe { (self.f.free_instance)(self.c) };
        self.fmu.live.fetch_sub(1, Ordering::SeqCst);
    }
}
