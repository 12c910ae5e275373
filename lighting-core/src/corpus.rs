//! The WGSL corpus: every shader text the library hands to a GPU or
//! composes, written to a folder when the environment names one
//! (`LIGHTING_WGSL_CORPUS=target/wgsl-corpus`), so that a second WGSL
//! implementation (Tint, through the `webgpu` npm package: `tools/webgpu`)
//! can check that it accepts all of them. Without the variable nothing is
//! written and the cost is one check of a cached flag.
//!
//! Each text is one file named by a hash of its content, so a text made a
//! thousand times is one file, and runs of different tests share a folder.

use std::path::PathBuf;
use std::sync::OnceLock;

/// The environment variable that names the corpus folder.
pub const CORPUS_ENV: &str = "LIGHTING_WGSL_CORPUS";

fn folder() -> Option<&'static PathBuf> {
    static FOLDER: OnceLock<Option<PathBuf>> = OnceLock::new();
    FOLDER
        .get_or_init(|| {
            let dir = PathBuf::from(std::env::var_os(CORPUS_ENV)?);
            std::fs::create_dir_all(&dir).ok()?;
            Some(dir)
        })
        .as_ref()
}

/// Writes `wgsl` to the corpus folder, if there is one (`kind` starts the
/// file's name: `compute`, `scene`, `compose`, ..). A failure to write is
/// not the caller's: the corpus is a test aid, and misses show as a
/// smaller corpus. The library records what it runs and composes; a test
/// records any other text it wants a second implementation to check.
///
/// ```
/// // Without LIGHTING_WGSL_CORPUS set this writes nothing.
/// lighting_core::corpus::record("example", lighting_core::light::WGSL);
/// ```
pub fn record(kind: &str, wgsl: &str) {
    let Some(dir) = folder() else { return };
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    wgsl.hash(&mut h);
    let path = dir.join(format!("{kind}-{:016x}.wgsl", h.finish()));
    if !path.exists() {
        // Written under a temporary name and renamed: a reader never sees
        // half a file, whatever runs beside it.
        static NEXT: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let tmp = dir.join(format!(
            ".{kind}-{:016x}-{}-{n}.tmp",
            h.finish(),
            std::process::id()
        ));
        if std::fs::write(&tmp, wgsl).is_ok() {
            let _ = std::fs::rename(&tmp, &path);
        }
    }
}
