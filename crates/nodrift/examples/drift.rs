//! The seed's drift experiment: prints the seed's table for every strategy.
//!
//! ```text
//! cargo run --release -p nodrift --example drift -- --frames 10000000 [--json]
//!     [--scale 1.7 | --scale 1.3,0.7,2.1] [--angle 0.02] [--axis 1,2,3]
//!     [--source fresh|fresh_f64|incremental] [--grid 0.0009765625] [--mantissa-bits 10]
//! ```
//!
//! With `--json` stdout holds one JSON object (timing goes to stderr):
//! `{"frames": N, "strategies": [{"strategy": "naive", "max_scale_error": ..,
//! "max_orthogonality_error": .., "table": [{"rate": 1e-05, "frame": .., "seconds_at_60hz": ..}, ..]}, ..]}`.

use std::fmt::Write as _;
use std::process::ExitCode;
use std::time::Instant;

use nodrift::drift::{
    Params, RotationSource, SEED_TABLE, Simulator, StrategyResult, human_duration,
};
use nodrift::glam::Vec3;

const USAGE: &str = "usage: drift [--frames N] [--json] [--scale S | --scale X,Y,Z] [--angle RAD] [--axis X,Y,Z] [--source fresh|fresh_f64|incremental] [--grid G] [--mantissa-bits B]";

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("drift: {e}\n{USAGE}");
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<(), String> {
    let mut frames: u64 = 1_000_000;
    let mut json = false;
    let mut params = Params::default();
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{arg} needs a value"));
        match arg.as_str() {
            "--frames" => frames = parse(&value()?)?,
            "--json" => json = true,
            "--scale" => params.scale = parse_vec3(&value()?, true)?,
            "--angle" => params.angle_per_frame = parse(&value()?)?,
            "--axis" => params.axis = parse_vec3(&value()?, false)?,
            "--source" => {
                params.source = value()?
                    .parse::<RotationSource>()
                    .map_err(|e| e.to_string())?;
            }
            "--grid" => params.quantize_grid = parse(&value()?)?,
            "--mantissa-bits" => params.mantissa_bits = Some(parse(&value()?)?),
            "-h" | "--help" => {
                println!("{USAGE}");
                return Ok(());
            }
            other => return Err(format!("unknown argument {other:?}")),
        }
    }

    let mut sim = Simulator::new(params).map_err(|e| e.to_string())?;
    let start = Instant::now();
    sim.step(frames);
    let secs = start.elapsed().as_secs_f64();
    let timing = format!(
        "{frames} frames x 5 strategies in {secs:.3} s: {:.3e} frames/s",
        frames as f64 / secs.max(1e-9)
    );

    if json {
        println!("{}", to_json(frames, sim.strategy_results()));
        eprintln!("{timing}");
        return Ok(());
    }
    let p = sim.params();
    println!(
        "{frames} frames; scale {}, {} rad/frame about {}, source {}, grid {}, mantissa bits {}",
        p.scale,
        p.angle_per_frame,
        p.axis,
        p.source,
        p.quantize_grid,
        p.mantissa_bits
            .map_or("23 (f32)".to_owned(), |b| b.to_string())
    );
    for r in sim.strategy_results() {
        println!(
            "\n{}: max scale error {:e}, max matrix scale error {:e}, max orthogonality error {:e}",
            r.strategy, r.max_scale_error, r.max_matrix_scale_error, r.max_orthogonality_error
        );
        println!("Rate\tFrame\tTime (at 60 Hz)\tThe seed's naive path");
        for (row, seed) in r.table().iter().zip(SEED_TABLE) {
            let seed = format!("{}\t{}", seed.frame, seed.time);
            match (row.frame, row.seconds_at_60hz) {
                (Some(f), Some(s)) => {
                    println!("{:.5}\t{f}\t{}\t{seed}", row.rate, human_duration(s));
                }
                _ => println!("{:.5}\t-\tnot reached\t{seed}", row.rate),
            }
        }
    }
    println!("\n{timing}");
    Ok(())
}

fn to_json(frames: u64, results: &[StrategyResult]) -> String {
    let mut out = format!("{{\"frames\": {frames}, \"strategies\": [");
    for (i, r) in results.iter().enumerate() {
        let sep = if i == 0 { "" } else { ", " };
        let _ = write!(
            out,
            "{sep}{{\"strategy\": \"{}\", \"max_scale_error\": {}, \"max_orthogonality_error\": {}, \"table\": [",
            r.strategy,
            json_f64(r.max_scale_error),
            json_f64(r.max_orthogonality_error)
        );
        for (j, row) in r.table().iter().enumerate() {
            let sep = if j == 0 { "" } else { ", " };
            let frame = row.frame.map_or("null".to_owned(), |f| f.to_string());
            let secs = row.seconds_at_60hz.map_or("null".to_owned(), json_f64);
            let _ = write!(
                out,
                "{sep}{{\"rate\": {}, \"frame\": {frame}, \"seconds_at_60hz\": {secs}}}",
                json_f64(row.rate)
            );
        }
        out.push_str("]}");
    }
    out.push_str("]}");
    out
}

/// A JSON number: Rust's shortest round-trip form, with an exponent as JSON spells it
/// (`1e-5` prints as `1e-5`, `0.0` as `0.0`); non-finite values become `null`.
fn json_f64(x: f64) -> String {
    if x.is_finite() {
        format!("{x:?}")
    } else {
        "null".to_owned()
    }
}

fn parse<T: std::str::FromStr>(s: &str) -> Result<T, String> {
    s.trim().parse().map_err(|_| format!("cannot parse {s:?}"))
}

fn parse_vec3(s: &str, allow_splat: bool) -> Result<Vec3, String> {
    let parts: Vec<f32> = s.split(',').map(parse).collect::<Result<_, _>>()?;
    match parts[..] {
        [v] if allow_splat => Ok(Vec3::splat(v)),
        [x, y, z] => Ok(Vec3::new(x, y, z)),
        _ => Err(format!(
            "expected {}X,Y,Z, got {s:?}",
            if allow_splat { "S or " } else { "" }
        )),
    }
}
