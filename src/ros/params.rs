//! ROS 2 parameter values and YAML params files (`--params-file`):
//!
//! ```yaml
//! flexdyn:                 # the node name, `/ns/name`, `/**` or `**`
//!   ros__parameters:
//!     realtime_factor: 0.5
//!     solver: {step: 1.0e-4}   # nested maps are dotted names: solver.step
//! ```

use std::collections::BTreeMap;
use std::path::Path;

use serde_json::Value;

use crate::error::{Error, Result};

/// A `-p name:=value` value: YAML (`0.5`, `true`, `[1, 2]`), or else the text
/// as a string.
pub fn parse_value(text: &str) -> Value {
    serde_saphyr::from_str(text).unwrap_or_else(|_| Value::String(text.to_string()))
}

/// The parameters of `file` that apply to the node `node_name` / `fqn`:
/// wildcard sections first, then the node's own, later ones overriding.
pub fn read_params_file(
    file: &Path,
    node_name: &str,
    fqn: &str,
) -> Result<BTreeMap<String, Value>> {
    // A regular file of scene size at most (a FIFO or /dev/zero is refused).
    let text = crate::load::read_bounded(file, crate::load::MAX_SCENE_BYTES)
        .map_err(|e| Error::input(file, "--params-file", e.to_string()))?;
    let tree: Value = serde_saphyr::from_str(&text)
        .map_err(|e| Error::input(file, "--params-file", format!("not YAML: {e}")))?;
    let sections = tree
        .as_object()
        .ok_or_else(|| Error::input(file, "--params-file", "expected a map of node names"))?;
    let wildcard = |k: &str| k == "/**" || k == "**";
    let own = |k: &str| {
        k == node_name || k == fqn || k.trim_start_matches('/') == fqn.trim_start_matches('/')
    };
    let mut out = BTreeMap::new();
    for pass_wildcard in [true, false] {
        for (key, section) in sections {
            if (pass_wildcard && !wildcard(key)) || (!pass_wildcard && !own(key)) {
                continue;
            }
            let params = section.get("ros__parameters").ok_or_else(|| {
                Error::input(file, key.as_str(), "expected a `ros__parameters` map")
            })?;
            flatten("", params, &mut out);
        }
    }
    Ok(out)
}

/// Nested maps become dotted names (`solver: {step: x}` → `solver.step`).
fn flatten(prefix: &str, value: &Value, out: &mut BTreeMap<String, Value>) {
    match value.as_object() {
        Some(map) => {
            for (k, v) in map {
                let name = if prefix.is_empty() {
                    k.clone()
                } else {
                    format!("{prefix}.{k}")
                };
                flatten(&name, v, out);
            }
        }
        None => {
            out.insert(prefix.to_string(), value.clone());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn node_section_overrides_wildcard() {
        let dir = std::env::temp_dir().join(format!("flexdyn-params-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("p.yaml");
        std::fs::write(
            &file,
            "/**:\n  ros__parameters:\n    realtime_factor: 2.0\n    publish_rate: 50.0\n\
             /robot/sim:\n  ros__parameters:\n    realtime_factor: 0.5\n    solver: {step: 1.0e-4}\n\
             other:\n  ros__parameters: {publish_rate: 1.0}\n",
        )
        .unwrap();
        let p = read_params_file(&file, "sim", "/robot/sim").unwrap();
        assert_eq!(p["realtime_factor"], Value::from(0.5));
        assert_eq!(p["publish_rate"], Value::from(50.0));
        assert_eq!(p["solver.step"], Value::from(1e-4));
        assert_eq!(parse_value("abc"), Value::from("abc"));
        assert_eq!(parse_value("3"), Value::from(3));
    }
}
