//! The JSON Schema of experiment files: `gearcrack schema` prints it, docs/experiment.schema.json
//! is the same text, and it describes the fields the loader reads.

use std::path::PathBuf;

#[test]
fn the_schema_in_docs_is_the_one_gearcrack_prints() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_gearcrack"))
        .arg("schema")
        .output()
        .unwrap();
    assert!(o.status.success());
    let printed = String::from_utf8(o.stdout).unwrap();
    let file = std::fs::read_to_string(root.join("docs/experiment.schema.json")).unwrap();
    assert!(
        printed == file,
        "docs/experiment.schema.json is stale: run `cargo run -- schema > docs/experiment.schema.json`"
    );
    let s: serde_json::Value = serde_json::from_str(&printed).unwrap();
    let required: Vec<&str> = s["required"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert!(required.contains(&"title") && required.contains(&"outputs"));
    assert_eq!(s["additionalProperties"], false);
    let kinds = s["properties"]["outputs"]["items"]["allOf"][1]["properties"]["kind"]["enum"]
        .as_array()
        .unwrap();
    assert!(kinds.iter().any(|k| k == "time_signal"));
    let claims = s["properties"]["claims"]["items"]["allOf"][1]["properties"]["kind"]["enum"]
        .as_array()
        .unwrap();
    assert!(claims.iter().any(|k| k == "monotonic"));
    // every field of the repository's experiments is known to the schema (top level and sections)
    for e in std::fs::read_dir(root.join("experiments")).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "yaml") {
            let y: serde_yaml::Value =
                serde_yaml::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
            for (k, v) in y.as_mapping().unwrap() {
                let k = k.as_str().unwrap();
                assert!(
                    s["properties"].get(k).is_some(),
                    "{}: `{k}` not in the schema",
                    p.display()
                );
                if let Some(section) = v.as_mapping()
                    && let Some(r) = s["properties"][k]["anyOf"][0]["$ref"].as_str()
                {
                    let def = &s["$defs"][r.trim_start_matches("#/$defs/")];
                    for (f, _) in section {
                        assert!(
                            def["properties"].get(f.as_str().unwrap()).is_some(),
                            "{}: `{k}.{}` not in the schema",
                            p.display(),
                            f.as_str().unwrap()
                        );
                    }
                }
            }
        }
    }
}
