//! Files that are not isoswarm traces give one-line errors naming the problem: garbage, an
//! empty file, an MCAP file without the controller channels, a controller channel with an
//! unknown schema, an incompatible trace format version, and counts no reader could hold.

mod trace_support;

use std::collections::BTreeMap;
use std::io::BufWriter;

use isoswarm_trace::read::{TraceError, TraceReader};
use mcap::records::Metadata;
use trace_support::temp_path;

fn open_err(path: &std::path::Path) -> TraceError {
    let e = TraceReader::open(path).expect_err("must be refused");
    assert!(!e.to_string().contains('\n'), "one line: {e}");
    e
}

/// Writes an MCAP file with `metadata` (a format version) and one channel per (topic, schema
/// name, encoding).
fn write_mcap(
    name: &str,
    metadata: Option<&str>,
    channels: &[(&str, &str, &str)],
) -> std::path::PathBuf {
    write_mcap_with(name, metadata, &[], channels)
}

/// [`write_mcap`] with more entries in the isoswarm metadata record.
fn write_mcap_with(
    name: &str,
    metadata: Option<&str>,
    entries: &[(&str, &str)],
    channels: &[(&str, &str, &str)],
) -> std::path::PathBuf {
    let path = temp_path(name);
    let mut w = mcap::Writer::new(BufWriter::new(std::fs::File::create(&path).unwrap())).unwrap();
    if let Some(version) = metadata {
        let mut metadata = BTreeMap::from([
            ("format_version".to_string(), version.to_string()),
            ("crate_version".to_string(), "9.9.9".to_string()),
        ]);
        metadata.extend(entries.iter().map(|(k, v)| (k.to_string(), v.to_string())));
        w.write_metadata(&Metadata {
            name: "isoswarm".into(),
            metadata,
        })
        .unwrap();
    }
    for (topic, schema, encoding) in channels {
        let sid = w.add_schema(schema, encoding, b"{}").unwrap();
        let id = w.add_channel(sid, topic, "json", &BTreeMap::new()).unwrap();
        w.write_to_known_channel(
            &mcap::records::MessageHeader {
                channel_id: id,
                sequence: 0,
                log_time: 0,
                publish_time: 0,
            },
            b"{}",
        )
        .unwrap();
    }
    w.finish().unwrap();
    path
}

#[test]
fn garbage_is_not_an_mcap_file() {
    let path = temp_path("garbage.mcap");
    std::fs::write(&path, b"this is not an MCAP file at all, just some bytes").unwrap();
    let e = open_err(&path);
    assert!(matches!(e, TraceError::NotMcap { .. }), "{e}");
    assert!(e.to_string().contains("not an MCAP file"), "{e}");

    let empty = temp_path("empty.mcap");
    std::fs::write(&empty, b"").unwrap();
    assert!(matches!(open_err(&empty), TraceError::NotMcap { .. }));

    // The magic followed by garbage: a located corruption or truncation, not a panic.
    let mut bytes = mcap::MAGIC.to_vec();
    bytes.extend((0..4000u32).map(|i| (i.wrapping_mul(2_654_435_761) >> 13) as u8));
    let junk = temp_path("magic_then_junk.mcap");
    std::fs::write(&junk, &bytes).unwrap();
    let e = open_err(&junk);
    assert!(e.to_string().contains("byte"), "{e}");
}

#[test]
fn a_file_without_controller_channels_is_refused() {
    let path = write_mcap(
        "foreign.mcap",
        None,
        &[("/camera", "foo.Image", "jsonschema")],
    );
    let e = open_err(&path);
    assert!(matches!(e, TraceError::MissingChannel { .. }), "{e}");
    assert!(e.to_string().contains("/controller/inputs"), "{e}");
}

#[test]
fn an_unknown_controller_schema_is_named() {
    let path = write_mcap(
        "unknown_schema.mcap",
        Some("1"),
        &[
            ("/controller/inputs", "acme.Inputs", "jsonschema"),
            ("/controller/outputs", "acme.Outputs", "jsonschema"),
        ],
    );
    let e = open_err(&path);
    assert!(matches!(e, TraceError::UnknownSchema { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("/controller/inputs") && msg.contains("acme.Inputs"),
        "{msg}"
    );
}

#[test]
fn an_incompatible_format_version_is_refused() {
    let path = write_mcap(
        "future.mcap",
        Some("99"),
        &[(
            "/controller/inputs",
            "isoswarm.ControllerInputs",
            "protobuf",
        )],
    );
    let e = open_err(&path);
    assert!(matches!(e, TraceError::IncompatibleVersion { .. }), "{e}");
    let msg = e.to_string();
    assert!(msg.contains("version 99") && msg.contains("9.9.9"), "{msg}");
}

#[test]
fn robot_counts_no_reader_could_hold_are_refused_before_reading() {
    let channels = [(
        "/controller/inputs",
        "isoswarm.ControllerInputs",
        "protobuf",
    )];
    for (robots, k, named) in [
        ("1000000000", "8", "robots 1000000000"),
        ("1e30", "8", "above the limit"),
        ("55", "18446744073709551615", "max_neighbours"),
    ] {
        let path = write_mcap_with(
            "huge.mcap",
            Some("1"),
            &[("robots", robots), ("max_neighbours", k)],
            &channels,
        );
        let e = open_err(&path);
        assert!(matches!(e, TraceError::BadMetadata { .. }), "{e}");
        assert!(e.to_string().contains(named), "{e}");
    }
}
