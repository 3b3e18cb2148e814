//! The component contract: the variable table, get/set by value reference with errors for
//! misuse, snapshot/restore continuing bit-identically, reset.
use isoswarm_core::component::{Causality, Component, ValueType};
use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use isoswarm_core::{ComponentError, ControllerParams, LibraryEntry, SwarmController};

fn lib() -> Vec<LibraryEntry> {
    let mut c: Vec<Constraint> = (0..10)
        .map(|i| {
            let a = i as f64 / 10.0 * std::f64::consts::TAU;
            Constraint::new(2.0 * a.cos(), 2.0 * a.sin(), 0.0)
        })
        .collect();
    c.push(Constraint::new(0.0, 0.0, -2.0));
    let f = ImplicitFunction::fit(&c).unwrap().0;
    let g = f.transformed(&isoswarm_core::Similarity {
        tx: 3.0,
        ..Default::default()
    });
    vec![
        LibraryEntry {
            name: "a".into(),
            function: f,
        },
        LibraryEntry {
            name: "b".into(),
            function: g,
        },
    ]
}

fn controller() -> SwarmController {
    SwarmController::new(5, 3, ControllerParams::default(), lib()).unwrap()
}

fn vr(c: &SwarmController, name: &str) -> u32 {
    c.table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

#[test]
fn table_lists_inputs_outputs_and_parameters_with_units() {
    let c = controller();
    let t = c.table();
    let x = t.by_name("x").unwrap();
    assert_eq!(
        (x.causality, x.value_type, x.dims.clone(), x.unit.as_deref()),
        (Causality::Input, ValueType::Real, vec![5], Some("m"))
    );
    assert_eq!(t.by_name("neighbour_dx").unwrap().dims, vec![5, 3]);
    assert_eq!(
        t.by_name("wheel_left").unwrap().causality,
        Causality::Output
    );
    assert_eq!(t.by_name("k").unwrap().causality, Causality::Parameter);
    assert_eq!(
        t.by_name("robots").unwrap().causality,
        Causality::StructuralParameter
    );
    let mut seen = std::collections::BTreeSet::new();
    for v in t.variables() {
        assert!(seen.insert(v.value_reference), "duplicate vr");
        assert!(!v.description.is_empty(), "{} has no description", v.name);
    }
    assert_eq!(
        t.flat_len(),
        t.variables().iter().map(|v| v.len()).sum::<usize>()
    );
}

#[test]
fn get_and_set_round_trip_and_misuse_is_an_error() {
    let mut c = controller();
    let vx = vr(&c, "x");
    c.set_real(vx, 0, &[1.0, 2.0, 3.0, 4.0, 5.0]).unwrap();
    let mut out = [0.0; 2];
    c.get_real(vx, 3, &mut out).unwrap();
    assert_eq!(out, [4.0, 5.0]);
    assert!(matches!(
        c.set_real(vx, 4, &[1.0, 2.0]),
        Err(ComponentError::WrongLength { .. })
    ));
    assert!(matches!(
        c.set_real(vx, 0, &[f64::NAN]),
        Err(ComponentError::InvalidValue { .. })
    ));
    assert!(matches!(
        c.set_real(9999, 0, &[1.0]),
        Err(ComponentError::UnknownValueReference(9999))
    ));
    assert!(matches!(
        c.set_integer(vx, 0, &[1]),
        Err(ComponentError::WrongType { .. })
    ));
    assert!(matches!(
        c.set_real(vr(&c, "ax"), 0, &[1.0]),
        Err(ComponentError::NotSettable { .. })
    ));
    assert!(matches!(
        c.set_real(vr(&c, "k"), 0, &[-1.0]),
        Err(ComponentError::InvalidParameter { .. })
    ));
    assert!(matches!(
        c.set_integer(vr(&c, "shape"), 0, &[7]),
        Err(ComponentError::InvalidValue { .. })
    ));
    assert!(matches!(
        c.set_real(vr(&c, "transform.scale"), 0, &[0.0]),
        Err(ComponentError::InvalidValue { .. })
    ));
    assert!(matches!(
        c.set_integer(vr(&c, "neighbour_count"), 0, &[4]),
        Err(ComponentError::InvalidValue { .. })
    ));
    c.set_real(vr(&c, "k"), 0, &[2.5]).unwrap();
    assert_eq!(c.params().k, 2.5);
    c.set_integer(vr(&c, "shape"), 0, &[1]).unwrap();
    let mut s = [0i64];
    c.get_integer(vr(&c, "shape"), 0, &mut s).unwrap();
    assert_eq!(s, [1]);
    assert!(matches!(
        c.do_step(0.0, 0.0),
        Err(ComponentError::InvalidStep(_))
    ));
    assert!(matches!(
        c.do_step(f64::NAN, 0.1),
        Err(ComponentError::InvalidStep(_))
    ));
}

#[test]
fn outputs_depend_on_the_selected_shape_and_transform() {
    let mut c = controller();
    c.inputs.x[0] = 2.0;
    c.step(0.1).unwrap();
    let on_curve = c.outputs.ax[0];
    assert!(
        on_curve.abs() < 1e-6,
        "a robot on the curve is not pushed ({on_curve})"
    );
    c.set_integer(vr(&c, "shape"), 0, &[1]).unwrap();
    c.step(0.1).unwrap();
    assert!(c.outputs.ax[0] < -0.1 || c.outputs.ax[0] > 0.1);
    // Library shape 1 is shape 0 moved 3 m: the transform input reproduces it.
    let mut d = controller();
    d.inputs.x[0] = 2.0;
    d.set_real(vr(&d, "transform.x"), 0, &[3.0]).unwrap();
    d.step(0.1).unwrap();
    assert!((d.outputs.ax[0] - c.outputs.ax[0]).abs() < 1e-9);
}

#[test]
fn snapshot_restore_continues_bit_identically() {
    let mut a = controller();
    let step = |c: &mut SwarmController, k: usize| {
        for i in 0..5 {
            c.inputs.x[i] = 0.3 * i as f64 + 0.01 * k as f64;
            c.inputs.y[i] = -0.2 * i as f64;
        }
        c.do_step(k as f64 * 0.1, 0.1).unwrap();
        c.outputs.clone()
    };
    for k in 0..5 {
        step(&mut a, k);
    }
    let snap = a.snapshot();
    let ahead: Vec<_> = (5..10).map(|k| step(&mut a, k)).collect();
    let mut b = controller();
    b.restore(&snap).unwrap();
    let again: Vec<_> = (5..10).map(|k| step(&mut b, k)).collect();
    assert_eq!(ahead, again);
    // A snapshot of another size, or garbage, is refused with a message.
    let mut small = SwarmController::new(2, 3, ControllerParams::default(), lib()).unwrap();
    assert!(matches!(
        small.restore(&snap),
        Err(ComponentError::BadSnapshot(_))
    ));
    assert!(matches!(
        small.restore(b"not a snapshot"),
        Err(ComponentError::BadSnapshot(_))
    ));
    // Any byte flipped is refused, and the refused restore changes nothing.
    let before = b.snapshot();
    for i in 0..snap.len() {
        let mut flipped = snap.clone();
        flipped[i] ^= 0x04;
        assert!(
            matches!(b.restore(&flipped), Err(ComponentError::BadSnapshot(_))),
            "byte {i} of {} flipped was accepted",
            snap.len()
        );
    }
    assert_eq!(b.snapshot(), before);
    // Reset returns to the initial state.
    b.reset();
    assert_eq!(b.time(), 0.0);
    assert_eq!(b.shape_index(), 0);
}

#[test]
fn inactive_slots_get_zero_commands_and_nan_inputs_name_the_robot() {
    let mut c = controller();
    c.inputs.x[2] = 10.0;
    c.inputs.active[2] = false;
    c.inputs.x[3] = f64::NAN;
    c.inputs.active[3] = false;
    c.step(0.1).unwrap();
    assert_eq!((c.outputs.ax[2], c.outputs.ay[2]), (0.0, 0.0));
    c.inputs.active[3] = true;
    let e = c.step(0.1).unwrap_err();
    assert!(e.to_string().contains("x[3]"), "{e}");
}

#[test]
fn finite_inputs_that_overflow_the_commands_are_an_error_naming_the_robot() {
    let mut c = controller();
    c.inputs.x[1] = 1e308;
    let e = c.step(0.1).unwrap_err().to_string();
    assert!(e.contains("[1]") && e.contains("1e308"), "{e}");
    let mut c = controller();
    c.inputs.vx[4] = -1e308;
    c.inputs.vy[4] = 1e308;
    let e = c.step(0.1).unwrap_err().to_string();
    assert!(e.contains("[4]") && e.contains("vx[4] = -1e308"), "{e}");
    // Large but representable inputs still give finite commands.
    let mut c = controller();
    c.inputs.x[0] = 1e6;
    c.step(0.1).unwrap();
    assert!(c.outputs.ax[0].is_finite());
}

#[test]
fn an_access_of_no_element_of_a_scalar_is_refused_not_a_panic() {
    let mut c = controller();
    for name in ["k", "transform.scale"] {
        let v = vr(&c, name);
        assert!(matches!(
            c.get_real(v, 1, &mut []),
            Err(ComponentError::WrongLength { .. })
        ));
        assert!(matches!(
            c.get_real(v, 0, &mut []),
            Err(ComponentError::WrongLength { .. })
        ));
        assert!(matches!(
            c.set_real(v, 1, &[]),
            Err(ComponentError::WrongLength { .. })
        ));
    }
    for name in ["shape", "robots", "seed"] {
        let v = vr(&c, name);
        assert!(matches!(
            c.get_integer(v, 1, &mut []),
            Err(ComponentError::WrongLength { .. })
        ));
    }
    // An empty part of an array is still an empty answer.
    let x = vr(&c, "x");
    assert!(c.get_real(x, 5, &mut []).is_ok());
}
