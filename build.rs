//! The texts compiled into the page, without what only a reader of the source needs: the
//! shaders without their `//` comments and indentation, the figures' JSON without its
//! indentation. Every byte compiled in counts against the page's budget of 1 MB (README.md,
//! "Page size and speed"); the comments and indentation cost it about 0.8 kB gzip-compressed.

use std::env;
use std::fs;
use std::path::Path;

fn main() {
    let out = env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    for shader in ["capsule.wgsl", "cspace.wgsl"] {
        let path = Path::new("shaders").join(shader);
        let code = lines(&path, |line| line.split("//").next().unwrap_or("").trim());
        fs::write(Path::new(&out).join(shader), code).expect("OUT_DIR is writable");
    }
    // JSON holds no raw line break inside a string, so each line may lose its indentation.
    let figures = Path::new("src/web/figures.json");
    let json = lines(figures, str::trim);
    fs::write(Path::new(&out).join("figures.json"), json).expect("OUT_DIR is writable");
}

/// The lines of the file at `path`, each as `keep` leaves it, the empty ones dropped; cargo is
/// told to build again when the file changes.
fn lines(path: &Path, keep: impl Fn(&str) -> &str) -> String {
    println!("cargo::rerun-if-changed={}", path.display());
    let text = fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let kept: Vec<&str> = text.lines().map(keep).filter(|l| !l.is_empty()).collect();
    kept.join("\n")
}
