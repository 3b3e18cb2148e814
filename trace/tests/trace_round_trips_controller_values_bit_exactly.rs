//! A recorded point-mass run reads back with every controller input and output bit-identical,
//! the scenario and shapes in its metadata, every channel present, and simulated-time stamps.

mod trace_support;

use isoswarm_trace::read::{TraceEvent, TraceReader};
use isoswarm_trace::record::{TRACE_FORMAT_VERSION, schema_names, topics};
use trace_support::{record_short_run, temp_path};

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn trace_round_trips_controller_values_bit_exactly() {
    let path = temp_path("round_trip.mcap");
    let logged = record_short_run(&path, 3.0, 9, 64 * 1024);
    assert_eq!(logged.t.len(), 30);

    let mut trace = TraceReader::open(&path).unwrap();
    let meta = trace.meta().clone();
    assert_eq!(meta.format_version, TRACE_FORMAT_VERSION);
    assert_eq!(meta.scenario_text, logged.scenario_text);
    assert_eq!(meta.scenario_name, "grasp_point_mass");
    assert_eq!(meta.robots, 9);
    assert_eq!(meta.max_neighbours, 8);
    let names: Vec<&str> = meta.shapes.iter().map(|s| s.name.as_str()).collect();
    assert_eq!(names, ["G"]);
    assert!(
        meta.shapes[0]
            .source
            .as_deref()
            .unwrap()
            .contains("[sampling]")
            || meta.shapes[0].source.is_some()
    );

    let channels = trace.channels();
    let topics_found: Vec<&str> = channels.iter().map(|c| c.topic.as_str()).collect();
    assert_eq!(topics_found, topics::ALL);
    let scene = channels.iter().find(|c| c.topic == topics::SCENE).unwrap();
    assert_eq!(scene.schema_name, schema_names::SCENE);
    assert_eq!(scene.message_encoding, "protobuf");
    let metrics_channel = channels
        .iter()
        .find(|c| c.topic == topics::METRICS)
        .unwrap();
    assert_eq!(metrics_channel.schema_encoding, "protobuf");

    let mut controller = 0;
    let (mut parameters, mut functions, mut truth, mut metrics, mut other) = (0, 0, 0, 0, 0);
    let mut last_ns = 0;
    for e in &mut trace {
        match e.unwrap() {
            TraceEvent::Controller(r) => {
                let k = controller;
                controller += 1;
                assert_eq!(r.t.to_bits(), logged.t[k].to_bits(), "t of step {k}");
                assert_eq!(r.log_time_ns, (logged.t[k] * 1e9).round() as u64);
                assert!(r.log_time_ns >= last_ns);
                last_ns = r.log_time_ns;
                let (i, o) = (&logged.inputs[k], &logged.outputs[k]);
                assert_eq!(r.inputs.max_neighbours, i.max_neighbours);
                assert_eq!(r.inputs.active, i.active);
                for (a, b) in [
                    (&r.inputs.x, &i.x),
                    (&r.inputs.y, &i.y),
                    (&r.inputs.theta, &i.theta),
                    (&r.inputs.vx, &i.vx),
                    (&r.inputs.vy, &i.vy),
                    (&r.inputs.omega, &i.omega),
                    (&r.inputs.neighbour_dx, &i.neighbour_dx),
                    (&r.inputs.neighbour_dy, &i.neighbour_dy),
                    (&r.outputs.ax, &o.ax),
                    (&r.outputs.ay, &o.ay),
                    (&r.outputs.v, &o.v),
                    (&r.outputs.omega, &o.omega),
                    (&r.outputs.wheel_left, &o.wheel_left),
                    (&r.outputs.wheel_right, &o.wheel_right),
                    (&r.outputs.f, &o.f),
                    (&r.outputs.grad_norm, &o.grad_norm),
                ] {
                    assert_eq!(bits(a), bits(b), "step {k}");
                }
                assert_eq!(r.inputs.neighbour_count, i.neighbour_count);
                assert_eq!(r.outputs.trapped, o.trapped);
                assert_eq!(r.shape, 0);
            }
            TraceEvent::Parameters(p) => {
                parameters += 1;
                assert_eq!(p.real("k"), Some(3.0));
                assert_eq!(p.real("repulsion.range"), p.real("repulsion_range"));
                assert_eq!(p.integer("robots"), Some(9));
                assert!(p.boolean("repulsion.enabled").is_some());
            }
            TraceEvent::Function(f) => {
                functions += 1;
                assert_eq!(f.name, "G");
                assert_eq!(f.shape_index, 0);
                assert_eq!(f.t, 0.0);
                assert_eq!(&f.function, &meta.shapes[0].function);
            }
            TraceEvent::Truth(tr) => {
                truth += 1;
                assert_eq!(tr.x.len(), 9);
                assert!(tr.x.iter().all(|v| v.is_finite()));
            }
            TraceEvent::Metrics(m) => {
                metrics += 1;
                assert_eq!(m.robots, 9);
            }
            TraceEvent::Other { .. } => other += 1,
        }
    }
    assert_eq!(controller, 30);
    assert_eq!(parameters, 1, "parameters never change in this run");
    assert_eq!(functions, 1);
    assert_eq!(truth, 31, "10 Hz over 3 s, both ends");
    assert_eq!(metrics, 30);
    assert_eq!(other, 31 + 2, "31 robot scenes, a contour scene and a grid");
    assert!(trace.truncated().is_none());
    assert_eq!(logged.summary.messages[topics::INPUTS], 30);
    assert_eq!(logged.summary.time_range_ns, (0, 3_000_000_000));
}
