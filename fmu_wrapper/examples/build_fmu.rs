//! Packages an FMU: `cargo run -p isoswarm-fmu --example build_fmu -- controller 3 20 out.fmu`
//! (model `controller` or `swarm`, FMI version 2 or 3, robot count, output path).

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() != 4 {
        eprintln!("usage: build_fmu controller|swarm 2|3 ROBOTS OUT.fmu");
        std::process::exit(2);
    }
    let model = isoswarm_fmu::ModelKind::parse(&args[0])?;
    let version: u32 = args[1].parse()?;
    let robots: usize = args[2].parse()?;
    let out = std::path::Path::new(&args[3]);
    isoswarm_fmu::build_fmu(model, version, robots, out)?;
    println!("wrote {}", out.display());
    Ok(())
}
