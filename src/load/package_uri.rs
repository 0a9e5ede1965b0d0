//! Paths into an installed ROS 2 package: `package://PKG/REL` (the URDF and
//! RViz convention) and `$(find-pkg-share PKG)/REL` (the launch
//! substitution, when it reaches a scene unexpanded) both name
//! `<prefix>/share/PKG/REL`, where `<prefix>` is the first entry of
//! `AMENT_PREFIX_PATH` whose ament resource index has the marker
//! `share/ament_index/resource_index/packages/PKG`, as
//! `ament_index_python.get_package_share_directory` finds it.
//!
//! Every other path is returned unchanged.

use std::path::{Path, PathBuf};

/// Why a package path does not resolve.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PackageUriError {
    #[error("{text}: expected a package name after the prefix")]
    NoPackageName { text: String },
    #[error(
        "{text}: package `{package}` not found ({searched}; source the workspace's \
         install/setup.bash)"
    )]
    NotInstalled {
        text: String,
        package: String,
        /// What was searched: the prefixes, or that none are set.
        searched: String,
    },
}

/// `path` with a package prefix replaced by the package's share directory
/// found through the `AMENT_PREFIX_PATH` environment variable; an error
/// when the path names a package that is not installed there.
pub fn resolve(path: &Path) -> Result<PathBuf, PackageUriError> {
    let prefixes = std::env::var("AMENT_PREFIX_PATH").unwrap_or_default();
    resolve_with(path, &prefixes)
}

/// [`resolve`] against the colon-separated install prefixes `prefixes`.
pub fn resolve_with(path: &Path, prefixes: &str) -> Result<PathBuf, PackageUriError> {
    let Some(text) = path.to_str() else {
        return Ok(path.to_path_buf());
    };
    let Some((package, rest)) = split(text) else {
        return Ok(path.to_path_buf());
    };
    if package.is_empty() || package.contains(['/', '\\']) || package == "." || package == ".." {
        return Err(PackageUriError::NoPackageName { text: text.into() });
    }
    let share = share_directory(package, prefixes).ok_or_else(|| {
        let searched = if prefixes.is_empty() {
            "AMENT_PREFIX_PATH is not set".to_string()
        } else {
            format!("not in the ament index of AMENT_PREFIX_PATH={prefixes}")
        };
        PackageUriError::NotInstalled {
            text: text.into(),
            package: package.into(),
            searched,
        }
    })?;
    Ok(if rest.is_empty() {
        share
    } else {
        share.join(rest)
    })
}

/// `(package, path below its share directory)` of a package path.
fn split(text: &str) -> Option<(&str, &str)> {
    if let Some(rest) = text.strip_prefix("package://") {
        return Some(rest.split_once('/').unwrap_or((rest, "")));
    }
    let rest = text.strip_prefix("$(find-pkg-share")?;
    let (inside, after) = rest.split_once(')')?;
    let package = inside.trim();
    // `$(find-pkg-share` must be followed by white space before the name.
    if package.is_empty() || !inside.starts_with(char::is_whitespace) {
        return None;
    }
    Some((package, after.trim_start_matches('/')))
}

/// `<prefix>/share/<package>` of the first prefix whose resource index marks `package`.
fn share_directory(package: &str, prefixes: &str) -> Option<PathBuf> {
    prefixes
        .split(':')
        .filter(|p| !p.is_empty())
        .map(Path::new)
        .find(|prefix| {
            prefix
                .join("share/ament_index/resource_index/packages")
                .join(package)
                .is_file()
        })
        .map(|prefix| prefix.join("share").join(package))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An install prefix with the ament marker of `package`, in a fresh
    /// temporary directory.
    fn prefix_with(name: &str, package: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("flexdyn-package-uri-{}-{name}", std::process::id()));
        let index = dir.join("share/ament_index/resource_index/packages");
        std::fs::create_dir_all(&index).unwrap();
        std::fs::write(index.join(package), "").unwrap();
        dir
    }

    #[test]
    fn other_paths_are_unchanged() {
        for p in [
            "scene.yaml",
            "/abs/scene.yaml",
            "../package/x.yaml",
            "$(env HOME)/x",
        ] {
            assert_eq!(resolve_with(Path::new(p), "").unwrap(), PathBuf::from(p));
        }
    }

    #[test]
    fn both_forms_resolve_to_the_first_prefix_that_has_the_marker() {
        let without = prefix_with("without", "other");
        let with = prefix_with("with", "flexdyn");
        let later = prefix_with("later", "flexdyn");
        let prefixes = format!(
            "{}:{}:{}",
            without.display(),
            with.display(),
            later.display()
        );
        let expected = with.join("share/flexdyn/config/scenes/a.yaml");
        for p in [
            "package://flexdyn/config/scenes/a.yaml",
            "$(find-pkg-share flexdyn)/config/scenes/a.yaml",
            "$(find-pkg-share  flexdyn )config/scenes/a.yaml",
        ] {
            assert_eq!(
                resolve_with(Path::new(p), &prefixes).unwrap(),
                expected,
                "{p}"
            );
        }
        assert_eq!(
            resolve_with(Path::new("package://flexdyn"), &prefixes).unwrap(),
            with.join("share/flexdyn")
        );
        for d in [without, with, later] {
            std::fs::remove_dir_all(d).unwrap();
        }
    }

    #[test]
    fn a_missing_package_is_an_error_naming_it_and_the_search_path() {
        let other = prefix_with("missing", "other");
        let prefixes = other.display().to_string();
        let e = resolve_with(Path::new("package://flexdyn/x.yaml"), &prefixes)
            .unwrap_err()
            .to_string();
        assert!(e.contains("package `flexdyn` not found"), "{e}");
        assert!(e.contains(&prefixes), "{e}");
        let e = resolve_with(Path::new("package://flexdyn/x.yaml"), "")
            .unwrap_err()
            .to_string();
        assert!(e.contains("AMENT_PREFIX_PATH is not set"), "{e}");
        let e = resolve_with(Path::new("package:///x.yaml"), &prefixes)
            .unwrap_err()
            .to_string();
        assert!(e.contains("expected a package name"), "{e}");
        std::fs::remove_dir_all(other).unwrap();
    }
}
