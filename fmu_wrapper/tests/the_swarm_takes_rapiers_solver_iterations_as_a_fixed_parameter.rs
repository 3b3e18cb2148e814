//! The swarm FMU's `solver_iterations` (rapier's contact solver iterations per physics step):
//! 4 unless set, last in the variable table so that no other value reference moved, refused
//! outside 1..64 naming the limit (the old value kept, the instance stepping on), reaching the
//! physics of a crowd when set, and carried by a snapshot into another instance.

use isoswarm_core::component::{Causality, Component, Variability};
use isoswarm_fmu::config::{FmuConfig, ModelKind};
use isoswarm_fmu::model;

fn swarm(n: usize) -> Box<dyn Component> {
    let config = FmuConfig::new(ModelKind::Swarm, n);
    model::instantiate(&config, model::fit_library(&config, None).unwrap()).unwrap()
}

fn iterations(c: &dyn Component) -> i64 {
    let vr = c.variable("solver_iterations").unwrap().value_reference;
    let mut v = [0i64];
    c.get_integer(vr, 0, &mut v).unwrap();
    v[0]
}

/// The robots' x after `steps` communication steps of 0.1 s, as bits.
fn xs(c: &mut dyn Component, steps: usize) -> Vec<u64> {
    let x = c.variable("x").unwrap();
    let (vr, n) = (x.value_reference, x.len());
    for k in 0..steps {
        c.do_step(k as f64 * 0.1, 0.1).unwrap();
    }
    let mut v = vec![0.0; n];
    c.get_real(vr, 0, &mut v).unwrap();
    v.iter().map(|f| f.to_bits()).collect()
}

#[test]
fn the_swarm_takes_rapiers_solver_iterations_as_a_fixed_parameter() {
    let mut c = swarm(30);
    let last = c
        .table()
        .variables()
        .iter()
        .map(|v| v.value_reference)
        .max()
        .unwrap();
    let v = c.variable("solver_iterations").unwrap().clone();
    assert_eq!(
        (v.causality, v.variability, v.start),
        (Causality::Parameter, Variability::Fixed, 4.0)
    );
    assert_eq!(v.value_reference, last, "solver_iterations is not last");
    let vr = v.value_reference;
    for bad in [0, 65, -3] {
        let e = c.set_integer(vr, 0, &[bad]).unwrap_err().to_string();
        assert!(
            e.contains("'solver_iterations'")
                && e.contains(&format!(
                    "must be 1 to 64 solver iterations per physics step, got {bad}"
                )),
            "{e}"
        );
        assert_eq!(iterations(&*c), 4);
    }
    let four = xs(&mut *c, 80);

    let mut one = swarm(30);
    one.set_integer(vr, 0, &[1]).unwrap();
    assert_eq!(iterations(&*one), 1);
    let snap = one.snapshot();
    let from_one = xs(&mut *one, 80);
    assert_ne!(
        four, from_one,
        "one solver iteration stepped a crowd like four"
    );

    // A snapshot of the one-iteration swarm brings its setting into a default instance.
    let mut other = swarm(30);
    other.restore(&snap).unwrap();
    assert_eq!(iterations(&*other), 1);
    assert_eq!(xs(&mut *other, 80), from_one);
}
