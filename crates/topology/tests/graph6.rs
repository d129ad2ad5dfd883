//! graph6 against independent references: strings written by networkx (known graphs and
//! every graph of the fixture, whose edge lists are stored separately from their graph6
//! strings; see tools/make_graph_fixtures.py), hand-checked strings, and round trips.

use linksyn_topology::bits::bit;
use linksyn_topology::graph6::{Graph6Error, HEADER, decode, encode};

use linksyn_topology::bits::rows_from_edges as rows_of;

fn complete(n: usize) -> Vec<(usize, usize)> {
    (0..n)
        .flat_map(|a| (a + 1..n).map(move |b| (a, b)))
        .collect()
}

#[test]
fn known_strings() {
    // From the graph6 specification and networkx (`nx.to_graph6_bytes(G, header=False)`).
    let known: Vec<(&str, Vec<u64>)> = vec![
        ("?", vec![]),
        ("@", vec![0]),
        ("A?", vec![0, 0]),
        ("A_", rows_of(2, &[(0, 1)])),
        ("C~", rows_of(4, &complete(4))),
        ("D~{", rows_of(5, &complete(5))),
        (
            "EFz_",
            rows_of(
                6,
                &(0..3)
                    .flat_map(|a| (3..6).map(move |b| (a, b)))
                    .collect::<Vec<_>>(),
            ),
        ),
        // networkx.petersen_graph(): outer 0..5, spokes i–i+5, inner pentagram.
        (
            "IheA@GUAo",
            rows_of(
                10,
                &[
                    (0, 1),
                    (1, 2),
                    (2, 3),
                    (3, 4),
                    (4, 0),
                    (0, 5),
                    (1, 6),
                    (2, 7),
                    (3, 8),
                    (4, 9),
                    (5, 7),
                    (5, 8),
                    (6, 8),
                    (6, 9),
                    (7, 9),
                ],
            ),
        ),
        // The example of the specification (formats.txt): 5 vertices, edges 0-2, 0-4, 1-3, 3-4.
        ("DQc", rows_of(5, &[(0, 2), (0, 4), (1, 3), (3, 4)])),
    ];
    for (s, rows) in known {
        assert_eq!(encode(&rows), s, "encode {rows:?}");
        assert_eq!(decode(s).unwrap(), rows, "decode {s}");
        assert_eq!(
            decode(&format!("{HEADER}{s}")).unwrap(),
            rows,
            "decode with header"
        );
        assert_eq!(
            decode(&format!("{s}\n")).unwrap(),
            rows,
            "decode with newline"
        );
        assert_eq!(
            decode(&format!("{s}\r\n")).unwrap(),
            rows,
            "decode with CRLF"
        );
    }
}

#[test]
fn long_vertex_count() {
    // n = 63 and 64 need '~' and three bytes; K63 begins "~??~~~~" (networkx).
    let k63 = encode(&rows_of(63, &complete(63)));
    assert!(k63.starts_with("~??~~~~~"), "{k63}");
    assert_eq!(k63.len(), 4 + (63 * 62 / 2usize).div_ceil(6));
    let k64 = rows_of(64, &complete(64));
    assert!(encode(&k64).starts_with("~?@?~~~"));
    assert_eq!(decode(&encode(&k64)).unwrap(), k64);
    // The long form is also accepted for small n.
    assert_eq!(decode("~??C~").unwrap(), rows_of(4, &complete(4)));
    // The eight-byte form ("~~") is read, and rejected when too big.
    assert_eq!(decode("~~?????C~").unwrap(), rows_of(4, &complete(4)));
}

#[test]
fn errors_say_what_is_wrong() {
    assert_eq!(decode(""), Err(Graph6Error::Empty));
    assert_eq!(decode("\n"), Err(Graph6Error::Empty));
    assert_eq!(decode(HEADER), Err(Graph6Error::Empty));
    assert_eq!(
        decode("C~ "),
        Err(Graph6Error::BadCharacter { pos: 2, byte: b' ' })
    );
    assert_eq!(
        decode("C>"),
        Err(Graph6Error::BadCharacter { pos: 1, byte: b'>' })
    );
    assert_eq!(
        decode(">>graph6<<C\x7f"),
        Err(Graph6Error::BadCharacter {
            pos: 11,
            byte: 0x7f
        })
    );
    assert_eq!(
        decode("Cé"),
        Err(Graph6Error::BadCharacter { pos: 1, byte: 0xc3 })
    );
    assert_eq!(
        decode("C"),
        Err(Graph6Error::LengthMismatch {
            n: 4,
            expected: 1,
            found: 0
        })
    );
    assert_eq!(
        decode("C~~"),
        Err(Graph6Error::LengthMismatch {
            n: 4,
            expected: 1,
            found: 2
        })
    );
    assert_eq!(
        decode("@?"),
        Err(Graph6Error::LengthMismatch {
            n: 1,
            expected: 0,
            found: 1
        })
    );
    // K4 uses 6 bits exactly; K5 uses 10 of 12, so the last byte has 2 padding bits.
    assert_eq!(decode("D~~"), Err(Graph6Error::NonZeroPadding));
    assert_eq!(decode("D~|"), Err(Graph6Error::NonZeroPadding));
    assert_eq!(decode("~?"), Err(Graph6Error::TruncatedCount));
    assert_eq!(decode("~~???"), Err(Graph6Error::TruncatedCount));
    // n = 65 and the largest three-byte n.
    assert_eq!(decode("~?@@"), Err(Graph6Error::TooManyVertices { n: 65 }));
    assert_eq!(
        decode("~}~~"),
        Err(Graph6Error::TooManyVertices { n: 258047 })
    );
    assert_eq!(
        decode("~~?@????"),
        Err(Graph6Error::TooManyVertices { n: 1 << 24 })
    );
    assert_eq!(decode(":Fa@x^"), Err(Graph6Error::OtherFormat("sparse6")));
    assert_eq!(decode("&C?"), Err(Graph6Error::OtherFormat("digraph6")));
    // The messages are readable.
    let msg = decode("~?@@").unwrap_err().to_string();
    assert!(msg.contains("65") && msg.contains("64"), "{msg}");
    let msg = decode("C").unwrap_err().to_string();
    assert!(
        msg.contains("4 vertices") && msg.contains("1 byte"),
        "{msg}"
    );
}

const DIGITS: &[u8] = b"0123456789abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ@#";

#[test]
fn agrees_with_networkx_on_the_fixture() {
    let text = include_str!("fixtures/graphs.txt");
    let digit = |c: u8| DIGITS.iter().position(|&d| d == c).expect("edge digit");
    let mut count = 0;
    for (k, line) in text.lines().enumerate() {
        if line.starts_with('#') || line.is_empty() {
            continue;
        }
        let f: Vec<&str> = line.split(' ').collect();
        let n: usize = f[2].parse().unwrap();
        let mut edges = Vec::new();
        if f[3] != "-" {
            for p in f[3].as_bytes().chunks(2) {
                edges.push((digit(p[0]), digit(p[1])));
            }
        }
        let rows = rows_of(n, &edges);
        assert_eq!(encode(&rows), f[0], "line {}: encode", k + 1);
        assert_eq!(decode(f[0]).unwrap(), rows, "line {}: decode", k + 1);
        count += 1;
    }
    assert!(count > 4000);
}

#[test]
fn round_trips_on_random_graphs() {
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for _ in 0..5000 {
        let n = (next() % 65) as usize;
        let density = next() % 101;
        let mut rows = vec![0u64; n];
        for a in 0..n {
            for b in a + 1..n {
                if next() % 100 < density {
                    rows[a] |= bit(b);
                    rows[b] |= bit(a);
                }
            }
        }
        let s = encode(&rows);
        assert!(s.bytes().all(|b| (63..=126).contains(&b)));
        assert_eq!(
            s.len(),
            if n <= 62 { 1 } else { 4 } + (n * n.saturating_sub(1) / 2).div_ceil(6)
        );
        assert_eq!(decode(&s).unwrap(), rows, "{s}");
    }
}
