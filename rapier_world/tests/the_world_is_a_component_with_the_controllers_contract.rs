//! The world honours the same component contract as the controller: wheel commands in by value
//! reference, sensed state out, whole physics steps per `do_step`, misuse as error values.
use isoswarm_core::component::{Causality, Component};
use isoswarm_world::{RobotPose, WorldComponent, WorldConfig};

fn vr(c: &WorldComponent, name: &str) -> u32 {
    c.table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

#[test]
fn the_world_is_a_component_with_the_controllers_contract() {
    let poses = [
        RobotPose::new(0.0, 0.0, 0.0),
        RobotPose::new(0.0, 2.0, std::f64::consts::FRAC_PI_2),
    ];
    let mut w = WorldComponent::new(WorldConfig::default(), &poses).unwrap();
    let t = w.table();
    assert_eq!(t.by_name("wheel_left").unwrap().causality, Causality::Input);
    assert_eq!(t.by_name("x").unwrap().causality, Causality::Output);
    assert_eq!(t.by_name("x").unwrap().dims, vec![2]);
    // Drive both robots straight at 0.3 m/s for one second (60 physics steps).
    let (l, r) = (vr(&w, "wheel_left"), vr(&w, "wheel_right"));
    w.set_real(l, 0, &[0.3, 0.3]).unwrap();
    w.set_real(r, 0, &[0.3, 0.3]).unwrap();
    for k in 0..10 {
        w.do_step(k as f64 * 0.1, 0.1).unwrap();
    }
    let mut x = [0.0; 2];
    let mut y = [0.0; 2];
    w.get_real(vr(&w, "x"), 0, &mut x).unwrap();
    w.get_real(vr(&w, "y"), 0, &mut y).unwrap();
    assert!(
        x[0] > 0.2 && x[0] < 0.31,
        "robot 0 drove along +x to {}",
        x[0]
    );
    assert!(
        y[1] > 2.2 && y[1] < 2.31,
        "robot 1 drove along +y to {}",
        y[1]
    );
    // Misuse: wrong length, unknown reference, NaN command, a step that is no whole number
    // of physics steps.
    assert!(w.set_real(l, 0, &[0.1, 0.1, 0.1]).is_err());
    assert!(w.set_real(9999, 0, &[0.0]).is_err());
    assert!(w.set_real(l, 0, &[f64::NAN, 0.0]).is_err());
    assert!(w.do_step(1.0, 0.123).is_err());
}
