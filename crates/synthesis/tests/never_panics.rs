//! The loader returns an error (or a problem), never panics, on damaged files: every line
//! of the examples deleted or duplicated, and every prefix of them.

use std::path::Path;

fn sources() -> Vec<String> {
    ["flap-tab.toml", "fourbar-v1.toml"]
        .iter()
        .map(|f| {
            let p = Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../examples")
                .join(f);
            std::fs::read_to_string(p).unwrap()
        })
        .collect()
}

#[test]
fn damaged_files_give_errors_not_panics() {
    for src in sources() {
        let lines: Vec<&str> = src.lines().collect();
        for i in 0..lines.len() {
            let mut del = lines.clone();
            del.remove(i);
            let _ = linksyn_synthesis::parse(&del.join("\n"), "x.toml");
            let mut dup = lines.clone();
            dup.insert(i, lines[i]);
            let _ = linksyn_synthesis::parse(&dup.join("\n"), "x.toml");
        }
        for (cut, _) in src.char_indices() {
            if let Err(e) = linksyn_synthesis::parse(&src[..cut], "x.toml") {
                assert!(e.line() >= 1, "{e}");
            }
        }
    }
}
