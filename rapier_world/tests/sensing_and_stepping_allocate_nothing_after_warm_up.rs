//! The hot path allocates nothing once warmed up: `sense` nothing at all, and `step` only what
//! rapier's pipeline allocates inside its own step (a few dozen per step, not one per robot),
//! serial or parallel.
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{PhysicsWorld, RobotPose, SensingParams, WorldConfig};

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn count<T>(f: impl FnOnce() -> T) -> (T, usize) {
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let r = f();
    (r, ALLOCATIONS.load(Ordering::Relaxed) - before)
}

#[test]
fn sensing_and_stepping_allocate_nothing_after_warm_up() {
    let config = WorldConfig {
        sensing: SensingParams {
            range: 2.0,
            max_neighbours: 8,
            noise_std: 0.01,
            dropout: 0.1,
        },
        ..WorldConfig::default()
    };
    let mut world = PhysicsWorld::new(config.clone()).unwrap();
    // 400 robots: enough for the BVH traversal stacks to run deep.
    for i in 0..400 {
        let id = world
            .add_robot(RobotPose::new(
                -9.5 + (i % 20) as f64,
                -9.5 + (i / 20) as f64,
                i as f64,
            ))
            .unwrap();
        world
            .set_wheel_speeds(
                id,
                WheelSpeeds {
                    left: 0.3,
                    right: 0.2 + 0.0005 * i as f64,
                },
            )
            .unwrap();
    }
    let mut frame = SensorFrame::new(world.slot_count(), 8);
    for _ in 0..120 {
        world.step().unwrap();
        world.sense(&mut frame);
    }
    let handles: Vec<_> = world
        .robot_ids()
        .map(|id| world.body_handle(id).unwrap())
        .collect();
    let mut sense_allocs = 0;
    let mut step_allocs = 0;
    let mut rapier_allocs = 0;
    for _ in 0..60 {
        sense_allocs += count(|| world.sense(&mut frame)).1;
        step_allocs += count(|| world.step().unwrap()).1;
        // rapier alone, with every body touched through `get_mut` as the wheel model must do
        // to set velocities: rapier's change tracking hands its modified-bodies list to the
        // step with `mem::take`, so that list is regrown (about log2 N allocations) each step.
        rapier_allocs += count(|| {
            let r = &mut world.regions_mut()[0];
            for &h in &handles {
                let _ = r.bodies.get_mut(h);
            }
            r.step()
        })
        .1;
    }
    eprintln!(
        "allocations over 60 steps: sense {sense_allocs}, world step {step_allocs}, \
         rapier step alone with bodies touched {rapier_allocs}"
    );
    assert_eq!(sense_allocs, 0);
    // rapier allocates inside its step (its modified-body list, handed over with `mem::take`,
    // is regrown every step; bodies the after-contact correction moved get their contact pairs
    // rebuilt). The world's own passes reuse their buffers, so the count per step is a few
    // dozen, not proportional to the 400 robots (one allocation per robot would be 400).
    let per_step = step_allocs as f64 / 60.0;
    assert!(per_step < 100.0, "{per_step} allocations per step");
    assert!(rapier_allocs > 0, "the baseline measured nothing");

    // The same with the step's per-robot work spread over rayon's pool: its chunks write into
    // the world's buffers in place, so the count stays the same order.
    world.set_parallel_min_slots(0);
    for _ in 0..10 {
        world.step().unwrap();
    }
    let mut par_allocs = 0;
    for _ in 0..60 {
        par_allocs += count(|| world.step().unwrap()).1;
    }
    eprintln!("allocations over 60 parallel world steps: {par_allocs}");
    let per_step = par_allocs as f64 / 60.0;
    assert!(per_step < 100.0, "{per_step} allocations per parallel step");

    // Noise-free sensing spread over the pool: each chunk keeps its own scratch buffers.
    let mut world = PhysicsWorld::new(WorldConfig {
        sensing: SensingParams {
            noise_std: 0.0,
            dropout: 0.0,
            ..config.sensing
        },
        ..config
    })
    .unwrap();
    for i in 0..400 {
        world
            .add_robot(RobotPose::new(
                -9.5 + (i % 20) as f64,
                -9.5 + (i / 20) as f64,
                i as f64,
            ))
            .unwrap();
    }
    world.set_parallel_min_slots(0);
    for _ in 0..5 {
        world.sense(&mut frame);
    }
    let mut par_sense_allocs = 0;
    for _ in 0..20 {
        par_sense_allocs += count(|| world.sense(&mut frame)).1;
    }
    assert_eq!(
        par_sense_allocs, 0,
        "noise-free sensing on the pool allocated"
    );
}
