//! Bad traces give `isoswarm replay` one clear line naming the problem and where (channel or
//! byte offset), exit status 1, never a panic; a truncated trace still replays up to its last
//! complete chunk and says so.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use isoswarm_trace::replay::{ReplayOptions, replay};

fn golden(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/traces")
        .join(format!("{name}.mcap"))
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-bad-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("tmp");
    d.join(name)
}

/// Runs `isoswarm replay path`: (exit status, stdout, stderr).
fn cli(path: &Path) -> (Option<i32>, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .arg("replay")
        .arg(path)
        .output()
        .expect("runs");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The command fails with exit 1 and exactly one `isoswarm: error:` line holding `needle`.
fn fails_with(path: &Path, needle: &str) {
    let (code, _, err) = cli(path);
    assert_eq!(code, Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("isoswarm: error: "), "{err}");
    assert!(err.contains(needle), "expected '{needle}' in: {err}");
    assert!(
        err.contains(&path.display().to_string()),
        "names the file: {err}"
    );
}

/// A small MCAP file: the given metadata records, then channels (topic, schema name, schema
/// encoding, message encoding), one empty message on each.
fn write_mcap(
    path: &Path,
    metadata: &[(&str, &[(&str, &str)])],
    channels: &[(&str, &str, &str, &str)],
) {
    let f = std::io::BufWriter::new(std::fs::File::create(path).expect("create"));
    let mut w = mcap::Writer::new(f).expect("writer");
    for (name, kv) in metadata {
        w.write_metadata(&mcap::records::Metadata {
            name: (*name).to_string(),
            metadata: kv
                .iter()
                .map(|(k, v)| ((*k).to_string(), (*v).to_string()))
                .collect(),
        })
        .expect("metadata");
    }
    let mut ids = Vec::new();
    for (topic, schema, enc, msg_enc) in channels {
        let sid = w.add_schema(schema, enc, b"").expect("schema");
        ids.push(
            w.add_channel(sid, topic, msg_enc, &BTreeMap::new())
                .expect("channel"),
        );
    }
    for id in ids {
        let h = mcap::records::MessageHeader {
            channel_id: id,
            sequence: 0,
            log_time: 0,
            publish_time: 0,
        };
        w.write_to_known_channel(&h, b"").expect("message");
    }
    w.finish().expect("finish");
}

const ISOSWARM_V1: &[(&str, &str)] = &[
    ("format_version", "1"),
    ("crate_version", "0.1.0"),
    ("robots", "2"),
    ("max_neighbours", "1"),
];

#[test]
fn a_file_that_is_not_mcap_is_named_as_such() {
    let p = tmp("not.mcap");
    std::fs::write(&p, b"this is not a trace").expect("write");
    fails_with(&p, "not an MCAP file");
    fails_with(&tmp("missing.mcap"), "No such file");
}

#[test]
fn a_trace_without_the_controller_channels_names_the_channel() {
    let p = tmp("poses_only.mcap");
    write_mcap(
        &p,
        &[("isoswarm", ISOSWARM_V1)],
        &[("/poses", "foxglove.PosesInFrame", "jsonschema", "json")],
    );
    fails_with(&p, "no /controller/inputs channel");
}

#[test]
fn an_unknown_schema_names_the_channel_and_schema() {
    let p = tmp("unknown_schema.mcap");
    write_mcap(
        &p,
        &[("isoswarm", ISOSWARM_V1)],
        &[
            ("/controller/inputs", "other.Inputs", "protobuf", "protobuf"),
            (
                "/controller/outputs",
                "other.Outputs",
                "protobuf",
                "protobuf",
            ),
        ],
    );
    fails_with(&p, "channel /controller/inputs has schema 'other.Inputs'");
}

#[test]
fn an_incompatible_format_version_is_refused() {
    let p = tmp("future.mcap");
    write_mcap(
        &p,
        &[(
            "isoswarm",
            &[("format_version", "99"), ("crate_version", "9.0.0")],
        )],
        &[],
    );
    fails_with(&p, "trace format version 99 (written by isoswarm 9.0.0)");
}

#[test]
fn a_truncated_trace_replays_up_to_its_last_complete_chunk_and_says_so() {
    // A point-mass run recorded in small chunks, so that a cut keeps several of them.
    let full = tmp("small_chunks.mcap");
    {
        use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};
        let mut s = isoswarm_core::scenario::Scenario::builtin("grasp_point_mass").expect("s");
        s.duration = toml::Spanned::new(0..0, 3.0);
        let (mut runner, _) = isoswarm_core::sim::point_mass_runner(&s).expect("runner");
        let meta = RecordingMeta::from_scenario(
            &s,
            &runner.controller,
            RobotGlyph::Sphere {
                diameter: 2.0 * s.point_mass.radius,
            },
        );
        let options = RecordOptions {
            chunk_size: 32 * 1024,
            ..RecordOptions::from_scenario(&s)
        };
        let mut rec = Recorder::create(&full, &meta, options, &runner.controller).expect("create");
        record::run_recorded(
            &mut runner,
            &mut rec,
            s.duration_s(),
            &Default::default(),
            |_, _| {},
        )
        .expect("run");
        rec.finish().expect("finish");
    }
    let bytes = std::fs::read(&full).expect("golden");
    let whole = replay(&full, &ReplayOptions::default()).expect("replay");
    let p = tmp("truncated.mcap");
    let cut = bytes.len() * 2 / 3;
    std::fs::write(&p, &bytes[..cut]).expect("write");
    let r = replay(&p, &ReplayOptions::default()).expect("a truncated trace still replays");
    let tr = r.truncated.expect("reported truncated");
    assert_eq!(tr.offset, cut as u64);
    assert!(r.passed(), "{}", r.summary());
    assert!(r.steps_compared > 0 && r.steps_compared < whole.steps_compared);
    let (code, out, err) = cli(&p);
    assert_eq!(code, Some(0), "{err}");
    assert!(out.contains("TRUNCATED"), "{out}");
    assert!(err.contains(&format!("truncated at byte {cut}")), "{err}");

    // Cut inside the first records: nothing to replay, one clear line.
    let p = tmp("header_only.mcap");
    std::fs::write(&p, &bytes[..200]).expect("write");
    fails_with(&p, "truncated");
}

#[test]
fn a_trace_cut_anywhere_replays_up_to_where_it_was_cut() {
    // A run killed outright, or a full disk, cuts the file at any byte: inside a chunk's
    // header, its compressed records, or the summary. Every such cut is a truncation.
    let full = tmp("cut_anywhere.mcap");
    {
        use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};
        let mut s = isoswarm_core::scenario::Scenario::builtin("grasp_point_mass").expect("s");
        s.duration = toml::Spanned::new(0..0, 6.0);
        let (mut runner, _) = isoswarm_core::sim::point_mass_runner(&s).expect("runner");
        let glyph = RobotGlyph::Sphere { diameter: 0.4 };
        let meta = RecordingMeta::from_scenario(&s, &runner.controller, glyph);
        let options = RecordOptions {
            chunk_size: 16 * 1024,
            ..RecordOptions::from_scenario(&s)
        };
        let mut rec = Recorder::create(&full, &meta, options, &runner.controller).expect("create");
        record::run_recorded(&mut runner, &mut rec, 6.0, &Default::default(), |_, _| {})
            .expect("run");
        rec.finish().expect("finish");
    }
    let bytes = std::fs::read(&full).expect("trace");
    let whole = replay(&full, &ReplayOptions::default()).expect("replay");
    let p = tmp("cut_here.mcap");
    let mut replayed = 0;
    // Cuts from a third of the file to its last byte, at 97 offsets that fall everywhere in
    // the chunks (97 is prime to the chunk size).
    for k in 0..97 {
        let cut = bytes.len() / 3 + k * (bytes.len() * 2 / 3 - 1) / 96;
        std::fs::write(&p, &bytes[..cut]).expect("write");
        match replay(&p, &ReplayOptions::default()) {
            Ok(r) => {
                // Cut after the data section ends: every step is there, the index is not.
                assert!(
                    r.truncated.is_some() || r.steps_compared == whole.steps_compared,
                    "cut at {cut}: not reported truncated"
                );
                if r.steps_compared == 0 {
                    // Cut before the first complete step: truncated, and a failure that says so.
                    assert!(r.truncated.is_some() && !r.passed(), "cut at {cut}");
                    assert!(
                        r.summary().contains("no controller step"),
                        "{}",
                        r.summary()
                    );
                } else {
                    assert!(r.passed(), "cut at {cut}: {}", r.summary());
                    replayed += 1;
                }
                assert!(r.steps_compared <= whole.steps_compared);
            }
            Err(e) => panic!("cut at {cut} of {}: {e}", bytes.len()),
        }
    }
    // The steps fill most of the file: most cuts leave some to compare.
    assert!(replayed > 80, "{replayed} of 97 cuts replayed a step");
}

#[test]
fn a_golden_trace_cut_inside_its_first_chunk_names_the_byte_offset() {
    // The channels are declared inside the first chunk: cut there, nothing can be replayed.
    let bytes = std::fs::read(golden("grasp_short")).expect("golden");
    let p = tmp("cut_golden.mcap");
    let cut = bytes.len() / 2;
    std::fs::write(&p, &bytes[..cut]).expect("write");
    fails_with(&p, &format!("truncated: the file ends at byte {cut}"));
}
