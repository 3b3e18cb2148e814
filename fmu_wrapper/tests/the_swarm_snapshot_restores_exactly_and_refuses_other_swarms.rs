//! The swarm model's snapshot, restored into a fresh instance (even one whose seed was changed,
//! so its master is rebuilt), continues bit for bit through a shape switch; bytes that are not
//! a swarm snapshot, or one of another robot count, are refused and change nothing.

use isoswarm_core::component::Component;
use isoswarm_fmu::config::{FmuConfig, ModelKind};
use isoswarm_fmu::model;

fn swarm(n: usize) -> Box<dyn Component> {
    let config = FmuConfig::new(ModelKind::Swarm, n);
    model::instantiate(&config, model::fit_library(&config, None).unwrap()).unwrap()
}

fn run(c: &mut dyn Component, from: usize, to: usize) -> Vec<u64> {
    let shape = c.variable("shape").unwrap().value_reference;
    let x = c.variable("x").unwrap().value_reference;
    let e = c.variable("energy").unwrap().value_reference;
    let n = c.variable("x").unwrap().len();
    let mut out = Vec::new();
    for k in from..to {
        c.set_integer(shape, 0, &[if k < 6 { 0 } else { 2 }])
            .unwrap();
        c.do_step(k as f64 * 0.1, 0.1).unwrap();
        let mut v = vec![0.0; n + 1];
        c.get_real(x, 0, &mut v[..n]).unwrap();
        c.get_real(e, 0, &mut v[n..]).unwrap();
        out.extend(v.iter().map(|f| f.to_bits()));
    }
    out
}

#[test]
fn the_swarm_snapshot_restores_exactly_and_refuses_other_swarms() {
    let mut a = swarm(6);
    run(&mut *a, 0, 4);
    let snap = a.snapshot();
    let reference = run(&mut *a, 4, 10);

    let mut b = swarm(6);
    let seed = b.variable("seed").unwrap().value_reference;
    b.set_integer(seed, 0, &[99]).unwrap(); // another master; the snapshot brings its own seed
    let other_seed = b.snapshot();
    b.restore(&snap).unwrap();
    assert_eq!(run(&mut *b, 4, 10), reference);
    let mut s = [0i64];
    b.get_integer(seed, 0, &mut s).unwrap();
    assert_ne!(s[0], 99);

    let before = b.snapshot();
    let e = b.restore(b"garbage").unwrap_err().to_string();
    assert!(e.contains("not a swarm snapshot"), "{e}");
    let e = b.restore(&swarm(5).snapshot()).unwrap_err().to_string();
    assert!(e.contains("has 5 robots, this swarm 6"), "{e}");
    assert_eq!(b.snapshot(), before, "a refused restore changed the swarm");
    // The seed-99 swarm differs from the default one (the comparison above is not vacuous).
    assert_ne!(other_seed, snap);
}
