//! Output files and directories: every file is written whole or not at all (a temporary
//! file beside it, renamed over it), and a directory that holds results is reused only when
//! the caller says so (`--force`).

use anyhow::{Context, Result, bail};
use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// A file that appears at its path only when [`AtomicFile::commit`] renames it there; dropped
/// uncommitted, its temporary file is removed and the path keeps what it held.
pub struct AtomicFile {
    temp: BufWriter<NamedTempFile>,
    path: PathBuf,
}

impl AtomicFile {
    /// Opens a temporary `.<stem>.XXXXXX.<ext>` in the directory of `path`: the same file
    /// system, so the rename is atomic, and the same extension, for writers that pick the
    /// format from it.
    pub fn create(path: &Path) -> Result<Self> {
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => Path::new("."),
        };
        let stem = path.file_stem().map_or_else(|| "output".into(), |s| s.to_string_lossy().into_owned());
        let suffix = path.extension().map_or_else(String::new, |e| format!(".{}", e.to_string_lossy()));
        let prefix = format!(".{stem}.");
        let mut builder = tempfile::Builder::new();
        builder.prefix(&prefix).suffix(&suffix);
        // Readable as File::create makes it (0666 less the umask): a temporary file is private.
        #[cfg(unix)]
        builder.permissions(std::os::unix::fs::PermissionsExt::from_mode(0o666));
        let temp = builder
            .tempfile_in(dir)
            .with_context(|| format!("cannot create a temporary file for {}", path.display()))?;
        Ok(Self { temp: BufWriter::new(temp), path: path.to_owned() })
    }

    /// Where the content is written until the commit, for writers that open files by path.
    pub fn temp_path(&self) -> &Path {
        self.temp.get_ref().path()
    }

    /// Flushes the content to disk and renames it over the target path.
    pub fn commit(self) -> Result<()> {
        let path = self.path;
        let temp = self
            .temp
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {}", path.display()))?;
        temp.as_file().sync_all().with_context(|| format!("cannot write {}", path.display()))?;
        temp.persist(&path)
            .map_err(|e| e.error)
            .with_context(|| format!("cannot write {}", path.display()))?;
        Ok(())
    }
}

impl Write for AtomicFile {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.temp.write(buf)
    }

    fn flush(&mut self) -> io::Result<()> {
        self.temp.flush()
    }
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut file = AtomicFile::create(path)?;
    file.write_all(bytes).with_context(|| format!("cannot write {}", path.display()))?;
    file.commit()
}

/// Writes `path` atomically through `render`, which writes the file at the path it is given.
pub fn render_atomic(path: &Path, render: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let file = AtomicFile::create(path)?;
    render(file.temp_path())?;
    file.commit()
}

/// Checks that `dir` may take new results (the command creates it when it writes). A
/// directory that already holds files is refused unless `force`: yesterday's results are not
/// replaced by accident.
pub fn claim_directory(dir: &Path, force: bool) -> Result<()> {
    if dir.exists() {
        if !dir.is_dir() {
            bail!("output directory {} is a file", dir.display());
        }
        let mut entries = fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))?;
        if !force && entries.next().is_some() {
            bail!(
                "output directory {} already holds results: pass --force to replace them, or choose another --out",
                dir.display()
            );
        }
    }
    Ok(())
}

/// A line above the progress bars of `multi` on a terminal; straight to stderr (a log) when
/// they are hidden.
pub fn note_above(multi: &indicatif::MultiProgress, line: &str) {
    if multi.is_hidden() {
        note(format_args!("{line}"))
    } else {
        multi.suspend(|| note(format_args!("{line}")))
    }
}

/// A progress line on stderr. Losing it (stderr closed) must not stop a long run.
pub fn note(line: std::fmt::Arguments) {
    let _ = writeln!(io::stderr(), "{line}");
}

/// Whether `error` comes from writing to a closed pipe (`droplet ... | head`).
pub fn is_broken_pipe(error: &anyhow::Error) -> bool {
    error
        .chain()
        .any(|e| e.downcast_ref::<io::Error>().is_some_and(|e| e.kind() == io::ErrorKind::BrokenPipe))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_uncommitted_file_leaves_the_old_content_and_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("summary.json");
        write_atomic(&path, b"old").unwrap();
        let mut file = AtomicFile::create(&path).unwrap();
        file.write_all(b"half of the new").unwrap();
        assert!(file.temp_path().extension().is_some_and(|e| e == "json"));
        drop(file);
        assert_eq!(fs::read(&path).unwrap(), b"old");
        assert_eq!(fs::read_dir(dir.path()).unwrap().count(), 1, "the temporary file is removed");
        write_atomic(&path, b"new").unwrap();
        assert_eq!(fs::read(&path).unwrap(), b"new");
    }

    #[cfg(unix)]
    #[test]
    fn a_committed_file_has_the_permissions_of_a_created_one() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let (atomic, plain) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
        write_atomic(&atomic, b"x").unwrap();
        fs::write(&plain, b"x").unwrap();
        let mode = |p: &Path| fs::metadata(p).unwrap().permissions().mode();
        assert_eq!(mode(&atomic), mode(&plain));
    }

    #[test]
    fn a_directory_with_results_needs_force() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("run");
        claim_directory(&out, false).unwrap();
        assert!(!out.exists(), "a check creates nothing");
        fs::create_dir(&out).unwrap();
        claim_directory(&out, false).unwrap();
        write_atomic(&out.join("summary.json"), b"{}").unwrap();
        let err = format!("{:#}", claim_directory(&out, false).unwrap_err());
        assert!(err.contains("--force") && err.contains("already holds results"), "{err}");
        claim_directory(&out, true).unwrap();
        assert!(claim_directory(&out.join("summary.json"), true).is_err());
    }
}
