//! Outputs that appear whole or not at all: [`isoswarm_core::output`], re-exported here for
//! the trace's own writers and for the command line.

pub use isoswarm_core::output::*;
