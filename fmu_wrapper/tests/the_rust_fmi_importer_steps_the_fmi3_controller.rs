//! A second, independent importer: the `fmi` crate loads the FMI 3.0 controller FMU, sets
//! poses, steps, and reads wheel commands that match the native component.

mod common;

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use isoswarm_fmu::config::FmuConfig;
use isoswarm_fmu::{FmiVersion, ModelKind, model};

#[test]
fn the_rust_fmi_importer_steps_the_fmi3_controller() {
    let n = 4;
    let dir = tempfile::tempdir().unwrap();
    let path = common::package(dir.path(), ModelKind::Controller, FmiVersion::Fmi3, n);
    let import: Fmi3Import = fmi::import::from_path(&path).expect("fmi imports the FMU");
    let mut inst = import
        .instantiate_cs("rust-fmi", false, true, false, false, &[])
        .expect("instantiate");

    let config = FmuConfig::new(ModelKind::Controller, n);
    let mut native =
        model::instantiate(&config, model::fit_library(&config, None).unwrap()).unwrap();
    let vr = |name: &str| native.variable(name).unwrap().value_reference;
    let (vx, vy, vth, vwl, vwr) = (
        vr("x"),
        vr("y"),
        vr("theta"),
        vr("wheel_left"),
        vr("wheel_right"),
    );

    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();
    let dt = 0.1;
    for k in 0..20 {
        let t = k as f64 * dt;
        let xs: Vec<f64> = (0..n).map(|i| 2.0 * (i as f64 + 0.3 * t).cos()).collect();
        let ys: Vec<f64> = (0..n).map(|i| 1.5 * (i as f64 + 0.3 * t).sin()).collect();
        let th: Vec<f64> = (0..n).map(|i| i as f64 * 0.7).collect();
        inst.set_float64(&[vx], &xs).unwrap();
        inst.set_float64(&[vy], &ys).unwrap();
        inst.set_float64(&[vth], &th).unwrap();
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        inst.do_step(t, dt, true, &mut ev, &mut term, &mut early, &mut last)
            .unwrap();
        assert!((last - (t + dt)).abs() < 1e-12);
        let mut wl = vec![0.0; n];
        let mut wr = vec![0.0; n];
        inst.get_float64(&[vwl], &mut wl).unwrap();
        inst.get_float64(&[vwr], &mut wr).unwrap();

        native.set_real(vx, 0, &xs).unwrap();
        native.set_real(vy, 0, &ys).unwrap();
        native.set_real(vth, 0, &th).unwrap();
        native.do_step(t, dt).unwrap();
        let mut nl = vec![0.0; n];
        let mut nr = vec![0.0; n];
        native.get_real(vwl, 0, &mut nl).unwrap();
        native.get_real(vwr, 0, &mut nr).unwrap();
        assert_eq!(wl, nl, "step {k}");
        assert_eq!(wr, nr, "step {k}");
        if k == 19 {
            assert!(wl.iter().any(|w| w.abs() > 1e-3), "{wl:?}");
        }
    }
    // A wrong-length array access is refused, not a crash.
    let mut short = vec![0.0; n - 1];
    assert!(inst.get_float64(&[vwl], &mut short).is_err());
    inst.terminate().unwrap();
}
