//! ParaView files: each snapshot as a VTK XML PolyData file (`snapshot_t<time>.vtp`, one
//! vertex per particle, arrays base64-encoded binary) and `snapshots.pvd`, the collection
//! that lists them with their simulated times.
//!
//! Written here, not through the `vtkio` crate: its release 0.6.3 (2021) brings nom 3, syn 1
//! and base64 0.13 beside the versions this build has, its newest is a release candidate
//! (0.7.0-rc2) whose default features build liblzma from C, and what a point cloud needs
//! (points, point arrays, vertices, a collection) is the hundred lines below.

use super::sampling::{ParticleState, Snapshot};
use crate::output::{AtomicFile, write_atomic};
use anyhow::{Context, Result};
// Standard base64 (RFC 4648, with padding), as VTK's reader decodes it.
use base64::{Engine as _, engine::general_purpose::STANDARD as BASE64};
use glam::DVec2;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The collection file of a run's VTK files.
pub(super) const COLLECTION: &str = "snapshots.pvd";

/// The VTK files written so far and the collection that lists them; the collection is
/// rewritten after each file, so a run stopped by any cause leaves one that opens.
pub(super) struct Collection {
    dir: PathBuf,
    /// (simulated time in s, file name), in the order written.
    entries: Vec<(f64, String)>,
}

impl Collection {
    pub(super) fn new(dir: &Path) -> Self {
        Self { dir: dir.to_owned(), entries: Vec::new() }
    }

    /// Writes `snapshot` as `name` (a `.vtp` beside the collection) and lists it; kappa R uses
    /// the scene's `radius` (m). A name written before (two equal snapshot times) is replaced.
    pub(super) fn add(&mut self, snapshot: &Snapshot, radius: f64, name: &str) -> Result<()> {
        let path = self.dir.join(name);
        let mut file = AtomicFile::create(&path)?;
        file.write_all(poly_data(snapshot, radius).as_bytes())
            .with_context(|| format!("cannot write {}", path.display()))?;
        file.commit()?;
        self.entries.retain(|(_, n)| n != name);
        self.entries.push((snapshot.time, name.to_owned()));
        write_atomic(&self.dir.join(COLLECTION), collection(&self.entries).as_bytes())
    }
}

/// The `.pvd` text: one `DataSet` per file with its time, in shortest round-trip form.
fn collection(entries: &[(f64, String)]) -> String {
    let mut xml = String::from(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n  <Collection>\n",
    );
    for (time, file) in entries {
        // File names are ours (snapshot_t<digits>.vtp): nothing to escape.
        let _ = writeln!(xml, "    <DataSet timestep=\"{time}\" part=\"0\" file=\"{file}\"/>");
    }
    xml.push_str("  </Collection>\n</VTKFile>\n");
    xml
}

/// The `.vtp` text of a snapshot: points (z = 0), the point arrays, one vertex cell per
/// particle so that ParaView draws them. Vectors have three components (z = 0), as ParaView's
/// glyphs and magnitudes expect.
fn poly_data(snapshot: &Snapshot, radius: f64) -> String {
    let p = &snapshot.particles;
    let n = p.len();
    let vector = |f: fn(&ParticleState) -> DVec2| float64(p.iter().map(f).flat_map(|v| [v.x, v.y, 0.0]));
    let scalar = |f: fn(&ParticleState) -> f64| float64(p.iter().map(f));
    let mut xml = format!(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PolyData>\n    <Piece NumberOfPoints=\"{n}\" NumberOfVerts=\"{n}\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n      <PointData Scalars=\"density\" Vectors=\"velocity\">\n"
    );
    let arrays: [(&str, &str, usize, Vec<u8>); 10] = [
        ("velocity", "Float64", 3, vector(|q| q.v)),
        ("mass", "Float64", 1, scalar(|q| q.mass)),
        ("density", "Float64", 1, scalar(|q| q.density)),
        ("pressure", "Float64", 1, scalar(|q| q.pressure)),
        ("div_r", "Float64", 1, scalar(|q| q.div_r)),
        ("surface", "UInt8", 1, p.iter().map(|q| u8::from(q.surface)).collect()),
        ("normal", "Float64", 3, vector(|q| q.normal)),
        ("curvature", "Float64", 1, scalar(|q| q.curvature)),
        // 0 off the surface, where the curvature (Eq. 29) is not defined and the CSV holds 0.
        (
            "kappa_R",
            "Float64",
            1,
            float64(p.iter().map(|q| if q.surface { q.curvature * radius } else { 0.0 })),
        ),
        ("drop", "Int64", 1, int64(p.iter().map(|q| q.drop as i64))),
    ];
    for (name, kind, components, bytes) in &arrays {
        data_array(&mut xml, kind, Some(name), *components, bytes);
    }
    xml.push_str("      </PointData>\n      <Points>\n");
    data_array(&mut xml, "Float64", None, 3, &vector(|q| q.x));
    xml.push_str("      </Points>\n      <Verts>\n");
    data_array(&mut xml, "Int64", Some("connectivity"), 1, &int64(0..n as i64));
    data_array(&mut xml, "Int64", Some("offsets"), 1, &int64(1..=n as i64));
    xml.push_str("      </Verts>\n    </Piece>\n  </PolyData>\n</VTKFile>\n");
    xml
}

fn float64(values: impl Iterator<Item = f64>) -> Vec<u8> {
    values.flat_map(f64::to_le_bytes).collect()
}

fn int64(values: impl Iterator<Item = i64>) -> Vec<u8> {
    values.flat_map(i64::to_le_bytes).collect()
}

/// One `DataArray` in VTK's inline binary form: base64 of the byte count (UInt64, the
/// file's header_type) followed by the bytes, as one stream.
fn data_array(xml: &mut String, kind: &str, name: Option<&str>, components: usize, bytes: &[u8]) {
    let name = name.map_or(String::new(), |n| format!(" Name=\"{n}\""));
    let mut payload = (bytes.len() as u64).to_le_bytes().to_vec();
    payload.extend_from_slice(bytes);
    let _ = writeln!(
        xml,
        "        <DataArray type=\"{kind}\"{name} NumberOfComponents=\"{components}\" format=\"binary\">{}</DataArray>",
        BASE64.encode(&payload)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn collection_lists_each_file_once_with_its_simulated_time() {
        let dir = tempfile::tempdir().unwrap();
        let particle = ParticleState {
            x: DVec2::new(1e-3, 0.0),
            v: DVec2::ZERO,
            mass: 1e-5,
            density: 1000.0,
            pressure: 0.0,
            div_r: 1.0,
            surface: true,
            normal: DVec2::NEG_X,
            curvature: 1e3,
            drop: 0,
        };
        let mut files = Collection::new(dir.path());
        for time in [0.0, 1.5e-5, 2.5e-5] {
            let name = if time == 0.0 { "snapshot_t0.000000.vtp" } else { "snapshot_t0.000015.vtp" };
            files.add(&Snapshot { time, particles: vec![particle] }, 1e-3, name).unwrap();
        }
        let xml = std::fs::read_to_string(dir.path().join(COLLECTION)).unwrap();
        assert_eq!(xml.matches("<DataSet ").count(), 2, "{xml}");
        assert!(
            xml.contains("<DataSet timestep=\"0\" part=\"0\" file=\"snapshot_t0.000000.vtp\"/>"),
            "{xml}"
        );
        assert!(
            xml.contains("<DataSet timestep=\"0.000025\" part=\"0\" file=\"snapshot_t0.000015.vtp\"/>"),
            "{xml}"
        );
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 3, "no temporary file is left");
    }
}
