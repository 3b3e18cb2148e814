//! The swarm FMU's rates meet the limits every face shares: `physics_hz = 1e9` (which would
//! make its first `doStep` run for hours) and a ratio of more than 10,000 physics steps per
//! controller period are refused when set, naming the limit, and the instance steps on at its
//! old rates.

use isoswarm_fmu::config::{FmuConfig, ModelKind};
use isoswarm_fmu::model;

#[test]
fn the_swarm_refuses_rates_beyond_the_limits_and_keeps_stepping() {
    let config = FmuConfig::new(ModelKind::Swarm, 4);
    let mut c = model::instantiate(&config, model::fit_library(&config, None).unwrap()).unwrap();
    let physics = c.variable("physics_hz").unwrap().value_reference;
    let control = c.variable("controller_hz").unwrap().value_reference;
    let e = c.set_real(physics, 0, &[1e9]).unwrap_err().to_string();
    assert!(
        e.contains("physics_hz 1000000000 Hz is above the limit of 1e6 Hz"),
        "{e}"
    );
    let e = c.set_real(control, 0, &[1e-3]).unwrap_err().to_string();
    assert!(e.contains("physics steps per controller period"), "{e}");
    let mut hz = [0.0];
    c.get_real(physics, 0, &mut hz).unwrap();
    assert_eq!(hz[0], 60.0);
    c.do_step(0.0, 0.1).unwrap();
}
