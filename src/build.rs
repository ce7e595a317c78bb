//! The physics of this build, as one hash: the sources that decide what a run computes (the
//! engine, the scene, the run loop and its analysis) and the locked dependencies. The report
//! reuses a case's run while its scene and this hash are the same, so that a change of the
//! report's text or charts only redraws.

use std::collections::hash_map::DefaultHasher;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

const PHYSICS: [&str; 5] = ["systems/src", "src/scene", "src/run", "src/analysis", "Cargo.lock"];

fn files(path: &Path, out: &mut Vec<PathBuf>) {
    if path.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path)
            .expect("a source directory")
            .map(|e| e.expect("an entry").path())
            .collect();
        entries.sort();
        for entry in entries {
            files(&entry, out);
        }
    } else {
        out.push(path.to_owned());
    }
}

fn main() {
    let mut hasher = DefaultHasher::new();
    for root in PHYSICS {
        println!("cargo::rerun-if-changed={root}");
        let mut found = Vec::new();
        files(Path::new(root), &mut found);
        for file in found {
            file.to_string_lossy().hash(&mut hasher);
            std::fs::read(&file).expect("a source file").hash(&mut hasher);
        }
    }
    println!("cargo::rustc-env=DROPLET_PHYSICS={:016x}", hasher.finish());
}
