//! A trace cut in half (a run killed before `finish`) yields every controller step of its
//! complete chunks, then one `Truncated` error naming the byte offset, never a panic.

mod trace_support;

use isoswarm_trace::read::{TraceError, TraceEvent, TraceReader};
use trace_support::{record_short_run, temp_path};

#[test]
fn trace_truncated_file_yields_its_complete_chunks() {
    let full = temp_path("full_for_truncation.mcap");
    // Small chunks, so that half the file holds several complete ones.
    let logged = record_short_run(&full, 10.0, 12, 16 * 1024);
    assert!(
        logged.summary.chunks >= 4,
        "{} chunks",
        logged.summary.chunks
    );
    let bytes = std::fs::read(&full).unwrap();
    let cut = temp_path("truncated.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() / 2]).unwrap();

    let mut trace = TraceReader::open(&cut).unwrap();
    assert_eq!(trace.meta().robots, 12);
    let mut steps = 0;
    let mut error = None;
    for e in &mut trace {
        match e {
            Ok(TraceEvent::Controller(r)) => {
                assert_eq!(
                    r.outputs.f.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    logged.outputs[steps]
                        .f
                        .iter()
                        .map(|v| v.to_bits())
                        .collect::<Vec<_>>()
                );
                steps += 1;
            }
            Ok(_) => {}
            Err(e) => {
                assert!(error.is_none(), "only one error: {e}");
                error = Some(e);
            }
        }
    }
    assert!(
        steps > 5 && steps < logged.t.len(),
        "{steps} steps recovered"
    );
    let e = error.expect("a truncation error");
    let msg = e.to_string();
    assert!(matches!(e, TraceError::Truncated { .. }), "{msg}");
    let half = bytes.len() / 2;
    assert!(
        msg.contains("truncated") && msg.contains(&format!("byte {half}")),
        "{msg}"
    );
    assert!(!msg.contains('\n'));
    let tr = trace.truncated().unwrap();
    assert_eq!(tr.offset, half as u64);
    assert!(tr.after.unwrap() > 0.0);
}
