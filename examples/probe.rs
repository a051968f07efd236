use rainpane::sim::*;
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let preset = Preset::from_name(args.get(1).map(|s| s.as_str()).unwrap_or("fig9")).unwrap();
    let secs: f32 = args
        .get(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(preset.showcase_seconds());
    let mut sim = preset.build(1);
    let steps = (secs * 60.0) as usize;
    for s in 0..steps {
        sim.step(1.0 / 60.0).unwrap();
        if s % 60 == 0 {
            eprintln!(
                "t={:.1} wet={} run={} mass={:.3} fed={:.3} drained={:.3} evap={:.3}",
                sim.time(),
                sim.wet_count(),
                sim.running_count(),
                sim.total_mass(),
                sim.fed_mass(),
                sim.drained_mass(),
                sim.evaporated_mass()
            );
        }
    }
    let (w, h) = (sim.width(), sim.height());
    let mut img = image::GrayImage::new(w as u32, h as u32);
    for j in 0..h {
        for i in 0..w {
            let m = sim.mass(i, j);
            let g = if m > 0.0 {
                (60.0 + 195.0 * (m / 0.2).min(1.0).sqrt()) as u8
            } else {
                0
            };
            img.put_pixel(i as u32, j as u32, image::Luma([g]));
        }
    }
    let img = image::imageops::resize(&img, w as u32 * 3, h as u32 * 3, image::imageops::FilterType::Nearest);
    img.save(format!("/tmp/probe_{}.png", preset.name())).unwrap();
}
