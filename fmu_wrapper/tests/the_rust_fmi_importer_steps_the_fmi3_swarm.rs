//! A second, independent importer: the `fmi` crate loads the FMI 3.0 swarm FMU (controller and
//! ER1 world inside), switches shapes mid-run, steps it, and reads poses and metrics that equal
//! the native component's bit for bit.

mod common;

use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::{CoSimulation, Common, Fmi3Model, GetSet};
use isoswarm_fmu::config::FmuConfig;
use isoswarm_fmu::{FmiVersion, ModelKind, model};

#[test]
fn the_rust_fmi_importer_steps_the_fmi3_swarm() {
    let n = 6;
    let dir = tempfile::tempdir().unwrap();
    let path = common::package(dir.path(), ModelKind::Swarm, FmiVersion::Fmi3, n);
    let import: Fmi3Import = fmi::import::from_path(&path).expect("fmi imports the FMU");
    let mut inst = import
        .instantiate_cs("rust-fmi", false, true, false, false, &[])
        .expect("instantiate");

    let config = FmuConfig::new(ModelKind::Swarm, n);
    let mut native =
        model::instantiate(&config, model::fit_library(&config, None).unwrap()).unwrap();
    let vr = |name: &str| native.variable(name).unwrap().value_reference;
    let (vshape, vx, vy, ve, vf) = (
        vr("shape"),
        vr("x"),
        vr("y"),
        vr("energy"),
        vr("fraction_converged"),
    );

    inst.enter_initialization_mode(None, 0.0, None).unwrap();
    inst.exit_initialization_mode().unwrap();
    let dt = 0.1;
    let mut energies = Vec::new();
    for k in 0..20 {
        let t = k as f64 * dt;
        let shape = if k < 8 { 0 } else { 3 };
        inst.set_int64(&[vshape], &[shape]).unwrap();
        native.set_integer(vshape, 0, &[shape]).unwrap();
        let (mut ev, mut term, mut early, mut last) = (false, false, false, 0.0);
        inst.do_step(t, dt, true, &mut ev, &mut term, &mut early, &mut last)
            .unwrap();
        assert!((last - (t + dt)).abs() < 1e-12);
        native.do_step(t, dt).unwrap();

        let mut got = vec![0.0; 2 * n + 2];
        let mut want = vec![0.0; 2 * n + 2];
        inst.get_float64(&[vx], &mut got[..n]).unwrap();
        inst.get_float64(&[vy], &mut got[n..2 * n]).unwrap();
        inst.get_float64(&[ve, vf], &mut got[2 * n..]).unwrap();
        native.get_real(vx, 0, &mut want[..n]).unwrap();
        native.get_real(vy, 0, &mut want[n..2 * n]).unwrap();
        native.get_real(ve, 0, &mut want[2 * n..2 * n + 1]).unwrap();
        native.get_real(vf, 0, &mut want[2 * n + 1..]).unwrap();
        assert_eq!(got, want, "step {k}");
        energies.push(got[2 * n]);
    }
    // The shape switch at step 8 shows in E (not a run of constants).
    assert!((energies[8] - energies[7]).abs() > (energies[7] - energies[6]).abs());
    // A wrong-length array access and an unknown shape are refused, not a crash.
    let mut short = vec![0.0; n - 1];
    assert!(inst.get_float64(&[vx], &mut short).is_err());
    assert!(inst.set_int64(&[vshape], &[42]).is_err());
    inst.terminate().unwrap();
}
