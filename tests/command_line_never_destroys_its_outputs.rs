//! Outputs appear whole or not at all, never overwrite the command's own input, and a default
//! output folder never leaves `out/`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-outputs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("tmp");
    d
}

fn isoswarm(cwd: &Path, args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("run isoswarm");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn golden() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces/grasp_point_mass_short.mcap")
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .expect("dir")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn replay_refuses_a_report_that_is_the_trace() {
    let d = tmp("report");
    let t = d.join("t.mcap");
    std::fs::copy(golden(), &t).expect("copy");
    let before = std::fs::read(&t).expect("read");
    let (code, err) = isoswarm(&d, &["replay", "t.mcap", "--report", "./t.mcap"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("is the trace itself"), "{err}");
    assert_eq!(std::fs::read(&t).expect("read"), before);
}

#[test]
fn render_refuses_its_input_as_output_and_leaves_no_gif_when_it_fails() {
    let d = tmp("render");
    let t = d.join("t.mcap");
    std::fs::copy(golden(), &t).expect("copy");
    let before = std::fs::read(&t).expect("read");
    let (code, err) = isoswarm(&d, &["render", "t.mcap", "--out", "t.mcap"]);
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(std::fs::read(&t).expect("read"), before);
    // The trace without its function broadcasts has nothing to draw: it fails after the
    // output was opened, and leaves no GIF, not even an empty one.
    let bytes = std::fs::read(golden()).expect("read");
    let empty = d.join("empty.mcap");
    let mut w = mcap::Writer::new(std::io::BufWriter::new(
        std::fs::File::create(&empty).expect("create"),
    ))
    .expect("writer");
    for rec in mcap::read::LinearReader::new(&bytes).expect("reader") {
        if let mcap::records::Record::Metadata(m) = rec.expect("record") {
            w.write_metadata(&m).expect("metadata");
        }
    }
    for m in mcap::MessageStream::new(&bytes).expect("stream") {
        let m = m.expect("message");
        if m.channel.topic != "/controller/function" {
            w.write(&m).expect("message");
        }
    }
    w.finish().expect("finish");
    let (code, err) = isoswarm(&d, &["render", "empty.mcap", "--out", "x.gif"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("nothing to draw"), "{err}");
    assert_eq!(files_in(&d), ["empty.mcap", "t.mcap"]);
}

#[test]
fn import_refuses_its_input_as_output_and_keeps_an_existing_output_when_the_input_turns_bad() {
    let d = tmp("import");
    let sample = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces/foreign_poses.mcap");
    std::fs::copy(&sample, d.join("in.mcap")).expect("copy");
    let (code, err) = isoswarm(&d, &["import", "in.mcap", "--out", "in.mcap"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("would overwrite the input"), "{err}");
    assert_eq!(
        std::fs::read(d.join("in.mcap")).expect("read"),
        std::fs::read(&sample).expect("read")
    );

    // Five good messages, then one whose poses are not JSON.
    let bad = d.join("bad.mcap");
    let mut w = mcap::Writer::new(std::io::BufWriter::new(
        std::fs::File::create(&bad).expect("create"),
    ))
    .expect("writer");
    let sid = w
        .add_schema("foxglove.PosesInFrame", "jsonschema", b"{}")
        .expect("schema");
    let ch = w
        .add_channel(sid, "/robots/poses", "json", &BTreeMap::new())
        .expect("channel");
    for k in 0..6u64 {
        let t = 100_000_000 * k;
        let body = if k < 5 {
            format!(
                r#"{{"timestamp":{{"sec":0,"nsec":{t}}},"frame_id":"map","poses":[{{"position":{{"x":1.0,"y":0.0,"z":0.0}},"orientation":{{"x":0.0,"y":0.0,"z":0.0,"w":1.0}}}},{{"position":{{"x":-1.0,"y":0.5,"z":0.0}},"orientation":{{"x":0.0,"y":0.0,"z":0.0,"w":1.0}}}}]}}"#
            )
        } else {
            "{not json".to_string()
        };
        let h = mcap::records::MessageHeader {
            channel_id: ch,
            sequence: k as u32,
            log_time: t,
            publish_time: t,
        };
        w.write_to_known_channel(&h, body.as_bytes())
            .expect("message");
    }
    w.finish().expect("finish");
    std::fs::write(d.join("good.mcap"), b"a good file").expect("write");
    let (code, err) = isoswarm(&d, &["import", "bad.mcap", "--out", "good.mcap"]);
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(
        std::fs::read(d.join("good.mcap")).expect("read"),
        b"a good file"
    );
    assert_eq!(files_in(&d), ["bad.mcap", "good.mcap", "in.mcap"]);
}

#[test]
fn a_failed_run_leaves_no_summary_of_an_earlier_one() {
    let d = tmp("failed");
    let out = d.join("run");
    std::fs::create_dir_all(out.join("trace.mcap")).expect("a folder where the trace goes");
    std::fs::write(out.join("summary.json"), "{}").expect("old summary");
    std::fs::write(out.join("01_G.png"), "old picture").expect("old picture");
    let (code, err) = isoswarm(&d, &["run", "er1_split", "--duration", "1", "--out", "run"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("trace.mcap"), "{err}");
    assert_eq!(files_in(&out), ["trace.mcap"]);
}

#[test]
fn a_scenario_name_cannot_lead_the_default_folder_out_of_out() {
    let d = tmp("name");
    let base = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("models/scenarios/er1_split.toml"),
    )
    .expect("scenario");
    let mut doc: toml::Table = base.parse().expect("toml");
    doc.insert("name".into(), toml::Value::String("../../escaped".into()));
    std::fs::create_dir_all(d.join("work")).expect("work");
    std::fs::write(d.join("work/s.toml"), toml::to_string(&doc).expect("toml")).expect("write");
    let (code, err) = isoswarm(&d.join("work"), &["run", "s.toml", "--duration", "0.5"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(files_in(&d), ["work"]);
    assert_eq!(files_in(&d.join("work")), ["out", "s.toml"]);
    assert_eq!(files_in(&d.join("work/out")), ["_.._escaped"]);
    assert!(d.join("work/out/_.._escaped/summary.json").exists());
}
