//! Number synthesis speed on the flap-tab: the paper's settings (8 links, limit 100), the
//! whole 8-link search, and the 10-link atlas with and without the limit.
//! Run with `cargo bench -p linksyn-synthesis --bench number_synthesis`.

use linksyn_synthesis::number_synthesis::{SearchSettings, search};
use linksyn_synthesis::{InitialGraph, Problem, parse};

fn main() {
    divan::main();
}

fn flap_tab(max_links: usize) -> Problem {
    let text = include_str!("../../../examples/flap-tab.toml");
    let text = text.replace("max_links = 8 ", &format!("max_links = {max_links} "));
    parse(&text, "flap-tab.toml").unwrap().0
}

fn run(max_links: usize, limit: Option<usize>) -> usize {
    let p = flap_tab(max_links);
    let ini = InitialGraph::new(&p);
    let mut s = SearchSettings::from_problem(&p);
    s.max_occurrences = limit;
    search(&ini, &s).unwrap().occurrences.len()
}

#[divan::bench(sample_count = 20)]
fn flap_tab_8_links_limit_100() -> usize {
    run(8, Some(100))
}

#[divan::bench(sample_count = 20)]
fn flap_tab_8_links_no_limit() -> usize {
    run(8, None)
}

#[divan::bench(sample_count = 10)]
fn flap_tab_10_links_limit_100() -> usize {
    run(10, Some(100))
}

#[divan::bench(sample_count = 5)]
fn flap_tab_10_links_no_limit() -> usize {
    run(10, None)
}
