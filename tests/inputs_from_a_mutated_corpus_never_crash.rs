//! Fuzzing of every reader of user files: the scenario parser, the shape parser, the trace
//! reader, replay and import. Each target mutates the files of a committed corpus (the
//! shipped scenarios and shapes, `tests/traces/`) and requires an `Ok` or an `Err`, never a
//! panic or an abort: a panic fails the case, and proptest shrinks it and stores its seed in
//! `inputs_from_a_mutated_corpus_never_crash.proptest-regressions` beside this file, which is
//! committed and replayed first on every run; each crash found also gets a named test where
//! the fix is.
//!
//! Each target runs 256 cases by default (seeded, so every run of the test command tries the
//! same inputs); `ISOSWARM_FUZZ_CASES=100000 cargo test --release --test
//! inputs_from_a_mutated_corpus_never_crash` runs as many as you like, and
//! `PROPTEST_RNG_SEED=<n>` another sequence.

use std::path::{Path, PathBuf};

use isoswarm_core::scenario::Scenario;
use isoswarm_core::shapes::Shape;
use isoswarm_trace::import::import_poses;
use isoswarm_trace::read::TraceReader;
use isoswarm_trace::replay::{ReplayOptions, replay};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, RngAlgorithm, RngSeed};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn corpus(folder: &str, ext: &str) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<_> = std::fs::read_dir(root().join(folder))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == ext))
        .collect();
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            (name, std::fs::read(&p).unwrap())
        })
        .collect()
}

fn config() -> Config {
    let cases = std::env::var("ISOSWARM_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(256);
    Config {
        cases,
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource(
            "proptest-regressions",
        ))),
        rng_algorithm: RngAlgorithm::ChaCha,
        // The same inputs on every run unless PROPTEST_RNG_SEED asks for others.
        rng_seed: match Config::default().rng_seed {
            RngSeed::Random => RngSeed::Fixed(7_344_101),
            chosen => chosen,
        },
        ..Config::default()
    }
}

/// Values a user (or a cosmic ray) might put where a number belongs.
const NUMBERS: &[&str] = &[
    "0",
    "-1",
    "3",
    "0.5",
    "1e-300",
    "1e308",
    "-1e308",
    "nan",
    "inf",
    "-inf",
    "99999999999",
    "18446744073709551615",
    "\"x\"",
    "[]",
];

/// One edit of a file: a byte changed, bytes cut out or repeated, the file cut short, or (in
/// text) a number replaced by one of [`NUMBERS`].
#[derive(Debug, Clone)]
enum Edit {
    Flip(prop::sample::Index, u8),
    Cut(prop::sample::Index, u16),
    Repeat(prop::sample::Index, u16),
    Truncate(prop::sample::Index),
    Number(prop::sample::Index, prop::sample::Index),
}

/// Edits of a file; `numbers` weighs number replacements against each kind of byte edit (text
/// files then keep their syntax more often, and so reach the checks behind the parser).
fn edits(numbers: u32) -> impl Strategy<Value = Vec<Edit>> {
    let edit = prop_oneof![
        1 => (any::<prop::sample::Index>(), 1..=255u8).prop_map(|(i, b)| Edit::Flip(i, b)),
        1 => (any::<prop::sample::Index>(), 1..64u16).prop_map(|(i, n)| Edit::Cut(i, n)),
        1 => (any::<prop::sample::Index>(), 1..64u16).prop_map(|(i, n)| Edit::Repeat(i, n)),
        1 => any::<prop::sample::Index>().prop_map(Edit::Truncate),
        numbers => (any::<prop::sample::Index>(), any::<prop::sample::Index>())
            .prop_map(|(i, v)| Edit::Number(i, v)),
    ];
    prop::collection::vec(edit, 1..6)
}

/// Byte ranges of the numbers in `b` (digits with their sign, point and exponent).
fn numbers_in(b: &[u8]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !b[i - 1].is_ascii_alphanumeric()) {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b"._eE+-".contains(&b[j])) {
                j += 1;
            }
            out.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

fn apply(mut b: Vec<u8>, edits: &[Edit]) -> Vec<u8> {
    for e in edits {
        if b.is_empty() {
            break;
        }
        match e {
            Edit::Flip(i, x) => {
                let i = i.index(b.len());
                b[i] ^= x;
            }
            Edit::Cut(i, n) => {
                let i = i.index(b.len());
                let end = (i + *n as usize).min(b.len());
                b.drain(i..end);
            }
            Edit::Repeat(i, n) => {
                let i = i.index(b.len());
                let end = (i + *n as usize).min(b.len());
                let copy = b[i..end].to_vec();
                b.splice(i..i, copy);
            }
            Edit::Truncate(i) => b.truncate(i.index(b.len())),
            Edit::Number(i, v) => {
                let spans = numbers_in(&b);
                if !spans.is_empty() {
                    let (s, end) = spans[i.index(spans.len())];
                    let value = NUMBERS[v.index(NUMBERS.len())].as_bytes().to_vec();
                    b.splice(s..end, value);
                }
            }
        }
    }
    b
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-fuzz-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

#[test]
fn the_scenario_parser_gives_ok_or_an_error_on_any_edit() {
    let files = corpus("models/scenarios", "toml");
    proptest!(config(), |(k in 0..files.len(), e in edits(40))| {
        let (name, text) = &files[k];
        let text = String::from_utf8_lossy(&apply(text.clone(), &e)).into_owned();
        if let Err(err) = Scenario::from_toml_str(&text, name) {
            prop_assert!(!err.to_string().is_empty());
        }
    });
}

#[test]
fn the_shape_parser_gives_ok_or_an_error_on_any_edit() {
    let files = corpus("models/shapes", "toml");
    proptest!(config(), |(k in 0..files.len(), e in edits(40))| {
        let (name, text) = &files[k];
        let text = String::from_utf8_lossy(&apply(text.clone(), &e)).into_owned();
        if let Err(err) = Shape::from_toml_str(&text, name) {
            prop_assert!(!err.to_string().is_empty());
        }
    });
}

#[test]
fn the_trace_reader_and_replay_give_a_report_or_an_error_on_any_edit() {
    let files = corpus("tests/traces", "mcap");
    let traces: Vec<_> = files
        .iter()
        .filter(|(n, _)| !n.starts_with("foreign"))
        .collect();
    let path = scratch("trace.mcap");
    proptest!(config(), |(k in 0..traces.len(), e in edits(1))| {
        let (_, bytes) = traces[k];
        std::fs::write(&path, apply(bytes.clone(), &e)).unwrap();
        if let Ok(mut t) = TraceReader::open(&path) {
            let _ = t.controller_records().count();
        }
        let _ = replay(&path, &ReplayOptions::default());
    });
}

#[test]
fn import_gives_a_trace_or_an_error_on_any_edit() {
    let sample = std::fs::read(root().join("tests/traces/foreign_poses.mcap")).unwrap();
    let scenario = Scenario::builtin("er1_split").unwrap();
    let glyph = isoswarm_run::robot_glyph(&scenario, &isoswarm_world::Er1Params::default());
    let (input, output) = (scratch("foreign.mcap"), scratch("imported.mcap"));
    proptest!(config(), |(e in edits(4))| {
        std::fs::write(&input, apply(sample.clone(), &e)).unwrap();
        if import_poses(&input, None, &scenario, glyph, &output).is_ok() {
            // What import wrote is a trace that reads.
            prop_assert!(TraceReader::open(&output).is_ok());
        }
    });
}
