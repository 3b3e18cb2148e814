//! A world split in two regions (two rapier worlds, ghosts of the bodies near the cut; see
//! `PhysicsWorld::set_split_min_robots`) steps like one: a robot crossing the cut keeps its
//! trajectory, two robots driven head-on across the cut meet and stay apart as they do in one
//! region, a dense crowd interpenetrates no more than in one region, every robot's body and
//! ghost are where the bookkeeping says, a snapshot of a split world continues bit for bit, and
//! the cut moves when one side empties; a robot quarantined before the split stays disabled.
mod common;

use isoswarm_core::WheelSpeeds;
use isoswarm_world::{Arena, PhysicsWorld, RobotId, RobotPose, WorldConfig};

fn speeds(left: f64, right: f64) -> WheelSpeeds {
    WheelSpeeds { left, right }
}

/// Two robots, one each side of x = 0 (the cut of a split world of two).
fn pair(split: bool, b_pose: RobotPose) -> (PhysicsWorld, RobotId, RobotId) {
    let mut w = common::world_in(10.0);
    w.set_split_min_robots(if split { 2 } else { usize::MAX });
    let a = w.add_robot(RobotPose::new(-1.5, 0.0, 0.0)).unwrap();
    let b = w.add_robot(b_pose).unwrap();
    (w, a, b)
}

#[test]
fn a_robot_crossing_the_cut_changes_region_and_keeps_its_trajectory() {
    // b parks far away on the other side; a drives along a gentle arc across the cut.
    let far = RobotPose::new(6.5, -3.0, 0.0);
    let (mut whole, a0, _) = pair(false, far);
    let (mut split, a1, _) = pair(true, far);
    for w in [&mut whole, &mut split] {
        w.set_wheel_speeds(a0, speeds(0.45, 0.46)).unwrap();
    }
    let mut regions = Vec::new();
    let mut worst: f64 = 0.0;
    for _ in 0..900 {
        whole.step().unwrap();
        split.step().unwrap();
        let (p, q) = (whole.true_pose(a0).unwrap(), split.true_pose(a1).unwrap());
        worst = worst.max((p.x - q.x).hypot(p.y - q.y));
        let r = split.region_of(a1).unwrap();
        if regions.last() != Some(&r) {
            regions.push(r);
        }
        // Bodies in the two rapier worlds: the two robots and the ghosts, nothing else.
        let bodies: usize = split.regions().iter().map(|r| r.bodies.len()).sum();
        assert_eq!(bodies, 2 + split.ghost_count());
    }
    let (axis, at) = split.cut().expect("the world split");
    assert_eq!(
        (axis, at),
        (0, 2.5),
        "cut halfway between the two robots, across x"
    );
    let end = split.true_pose(a1).unwrap();
    eprintln!(
        "end at ({:.3}, {:.3}), regions {regions:?}, worst gap to one region {worst:.2e} m",
        end.x, end.y
    );
    assert!(end.x > at + 0.5, "it crossed the cut: x = {}", end.x);
    assert_eq!(regions, vec![0, 1], "owned by region 0, then 1");
    assert_eq!(
        split.ghost_count(),
        0,
        "far past the band, the ghost is gone"
    );
    assert!(
        worst < 1e-4,
        "the split world's path left the one-region path by {worst} m"
    );
}

#[test]
fn robots_driven_head_on_across_the_cut_meet_and_stay_apart_as_in_one_region() {
    let top = 0.5;
    let mut results = Vec::new();
    for split in [false, true] {
        let (mut w, a, b) = pair(split, RobotPose::new(1.5, 0.02, std::f64::consts::PI));
        w.set_wheel_speeds(a, speeds(top, top)).unwrap();
        w.set_wheel_speeds(b, speeds(top, top)).unwrap();
        let mut min_gap = f64::INFINITY;
        for _ in 0..600 {
            w.step().unwrap();
            min_gap = min_gap.min(common::gap(&w, a, b));
        }
        if split {
            assert_eq!(w.cut(), Some((0, 0.0)));
            assert_eq!(
                (w.region_of(a), w.region_of(b)),
                (Some(0), Some(1)),
                "each robot stays with its own region"
            );
            assert_eq!(w.ghost_count(), 2, "each has a ghost in the other region");
        }
        let (pa, pb) = (w.true_pose(a).unwrap(), w.true_pose(b).unwrap());
        let gap = common::gap(&w, a, b);
        eprintln!(
            "split {split}: min gap {min_gap:.4e} m, final gap {gap:.4e}, a {pa:?}, b {pb:?}"
        );
        assert!(gap < 0.01, "split {split}: they never met: gap {gap} m");
        assert!(
            min_gap > -0.005,
            "split {split}: interpenetrated by {} m",
            -min_gap
        );
        results.push([pa.x, pa.y, pa.theta, pb.x, pb.y, pb.theta]);
    }
    let worst = results[0]
        .iter()
        .zip(&results[1])
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 2e-3,
        "the split world ends {worst} (m or rad) from the one-region world"
    );
}

/// 1,300 robots 0.6 m apart with random headings, driving: many contacts from the start.
fn crowd(split: bool) -> PhysicsWorld {
    let n = 1300;
    let config = WorldConfig {
        arena: Arena::square(common::crowd_half(n)),
        seed: 3,
        ..WorldConfig::default()
    };
    let mut w = PhysicsWorld::new(config).unwrap();
    w.set_split_min_robots(if split { 1000 } else { usize::MAX });
    common::add_crowd(&mut w, n, 9);
    w
}

/// The deepest overlap of any two robots' footprints (m, ≥ 0), over pairs binned in 1 m cells.
fn deepest_overlap(w: &PhysicsWorld) -> f64 {
    let t = w.true_poses();
    let ids: Vec<RobotId> = w.robot_ids().collect();
    let mut cells = std::collections::HashMap::<(i64, i64), Vec<RobotId>>::new();
    for &id in &ids {
        let i = id.index();
        let key = (t.x[i].floor() as i64, t.y[i].floor() as i64);
        cells.entry(key).or_default().push(id);
    }
    let mut deepest: f64 = 0.0;
    for &a in &ids {
        let i = a.index();
        let (cx, cy) = (t.x[i].floor() as i64, t.y[i].floor() as i64);
        for dx in -1..=1 {
            for dy in -1..=1 {
                for &b in cells.get(&(cx + dx, cy + dy)).into_iter().flatten() {
                    if b > a {
                        deepest = deepest.max(-common::gap(w, a, b));
                    }
                }
            }
        }
    }
    deepest
}

#[test]
fn a_dense_crowd_split_in_two_overlaps_no_more_than_in_one_region() {
    let mut deepest = [0.0f64; 2];
    let mut moved = [0.0f64; 2];
    for (k, split) in [false, true].into_iter().enumerate() {
        let mut w = crowd(split);
        let start: Vec<(f64, f64)> = w
            .robot_ids()
            .map(|id| {
                let p = w.true_pose(id).unwrap();
                (p.x, p.y)
            })
            .collect();
        let mut ghosts = Vec::new();
        for step in 0..150 {
            w.step().unwrap();
            if step % 10 == 9 {
                deepest[k] = deepest[k].max(deepest_overlap(&w));
                ghosts.push(w.ghost_count());
            }
            let bodies: usize = w.regions().iter().map(|r| r.bodies.len()).sum();
            assert_eq!(bodies, w.robot_count() + w.ghost_count());
        }
        for id in w.robot_ids() {
            let r = w.region_of(id).unwrap();
            let b = w.body(id).unwrap();
            let h = w.body_handle(id).unwrap();
            assert!(std::ptr::eq(b, &w.regions()[r].bodies[h]));
            let p = w.true_pose(id).unwrap();
            if let Some((axis, at)) = w.cut() {
                // A body is never more than the hysteresis on the wrong side of the cut.
                let c = if axis == 0 { p.x } else { p.y };
                let past = if r == 0 { c - at } else { at - c };
                assert!(
                    past <= 0.1 + 0.03,
                    "robot {id:?} is {past} m past the cut in region {r}"
                );
            }
        }
        moved[k] = w
            .robot_ids()
            .zip(&start)
            .map(|(id, s)| {
                let p = w.true_pose(id).unwrap();
                (p.x - s.0).hypot(p.y - s.1)
            })
            .sum::<f64>()
            / start.len() as f64;
        eprintln!(
            "split {split}: deepest overlap {:.2e} m, mean displacement {:.4} m, ghosts {ghosts:?}",
            deepest[k], moved[k]
        );
        if split {
            assert!(
                ghosts.iter().all(|&g| g > 50),
                "the band holds ghosts: {ghosts:?}"
            );
        }
    }
    assert!(
        deepest[1] <= deepest[0] + 2e-3,
        "split overlaps {} m, one region {} m",
        deepest[1],
        deepest[0]
    );
    assert!(
        (moved[1] - moved[0]).abs() < 0.05 * moved[0],
        "mean displacement split {} m against one region {} m",
        moved[1],
        moved[0]
    );
}

#[test]
fn a_split_world_snapshot_continues_bit_for_bit_and_robots_leave_cleanly() {
    let mut w = crowd(true);
    for _ in 0..30 {
        w.step().unwrap();
    }
    assert!(w.cut().is_some());
    let bytes = w.snapshot();
    let mut copy = PhysicsWorld::from_snapshot(&bytes).unwrap();
    assert_eq!(copy.cut(), w.cut());
    assert_eq!(copy.ghost_count(), w.ghost_count());
    for _ in 0..30 {
        w.step().unwrap();
        copy.step().unwrap();
    }
    let (mut a, mut b) = (Vec::new(), Vec::new());
    common::push_kinematics_bits(&w, &mut a);
    common::push_kinematics_bits(&copy, &mut b);
    assert!(a == b, "the restored split world went its own way");

    // Robots removed from both regions: their bodies and ghosts go.
    let gone: Vec<RobotId> = w.robot_ids().step_by(3).collect();
    for &id in &gone {
        w.remove_robot(id).unwrap();
    }
    let bodies: usize = w.regions().iter().map(|r| r.bodies.len()).sum();
    assert_eq!(bodies, w.robot_count() + w.ghost_count());
    for _ in 0..10 {
        w.step().unwrap();
    }
    // And new ones join the side they are put down on.
    let (axis, at) = w.cut().unwrap();
    let p = w.true_pose(w.robot_ids().next().unwrap()).unwrap();
    let id = w.add_robot(p).unwrap_or_else(|e| panic!("{e}"));
    let c = if axis == 0 { p.x } else { p.y };
    assert_eq!(w.region_of(id), Some(usize::from(c > at)));
    let bodies: usize = w.regions().iter().map(|r| r.bodies.len()).sum();
    assert_eq!(bodies, w.robot_count() + w.ghost_count());
}

#[test]
fn the_cut_moves_back_to_the_median_when_one_side_empties() {
    let mut w = common::world_in(10.0);
    w.set_split_min_robots(2);
    // Two columns of 20 robots, at x = -3 and x = +3, 0.8 m apart.
    let ids: Vec<RobotId> = (0..40)
        .map(|i| {
            let x = if i < 20 { -3.0 } else { 3.0 };
            w.add_robot(RobotPose::new(x, -7.6 + 0.8 * (i % 20) as f64, 0.0))
                .unwrap()
        })
        .collect();
    w.step().unwrap();
    let (axis, at) = w.cut().unwrap();
    assert!(
        axis == 1 && at.abs() < 1e-3,
        "across y (the columns are longer than wide) at 0: {axis}, {at}"
    );
    assert_eq!(w.robots_per_region(), [20, 20]);
    // The upper half of both columns leaves: region 1 (y > 0) is empty.
    for &id in &ids {
        if w.true_pose(id).unwrap().y > 0.0 {
            w.remove_robot(id).unwrap();
        }
    }
    assert_eq!(w.robots_per_region(), [20, 0]);
    w.step().unwrap();
    let (axis, at) = w.cut().unwrap();
    assert_eq!(w.robots_per_region(), [10, 10], "cut at {axis}, {at}");
    assert!(at < -0.5, "the cut moved into the remaining robots: {at}");
    for id in w.robot_ids() {
        let p = w.true_pose(id).unwrap();
        let c = if axis == 0 { p.x } else { p.y };
        assert_eq!(
            w.region_of(id),
            Some(usize::from(c > at)),
            "{id:?} at {p:?}"
        );
    }
    let bodies: usize = w.regions().iter().map(|r| r.bodies.len()).sum();
    assert_eq!(bodies, w.robot_count() + w.ghost_count());
}

#[test]
fn a_robot_quarantined_before_the_split_stays_disabled_in_region_0() {
    let mut w = common::world_in(10.0);
    w.set_split_min_robots(usize::MAX);
    let ids: Vec<RobotId> = (0..6)
        .map(|k| {
            let x = -5.0 + 2.0 * k as f64;
            w.add_robot(RobotPose::new(x, 1.0, 0.0)).unwrap()
        })
        .collect();
    // The body on the far side of the coming cut goes non-finite: quarantined while whole.
    w.body_mut(ids[5])
        .unwrap()
        .set_linvel(rapier2d::math::Vector::new(f32::NAN, 0.0), true);
    assert!(w.step().is_err());
    assert!(!w.is_active(ids[5]));
    w.set_split_min_robots(2);
    w.step().unwrap();
    assert!(w.cut().is_some());
    // Still held, disabled, in region 0, and counted in neither region.
    assert_eq!(w.region_of(ids[5]), Some(0));
    let h = w.body_handle(ids[5]).unwrap();
    assert!(!w.regions()[0].bodies[h].is_enabled());
    // The cut goes through the median live robot (x = -1): three on its side, two beyond.
    assert_eq!(w.robots_per_region(), [3, 2]);
    // The two rapier worlds hold the six bodies and the ghosts, nothing else.
    let bodies: usize = w.regions().iter().map(|r| r.bodies.len()).sum();
    assert_eq!(bodies, 6 + w.ghost_count());
    for _ in 0..30 {
        w.step().unwrap();
    }
    assert!(!w.regions()[0].bodies[h].is_enabled());
}
