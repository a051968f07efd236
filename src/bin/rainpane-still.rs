//! Renders the mass lattice of a preset (the paper's Figs. 8–10 style) to PNG.
//!
//! cargo run --release --bin rainpane-still -- <preset> [seconds] [out.png] [scale]
//! (or `cargo xtask still <preset> …`)
use rainpane::{lattice_view, sim::Preset};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = args.first().map(String::as_str).unwrap_or("fig9");
    let preset = Preset::from_name(name).ok_or_else(|| format!("unknown preset {name:?}"))?;
    // Seconds: a number, or "-" (or nothing) for the figure's own.
    let seconds: f32 = match args.get(1).map(String::as_str) {
        Some(s) if !s.is_empty() && s != "-" => s.parse()?,
        _ => preset.showcase_seconds(),
    };
    let out = args.get(2).cloned().unwrap_or_else(|| format!("{name}.png"));
    let scale: u32 = args.get(3).map(|s| s.parse()).transpose()?.unwrap_or(2);
    let mut sim = preset.build(1);
    for _ in 0..(seconds * 60.0).round() as usize {
        sim.step(1.0 / 60.0)?;
    }
    let mut rgba = Vec::new();
    lattice_view::mass_rgba(&sim, &mut rgba);
    let img = image::RgbaImage::from_raw(sim.width() as u32, sim.height() as u32, rgba).ok_or("bad image size")?;
    let img = image::imageops::resize(
        &img,
        img.width() * scale,
        img.height() * scale,
        image::imageops::FilterType::Nearest,
    );
    img.save(&out)?;
    eprintln!(
        "{}: {:.1} s, {} running, {} wet points → {out}",
        preset.title(),
        sim.time(),
        sim.running_count(),
        sim.wet_count()
    );
    Ok(())
}
