//! The report's cache of cases: beside a case's files, `record.json` holds what its run left
//! in memory (summary, samples, snapshots) and `case.key` the key it was run under: the scene
//! as run and the physics of the build ([`PHYSICS`]). A case whose key matches is read back,
//! not run again; the key is written last, so an interrupted case is never taken as done.

use crate::output::write_atomic;
use crate::run::RunRecord;
use crate::scene::Scene;
use anyhow::{Context, Result};
use std::collections::hash_map::DefaultHasher;
use std::fs;
use std::hash::{Hash, Hasher};
use std::io::BufReader;
use std::path::Path;

/// The hash of the sources that decide a run's results, from the build script.
const PHYSICS: &str = env!("DROPLET_PHYSICS");
const RECORD: &str = "record.json";
const KEY: &str = "case.key";

/// The key of a run of `scene` by this build.
pub fn key(scene: &Scene) -> Result<String> {
    let mut hasher = DefaultHasher::new();
    serde_json::to_string(scene).context("the scene as JSON")?.hash(&mut hasher);
    Ok(format!("{PHYSICS}-{:016x}", hasher.finish()))
}

/// The record a run under `key` left in `dir`; none if there is none, or another key's, or it
/// does not read back (a record of an older format is run again).
pub fn read(dir: &Path, key: &str) -> Option<RunRecord> {
    let stored = fs::read_to_string(dir.join(KEY)).ok()?;
    if stored.trim() != key {
        return None;
    }
    let file = fs::File::open(dir.join(RECORD)).ok()?;
    serde_json::from_reader(BufReader::new(file)).ok()
}

/// Removes the key a run left in `dir`, before another run writes there.
pub fn forget(dir: &Path) -> Result<()> {
    match fs::remove_file(dir.join(KEY)) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("cannot remove {}", dir.join(KEY).display()))
        }
        _ => Ok(()),
    }
}

/// Stores `record` in `dir` under `key`, the key last.
pub fn write(dir: &Path, key: &str, record: &RunRecord) -> Result<()> {
    forget(dir)?;
    let json = serde_json::to_vec(record).context("the case's record as JSON")?;
    write_atomic(&dir.join(RECORD), &json)?;
    write_atomic(&dir.join(KEY), format!("{key}\n").as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::DEFAULT_SCENE;

    #[test]
    fn a_record_reads_back_under_its_key_only() {
        let dir = tempfile::tempdir().unwrap();
        let scene = Scene::parse(DEFAULT_SCENE, &["geometry.spacing=0.0002".into(), "run={steps: 5}".into()])
            .unwrap();
        let record = crate::run::run(&scene, dir.path()).unwrap();
        let key = key(&scene).unwrap();
        assert!(read(dir.path(), &key).is_none(), "nothing stored yet");
        write(dir.path(), &key, &record).unwrap();
        let back = read(dir.path(), &key).expect("the record reads back");
        assert_eq!(back.summary.ending, record.summary.ending);
        assert_eq!(back.samples.len(), record.samples.len());
        assert_eq!(back.samples.last().map(|s| s.r_x), record.samples.last().map(|s| s.r_x));
        let other = Scene::parse(DEFAULT_SCENE, &["geometry.spacing=0.0002".into(), "run={steps: 6}".into()])
            .unwrap();
        assert_ne!(super::key(&other).unwrap(), key, "another scene, another key");
        assert!(read(dir.path(), &super::key(&other).unwrap()).is_none());
    }
}
