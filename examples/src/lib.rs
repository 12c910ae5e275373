//! What the examples share.

/// Mesa's Vulkan window-system code prints `XDG_RUNTIME_DIR is invalid or
/// not set` for every device it opens while the variable is unset, though a
/// headless run needs no such folder. This points it at a private folder
/// (`$TMPDIR/lighting-xdg`, mode 0700) when it is unset; call it first in
/// `main`, before any device or thread exists. A set variable is left as it
/// is.
pub fn quiet_mesa() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some() {
        return;
    }
    let dir = std::env::temp_dir().join("lighting-xdg");
    if std::fs::create_dir_all(&dir).is_err() {
        return;
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let _ = std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700));
    }
    std::env::set_var("XDG_RUNTIME_DIR", &dir);
}
