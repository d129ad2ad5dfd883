//! The HTML report in a real browser: headless Chromium opens report.html for the flap-tab,
//! the ranked table and at least one animated mechanism must be there, the animation must
//! advance when played, and the page must record no script error. A screenshot is kept in
//! the test's output directory. Skipped, with a message, where Chromium is missing on a
//! developer's machine; never skipped in CI (`CI` set), where `.ci/run` installs it.

use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium() -> Option<PathBuf> {
    [
        "/usr/bin/chromium",
        "/usr/bin/chromium-browser",
        "/usr/bin/google-chrome",
    ]
    .iter()
    .map(PathBuf::from)
    .find(|p| p.exists())
}

fn headless(browser: &Path, profile: &Path) -> Command {
    let mut c = Command::new(browser);
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
    ])
    .arg(format!("--user-data-dir={}", profile.display()));
    c
}

#[test]
fn flap_tab_report_in_headless_chromium() {
    let Some(browser) = chromium() else {
        if std::env::var_os("CI").is_some() {
            panic!("Chromium is required in CI (.ci/run installs Debian's chromium package)");
        }
        eprintln!("skipped: Chromium not found (apt-get install chromium to run this test)");
        return;
    };
    let dir = std::env::temp_dir().join(format!("linksyn-chromium-{}", std::process::id()));
    let out = dir.join("flap-tab");
    let problem = format!(
        "{}/../../examples/flap-tab.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let run = Command::new(env!("CARGO_BIN_EXE_linksyn"))
        // The first 30 occurrences hold the first decomposable ones (22 and 23).
        .args([
            "synth",
            &problem,
            "--limit",
            "30",
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let report = out.join("report.html");
    let url = format!("file://{}#autoplay", report.display());
    let dom = headless(&browser, &dir.join("profile-dom"))
        .args(["--virtual-time-budget=3000", "--dump-dom", &url])
        .output()
        .unwrap();
    assert!(
        dom.status.success(),
        "chromium failed: {}",
        String::from_utf8_lossy(&dom.stderr)
    );
    let html = String::from_utf8_lossy(&dom.stdout);
    assert!(
        html.contains("<table id=\"alternatives\""),
        "the ranked table"
    );
    assert!(
        html.contains("<svg class=\"mechanism-animation\""),
        "an animated mechanism"
    );
    let body = html
        .find("<body")
        .map(|i| &html[i..i + html[i..].find('>').unwrap_or(0)])
        .unwrap_or("");
    assert!(
        !body.contains("data-js-errors"),
        "the page recorded a script error: {body}"
    );
    // Every animation initialised, and at least one advanced past its first frame.
    let figures: Vec<&str> = html
        .match_indices("<figure class=\"animation\"")
        .map(|(i, _)| &html[i..i + 200])
        .collect();
    assert!(!figures.is_empty());
    assert!(
        figures.iter().all(|f| f.contains("data-ready=")),
        "every animation set up"
    );
    assert!(
        figures
            .iter()
            .any(|f| f.contains("data-frame=") && !f.contains("data-frame=\"0\"")),
        "the animation advances when played"
    );
    let shot = out.join("report-screenshot.png");
    let s = headless(&browser, &dir.join("profile-shot"))
        .args(["--window-size=1280,2400"])
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", report.display()))
        .output()
        .unwrap();
    assert!(s.status.success());
    let png = std::fs::read(&shot).expect("screenshot written");
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    eprintln!("screenshot kept at {}", shot.display());
}
