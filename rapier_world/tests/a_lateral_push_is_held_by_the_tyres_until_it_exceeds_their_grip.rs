//! A sideways push the tyres can hold leaves the robot in place; a harder one makes it slide,
//! with the acceleration Coulomb friction predicts.
mod common;

use isoswarm_world::{PhysicsWorld, RobotPose};

/// Pushes sideways (world −x for a robot facing +y) with `force` for `steps` steps.
fn push(world: &mut PhysicsWorld, force: f64, steps: usize) -> f64 {
    let id = world.robot_ids().next().unwrap();
    let x0 = world.true_pose(id).unwrap().x;
    for _ in 0..steps {
        world.apply_force(id, -force, 0.0).unwrap();
        world.step().unwrap();
    }
    world.true_pose(id).unwrap().x - x0
}

#[test]
fn a_push_below_the_holding_force_does_not_move_the_robot() {
    let mut world = common::world_in(10.0);
    world
        .add_robot(RobotPose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2))
        .unwrap();
    let hold = world.config().robot.lateral_holding_force();
    let moved = push(&mut world, 0.95 * hold, 120);
    eprintln!("held: moved {moved:.3e} m");
    assert!(
        moved.abs() < 1e-4,
        "moved {moved} m under a push of 0.95 of the holding force"
    );
}

#[test]
fn a_push_above_mu_m_g_makes_the_robot_slide() {
    let mut world = common::world_in(10.0);
    world
        .add_robot(RobotPose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2))
        .unwrap();
    let r = world.config().robot.clone();
    let mu_m_g = r.tyre_friction * r.mass() * r.gravity;
    let force = 1.2 * mu_m_g;
    let t = 1.0;
    let steps = (t / world.dt()).round() as usize;
    let moved = -push(&mut world, force, steps);
    // Sliding friction at both wheels opposes the push; the caster carries the rest of the
    // weight without friction.
    let a = (force - r.lateral_holding_force()) / r.mass();
    let expected = 0.5 * a * t * t;
    eprintln!("slid {moved:.5} m, predicted {expected:.5} m");
    assert!(moved > 0.05, "slid only {moved} m");
    assert!(
        (moved - expected).abs() < 0.05 * expected,
        "slid {moved} m, Coulomb friction predicts {expected} m"
    );
}

#[test]
fn a_push_between_the_holding_force_and_mu_m_g_slides_because_the_caster_has_no_grip() {
    let mut world = common::world_in(10.0);
    world
        .add_robot(RobotPose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2))
        .unwrap();
    let hold = world.config().robot.lateral_holding_force();
    let moved = -push(&mut world, 1.05 * hold, 60);
    assert!(moved > 1e-3, "moved {moved} m");
}
