//! The still binary's sequence (`--frames N --fps F`): N numbered PNGs a
//! fixed step of 1/F s apart, the first being the single still at that
//! time, the water moving between them.

use std::process::Command;

fn still(dir: &std::path::Path, name: &str, extra: &[&str]) {
    let out = dir.join(name);
    let status = Command::new(env!("CARGO_BIN_EXE_rainpane-still"))
        .args([
            "--preset",
            "fig12",
            "--view",
            "cpu",
            "--scene",
            "test",
            "--size",
            "96x72",
            "--seconds",
            "3",
        ])
        .args(extra)
        .arg("--out")
        .arg(&out)
        .status()
        .unwrap();
    assert!(status.success());
}

#[test]
fn a_sequence_of_stills_at_a_fixed_step() {
    let dir = std::env::temp_dir().join(format!("rainpane-still-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    still(&dir, "one.png", &[]);
    still(&dir, "seq.png", &["--frames", "3", "--fps", "10"]);
    let read = |n: &str| image::open(dir.join(n)).unwrap().to_rgba8();
    let frames: Vec<_> = ["seq-0001.png", "seq-0002.png", "seq-0003.png"].map(read).into();
    assert!(!dir.join("seq-0004.png").exists() && !dir.join("seq.png").exists());
    assert_eq!(frames[0], read("one.png"), "the first frame is the still at that time");
    assert_ne!(frames[0], frames[1], "the water moved in a tenth of a second");
    assert_ne!(frames[1], frames[2]);
    let bad = Command::new(env!("CARGO_BIN_EXE_rainpane-still"))
        .args(["--frames", "3", "--fps", "500", "--out"])
        .arg(dir.join("bad.png"))
        .output()
        .unwrap();
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--fps 500"));
    std::fs::remove_dir_all(&dir).unwrap();
}
