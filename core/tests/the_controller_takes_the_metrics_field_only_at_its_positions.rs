//! The field a run's metrics evaluate at the true poses is remembered by the controller, and
//! its next step takes it for robots sensing exactly those positions instead of evaluating the
//! field again. It must change nothing: every output is the bits of a controller that
//! evaluated the field itself, where the positions are the remembered ones, where a robot has
//! moved since, and after the function changed.
mod support;

use isoswarm_core::{
    ControllerParams, LibraryEntry, RobotKind, Similarity, SwarmController,
    implicit::ImplicitFunction,
};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use support::circle;

const K: usize = 8;
/// Several chunks of the parallel step, the last one short.
const N: usize = 700;

fn library() -> Vec<LibraryEntry> {
    [("small", circle(3.0)), ("large", circle(6.0))]
        .into_iter()
        .map(|(name, function)| LibraryEntry {
            name: name.into(),
            function,
        })
        .collect()
}

fn controller() -> SwarmController {
    let params = ControllerParams {
        robot: RobotKind::Unicycle,
        seed: 3,
        ..Default::default()
    };
    let mut c = SwarmController::new(N, K, params, library()).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let f = &mut c.inputs;
    for i in 0..N {
        f.x[i] = rng.random_range(-8.0..8.0);
        f.y[i] = rng.random_range(-8.0..8.0);
        f.theta[i] = rng.random_range(-3.0..3.0);
        f.vx[i] = rng.random_range(-0.3..0.3);
        f.vy[i] = rng.random_range(-0.3..0.3);
        f.omega[i] = rng.random_range(-0.5..0.5);
        // One neighbour ahead and to the left, for the repulsion terms.
        f.neighbour_count[i] = 1;
        f.neighbour_dx[i * K] = 0.6;
        f.neighbour_dy[i * K] = 0.2;
    }
    c
}

/// The metrics' evaluation at the controller's own input positions.
fn remember(c: &mut SwarmController) {
    let (xs, ys) = (c.inputs.x.clone(), c.inputs.y.clone());
    let (mut f, mut gx, mut gy) = (vec![0.0; N], vec![0.0; N], vec![0.0; N]);
    c.eval_field(&xs, &ys, &mut f, &mut gx, &mut gy);
    // What the metrics get is the function's own field.
    let (mut f2, mut gx2, mut gy2) = (vec![0.0; N], vec![0.0; N], vec![0.0; N]);
    c.function()
        .eval_batch(&xs, &ys, &mut f2, &mut gx2, &mut gy2);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        (bits(&f), bits(&gx), bits(&gy)),
        (bits(&f2), bits(&gx2), bits(&gy2))
    );
}

/// Every output, bit for bit (postcard writes each f64's bits).
fn outputs(c: &SwarmController) -> Vec<u8> {
    postcard::to_allocvec(&c.outputs).unwrap()
}

fn same_step(with: &mut SwarmController, without: &mut SwarmController, what: &str) {
    with.step(0.1).unwrap();
    without.step(0.1).unwrap();
    assert!(
        outputs(with) == outputs(without),
        "{what}: the outputs differ"
    );
}

#[test]
fn at_the_remembered_positions_the_step_is_the_one_that_evaluates_the_field() {
    let (mut with, mut without) = (controller(), controller());
    remember(&mut with);
    same_step(&mut with, &mut without, "remembered positions");
    // Still the same function and positions: the memory still holds.
    same_step(&mut with, &mut without, "a second step");
}

#[test]
fn a_robot_moved_since_gets_the_field_at_its_new_position() {
    let (mut with, mut without) = (controller(), controller());
    remember(&mut with);
    // One robot in the second chunk and one in the short last chunk moved by one ulp and by
    // a metre: stale values would give them the field where they were.
    for c in [&mut with, &mut without] {
        c.inputs.x[300] = f64::from_bits(c.inputs.x[300].to_bits() + 1);
        c.inputs.y[690] += 1.0;
    }
    same_step(&mut with, &mut without, "moved robots");
}

#[test]
fn a_new_function_forgets_the_remembered_field() {
    let (mut with, mut without) = (controller(), controller());
    remember(&mut with);
    with.select(1, Similarity::IDENTITY).unwrap();
    without.select(1, Similarity::IDENTITY).unwrap();
    same_step(&mut with, &mut without, "after a switch");

    let (mut with, mut without) = (controller(), controller());
    remember(&mut with);
    let moved = Similarity {
        tx: 0.5,
        ..Similarity::IDENTITY
    };
    with.select(0, moved).unwrap();
    without.select(0, moved).unwrap();
    same_step(&mut with, &mut without, "after a new transform");

    let (mut with, mut without) = (controller(), controller());
    remember(&mut with);
    let custom: ImplicitFunction = circle(4.5);
    with.set_function(custom.clone());
    without.set_function(custom);
    same_step(&mut with, &mut without, "after a custom function");
}
