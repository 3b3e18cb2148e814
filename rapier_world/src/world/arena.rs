//! The static world every region holds: a rapier world with the integration parameters, the
//! arena's walls and the obstacles.

use rapier2d::geometry::ColliderBuilder;
use rapier2d::math::Vector;
use rapier2d::pipeline::PhysicsWorld as RapierWorld;
use rapier2d::prelude::SpringCoefficients;

use crate::config::{Obstacle, WorldConfig, is_convex};

/// A rapier world for one region: the integration parameters, walls and obstacles of the
/// whole world (every region holds all of them; they are static and cheap).
pub(super) fn new_region(config: &WorldConfig) -> RapierWorld {
    let mut rapier = RapierWorld::new();
    // Top-down world: the floor is the plane of the simulation, so gravity only enters
    // through the wheel loads, never as a force in the plane.
    rapier.gravity = Vector::ZERO;
    rapier.integration_parameters.dt = config.dt as f32;
    // Robot-robot contacts as firm as robot-wall ones: to a pusher, a robot held by its tyres
    // is as immovable as a wall, and rapier's softer default for moving pairs lets it sink in.
    rapier.integration_parameters.contact_softness = SpringCoefficients::contact_static_defaults();
    // No continuous collision detection: no footprint point of an ER1 moves more than 2.5 cm
    // in a 60 Hz step, far below half its 0.40 m width, so CCD would never act; rapier's
    // speculative contacts catch the rest, and CCD's per-step fast-body checks are not free.
    rapier.integration_parameters.max_ccd_substeps = 0;
    rapier.integration_parameters.num_solver_iterations = config.solver_iterations;
    add_walls(&mut rapier, config);
    for o in &config.obstacles {
        add_obstacle(&mut rapier, o);
    }
    rapier
}

/// Four thick static walls around the arena, overlapping at the corners so nothing slips out
/// between them.
fn add_walls(rapier: &mut RapierWorld, config: &WorldConfig) {
    let a = config.arena;
    let t = config.wall_thickness;
    let (w, h) = (a.max_x - a.min_x, a.max_y - a.min_y);
    let (cx, cy) = (0.5 * (a.min_x + a.max_x), 0.5 * (a.min_y + a.max_y));
    let walls = [
        (cx, a.min_y - 0.5 * t, 0.5 * w + t, 0.5 * t),
        (cx, a.max_y + 0.5 * t, 0.5 * w + t, 0.5 * t),
        (a.min_x - 0.5 * t, cy, 0.5 * t, 0.5 * h + t),
        (a.max_x + 0.5 * t, cy, 0.5 * t, 0.5 * h + t),
    ];
    for (x, y, hx, hy) in walls {
        let c = ColliderBuilder::cuboid(hx as f32, hy as f32)
            .translation(Vector::new(x as f32, y as f32))
            .friction(config.robot.chassis_friction as f32)
            .user_data(u128::MAX);
        rapier.insert_collider(c, None);
    }
}

fn add_obstacle(rapier: &mut RapierWorld, o: &Obstacle) {
    let builder = match o {
        Obstacle::Circle { x, y, radius } => Some(
            ColliderBuilder::ball(*radius as f32).translation(Vector::new(*x as f32, *y as f32)),
        ),
        Obstacle::Polygon { points } => {
            let pts: Vec<Vector> = points
                .iter()
                .map(|p| Vector::new(p[0] as f32, p[1] as f32))
                .collect();
            if is_convex(points) {
                ColliderBuilder::convex_hull(&pts)
            } else {
                let n = pts.len() as u32;
                let idx: Vec<[u32; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
                Some(ColliderBuilder::convex_decomposition(&pts, &idx))
            }
        }
    };
    if let Some(b) = builder {
        rapier.insert_collider(b.user_data(u128::MAX), None);
    }
}
