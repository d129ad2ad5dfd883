//! The `--out` directory of `synth`: never a mix of two runs.
//!
//! linksyn's own files there are `results.json`, `journal.jsonl`, `report.html`, `best.png`,
//! `ranking.csv`, a shard's `shard.json` and `shard-problem.toml`, the per-solution drawings `alt-*.{svg,dxf,png,csv}` and leftover temporary
//! files `.NAME.tmpPID`. A directory holding any of them belongs to an earlier run: `synth`
//! refuses it unless `--resume` (continue that run: its journal is kept, the drawings are
//! made again) or `--force` (start over: every one of those files is removed first). Files
//! that are not linksyn's are never touched.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

use crate::{journal, shard_cmd};

/// Whether `name` is a file that `synth` writes.
fn is_ours(name: &str) -> bool {
    let drawing = name.starts_with("alt-")
        && [".svg", ".dxf", ".png", ".csv"]
            .iter()
            .any(|e| name.ends_with(e));
    let temporary = name.starts_with('.') && name.contains(".tmp");
    drawing
        || temporary
        || matches!(
            name,
            "results.json"
                | journal::FILE
                | "report.html"
                | "best.png"
                | "ranking.csv"
                | shard_cmd::SHARD_FILE
                | shard_cmd::PROBLEM_COPY
        )
}

/// linksyn's files in `dir` (none if it does not exist), sorted.
fn our_files(dir: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let entries = match fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(e).with_context(|| format!("cannot read {}", dir.display())),
    };
    let mut out = Vec::new();
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot read {}", dir.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if entry.file_type().is_ok_and(|t| t.is_file()) && is_ours(&name) {
            out.push(entry.path());
        }
    }
    out.sort();
    Ok(out)
}

/// Makes `dir` ready for a run (see the module docs); fails, before anything is written,
/// when it holds another run and neither `resume` nor `force` is given.
pub fn prepare(dir: &Path, resume: bool, force: bool) -> anyhow::Result<()> {
    if dir.exists() && !dir.is_dir() {
        bail!("--out {}: not a directory", dir.display());
    }
    let files = our_files(dir)?;
    let keep_journal = resume && dir.join(journal::FILE).exists();
    if !files.is_empty() && !resume && !force {
        let names: Vec<String> = files
            .iter()
            .take(4)
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        bail!(
            "--out {}: the directory holds an earlier run ({}{}); use --resume to continue it or --force to replace it",
            dir.display(),
            names.join(", "),
            if files.len() > 4 { ", ..." } else { "" }
        );
    }
    for f in &files {
        let is_journal = f.file_name().is_some_and(|n| n == journal::FILE);
        if keep_journal && is_journal {
            continue;
        }
        fs::remove_file(f).with_context(|| format!("cannot remove {}", f.display()))?;
    }
    fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))
}

#[cfg(test)]
mod tests {
    use super::is_ours;

    #[test]
    fn only_linksyn_files_are_ours() {
        for n in [
            "results.json",
            "journal.jsonl",
            "report.html",
            "best.png",
            "alt-22-rank-1-pos-0.svg",
            "alt-22-rank-1-pos-0.dxf",
            ".results.json.tmp123",
        ] {
            assert!(is_ours(n), "{n}");
        }
        for n in [
            "notes.txt",
            "results.json.bak",
            "alt-notes.md",
            "problem.toml",
        ] {
            assert!(!is_ours(n), "{n}");
        }
    }
}
