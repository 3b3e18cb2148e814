//! `PhysicsWorld::timings` accounts for every step: its parts are nested inside the step's own
//! span (so they never add up to more), rapier's step and the wheel model's passes are seen in
//! a world of one region, a split world's regions cost shows up once it is split, on one thread
//! or two, and a restored world starts its account afresh. Structure only: no figure is
//! compared with a speed.

mod common;

use isoswarm_world::{Arena, PhysicsTimings, PhysicsWorld, WorldConfig};

fn crowd(n: usize, split: bool) -> PhysicsWorld {
    let config = WorldConfig {
        arena: Arena::square(common::crowd_half(n)),
        ..WorldConfig::default()
    };
    let mut w = PhysicsWorld::new(config).unwrap();
    if split {
        w.set_split_min_robots(2);
        w.set_parallel_min_slots(0);
    }
    common::add_crowd(&mut w, n, 3);
    w
}

fn parts(t: &PhysicsTimings) -> f64 {
    t.rapier_s + t.robots_s + t.writes_s + t.regions_s
}

fn check(w: &mut PhysicsWorld, steps: u64, split: bool) {
    for _ in 0..steps {
        w.step().unwrap();
    }
    let t = *w.timings();
    assert_eq!(t.steps, steps);
    for (name, v) in [
        ("rapier", t.rapier_s),
        ("robots", t.robots_s),
        ("writes", t.writes_s),
        ("regions", t.regions_s),
    ] {
        assert!(v >= 0.0 && v.is_finite(), "{name} {v}");
    }
    assert!(t.rapier_s > 0.0 && t.robots_s > 0.0, "{t:?}");
    assert!(
        parts(&t) <= t.total_s,
        "parts {} over the total {}",
        parts(&t),
        t.total_s
    );
    assert!((t.ours_s() - (t.total_s - t.rapier_s)).abs() < 1e-15);
    assert_eq!(w.cut().is_some(), split);
    if split {
        assert!(t.regions_s > 0.0, "{t:?}");
    } else {
        assert_eq!(
            t.regions_s, 0.0,
            "a world of one region has no regions cost: {t:?}"
        );
    }
}

#[test]
fn one_region() {
    let mut w = crowd(60, false);
    check(&mut w, 20, false);
}

#[test]
fn two_regions_on_one_thread_and_on_two() {
    for threads in [1, 2] {
        common::on_threads(threads, || {
            let mut w = crowd(60, true);
            check(&mut w, 20, true);
        });
    }
}

#[test]
fn a_restored_world_starts_a_new_account() {
    let mut w = crowd(30, false);
    for _ in 0..5 {
        w.step().unwrap();
    }
    let snap = w.snapshot();
    w.restore(&snap).unwrap();
    assert_eq!(*w.timings(), PhysicsTimings::default());
    w.step().unwrap();
    assert_eq!(w.timings().steps, 1);
}
