//! The `isoswarm` command line.
fn main() {
    println!("isoswarm");
}
