//! DXF export of a sized mechanism: one precision position with a layer per body, or every
//! position in one file with a layer per position.
//!
//! Written by hand, as ASCII DXF R2000 (AC1015): the oldest version with a drawing-units
//! header variable (`$INSUNITS`, from the problem's units), read by every current CAD
//! program. The `dxf` crate writes R2000 too, but brings a dozen dependencies (image,
//! chrono, uuid, …) and random GUIDs into a file that must be byte-stable; the little this
//! file needs is a page of group codes. Sections: HEADER (version, handle seed, units,
//! extents), CLASSES (empty), TABLES (the line types, layers, the standard text style, the
//! ACAD application, the standard dimension style, the model and paper space block
//! records), BLOCKS (model and paper space), ENTITIES, OBJECTS (the root dictionary).
//! Every record has its handle and its owner, so that a reader's audit finds nothing to
//! fix (the CI opens the files with ezdxf and audits them).
//!
//! Per body (a layer each, distinct colours): a LINE per edge of the convex hull of its
//! nodes (a single LINE for a bar), a POINT at a guided point and a TEXT with the link's
//! name at its centre. Per joint, a CIRCLE of radius 2 % of the mechanism's size (the
//! diagonal of its bounding box) and a TEXT with the joint's name, on the ground's layer for
//! a ground pivot, else on the layer of the joint's first body. The ground body gets no
//! lines: it is the frame, drawn by its pivots. A slider adds its guide (a LINE on the
//! guide's layer) and its block (four LINEs on the block's layer, the rectangle of
//! `crate::slider`). Coordinates are the results' own, in
//! problem units, at full precision.

use std::collections::HashMap;
use std::fmt::Write;

use linksyn_synthesis::results::{BodyOut, Role, Solution};

use crate::sketch::convex_hull;
use crate::slider::sliders;

/// The layer name of a body: `L<id>` and `_<name>` when it has a name (the ground's name is
/// `ground` when it has none), characters other than ASCII letters, digits, `-` and `_`
/// replaced by `_`.
pub fn layer_name(body: &BodyOut) -> String {
    let name = match (&body.name, body.role) {
        (Some(n), _) => Some(n.as_str()),
        (None, Role::Ground) => Some("ground"),
        _ => None,
    };
    let raw = match name {
        Some(n) => format!("L{}_{n}", body.id),
        None => format!("L{}", body.id),
    };
    raw.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A coordinate at full precision, always with a decimal point.
fn real(x: f64) -> String {
    let s = format!("{x}");
    if s.contains('.') || s.contains('e') || s.contains("inf") || s.contains("NaN") {
        s
    } else {
        format!("{s}.0")
    }
}

/// `$INSUNITS` of a unit name: the DXF code (0 unitless when the name is not one of them).
pub fn insunits(units: &str) -> u32 {
    match units.trim().to_ascii_lowercase().as_str() {
        "in" | "inch" | "inches" => 1,
        "ft" | "foot" | "feet" => 2,
        "mi" | "mile" | "miles" => 3,
        "mm" | "millimetre" | "millimeter" | "millimetres" | "millimeters" => 4,
        "cm" | "centimetre" | "centimeter" | "centimetres" | "centimeters" => 5,
        "m" | "metre" | "meter" | "metres" | "meters" => 6,
        "km" | "kilometre" | "kilometer" | "kilometres" | "kilometers" => 7,
        "µm" | "um" | "micron" | "microns" => 13,
        _ => 0,
    }
}

/// ACI colours that tell layers apart on a white or a black background: red, green, blue,
/// magenta, cyan, orange, dark green, purple, brown, olive (the ground is 7, black/white).
const PALETTE: [u32; 10] = [1, 3, 5, 6, 4, 30, 94, 200, 34, 52];

/// A DXF document being written: group code pairs and the next free handle.
struct Doc {
    out: String,
    next: u32,
}

impl Doc {
    fn pair(&mut self, code: i32, value: &str) {
        let _ = writeln!(self.out, "{code:>3}\n{value}");
    }

    fn pairs(&mut self, list: &[(i32, &str)]) {
        for (c, v) in list {
            self.pair(*c, v);
        }
    }

    fn handle(&mut self) -> String {
        self.next += 1;
        format!("{:X}", self.next - 1)
    }

    fn point(&mut self, base: i32, p: [f64; 2]) {
        self.pair(base, &real(p[0]));
        self.pair(base + 10, &real(p[1]));
        self.pair(base + 20, "0.0");
    }

    /// The common start of a graphical entity of model space `owner`.
    fn entity(&mut self, kind: &str, owner: &str, layer: &str, subclass: &str) {
        let h = self.handle();
        self.pairs(&[
            (0, kind),
            (5, &h),
            (330, owner),
            (100, "AcDbEntity"),
            (8, layer),
            (100, subclass),
        ]);
    }

    /// A symbol table with its records, each written by `record(doc, table handle)`.
    fn table(&mut self, name: &str, count: usize, record: impl FnOnce(&mut Doc, &str)) {
        let h = self.handle();
        self.pairs(&[
            (0, "TABLE"),
            (2, name),
            (5, &h),
            (330, "0"),
            (100, "AcDbSymbolTable"),
            (70, &count.to_string()),
        ]);
        if name == "DIMSTYLE" {
            self.pairs(&[(100, "AcDbDimStyleTable"), (71, "0")]);
        }
        record(self, &h);
        self.pair(0, "ENDTAB");
    }

    /// The start of a table record (the dimension style keeps its handle in code 105).
    fn record(&mut self, kind: &str, owner: &str, subclass: &str, name: &str) -> String {
        let h = self.handle();
        let code = if kind == "DIMSTYLE" { 105 } else { 5 };
        self.pairs(&[
            (0, kind),
            (code, &h),
            (330, owner),
            (100, "AcDbSymbolTableRecord"),
            (100, subclass),
            (2, name),
            (70, "0"),
        ]);
        h
    }
}

/// One layer of the file: its name and colour.
struct Layer {
    name: String,
    colour: u32,
}

/// The mechanism at precision position `position` (0-based), a layer per body, in DXF
/// R2000 with `$INSUNITS` from `units`.
pub fn solution_dxf(solution: &Solution, position: usize, units: &str) -> String {
    let ground = solution.ground().map(|b| b.id);
    let mut k = 0;
    let layers: Vec<Layer> = solution
        .bodies
        .iter()
        .map(|b| Layer {
            name: layer_name(b),
            colour: if Some(b.id) == ground {
                7
            } else {
                k += 1;
                PALETTE[(k - 1) % PALETTE.len()]
            },
        })
        .collect();
    let by_body: HashMap<u32, usize> = solution
        .bodies
        .iter()
        .enumerate()
        .map(|(i, b)| (b.id, i))
        .collect();
    document(solution, &[position], units, &layers, &|_, body| {
        by_body[&body]
    })
}

/// Every precision position in one file, a layer per position (`position-0`, …, distinct
/// colours), in DXF R2000 with `$INSUNITS` from `units`.
pub fn solution_dxf_all_positions(solution: &Solution, units: &str) -> String {
    let n = solution
        .nodes
        .iter()
        .map(|n| n.positions.len())
        .max()
        .unwrap_or(0);
    let layers: Vec<Layer> = (0..n)
        .map(|j| Layer {
            name: format!("position-{j}"),
            colour: PALETTE[j % PALETTE.len()],
        })
        .collect();
    let positions: Vec<usize> = (0..n).collect();
    document(solution, &positions, units, &layers, &|j, _| j)
}

/// The whole file: the mechanism at each of `positions`, entity layers chosen by
/// `layer_of(position, body id)` (an index into `layers`).
fn document(
    solution: &Solution,
    positions: &[usize],
    units: &str,
    layers: &[Layer],
    layer_of: &dyn Fn(usize, u32) -> usize,
) -> String {
    let pts: Vec<[f64; 2]> = solution
        .nodes
        .iter()
        .flat_map(|n| {
            positions
                .iter()
                .filter_map(|&j| n.positions.get(j).copied())
        })
        .collect();
    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for p in &pts {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    if pts.is_empty() {
        (lo, hi) = ([0.0; 2], [0.0; 2]);
    }
    let diagonal = (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
    let radius = if diagonal > 0.0 {
        0.02 * diagonal
    } else {
        0.01
    };
    let mut doc = Doc {
        out: String::new(),
        next: 0x20,
    };
    let body = sections_before_entities(&mut doc, layers);
    doc.pairs(&[(0, "SECTION"), (2, "ENTITIES")]);
    for &j in positions {
        let at: HashMap<&str, [f64; 2]> = solution
            .nodes
            .iter()
            .filter_map(|n| n.positions.get(j).map(|&p| (n.name.as_str(), p)))
            .collect();
        let names: Vec<&str> = layers.iter().map(|l| l.name.as_str()).collect();
        entities(
            &mut doc,
            &body,
            solution,
            &at,
            &|b| names[layer_of(j, b)],
            radius,
        );
    }
    doc.pair(0, "ENDSEC");
    let root = doc.handle();
    let group = doc.handle();
    doc.pairs(&[
        (0, "SECTION"),
        (2, "OBJECTS"),
        (0, "DICTIONARY"),
        (5, &root),
        (330, "0"),
        (100, "AcDbDictionary"),
        (281, "1"),
        (3, "ACAD_GROUP"),
        (350, &group),
        (0, "DICTIONARY"),
        (5, &group),
        (330, &root),
        (100, "AcDbDictionary"),
        (281, "1"),
        (0, "ENDSEC"),
        (0, "EOF"),
    ]);
    let seed = format!("{:X}", doc.next);
    let mut header = Doc {
        out: String::new(),
        next: 0,
    };
    header.pairs(&[
        (0, "SECTION"),
        (2, "HEADER"),
        (9, "$ACADVER"),
        (1, "AC1015"),
        (9, "$HANDSEED"),
        (5, &seed),
        (9, "$INSUNITS"),
        (70, &insunits(units).to_string()),
        (9, "$MEASUREMENT"),
        (
            70,
            if [1, 2, 3].contains(&insunits(units)) {
                "0"
            } else {
                "1"
            },
        ),
        (9, "$EXTMIN"),
    ]);
    header.point(10, [lo[0] - radius, lo[1] - radius]);
    header.pair(9, "$EXTMAX");
    header.point(10, [hi[0] + radius, hi[1] + radius]);
    header.pair(0, "ENDSEC");
    header.out + &doc.out
}

/// CLASSES, TABLES and BLOCKS; returns the model space's block record handle (the owner
/// of every entity).
fn sections_before_entities(doc: &mut Doc, layers: &[Layer]) -> String {
    doc.pairs(&[(0, "SECTION"), (2, "CLASSES"), (0, "ENDSEC")]);
    doc.pairs(&[(0, "SECTION"), (2, "TABLES")]);
    doc.table("VPORT", 0, |_, _| {});
    doc.table("LTYPE", 3, |d, t| {
        for (name, text) in [
            ("ByBlock", ""),
            ("ByLayer", ""),
            ("Continuous", "Solid line"),
        ] {
            d.record("LTYPE", t, "AcDbLinetypeTableRecord", name);
            d.pairs(&[(3, text), (72, "65"), (73, "0"), (40, "0.0")]);
        }
    });
    doc.table("LAYER", layers.len() + 1, |d, t| {
        let zero = Layer {
            name: "0".to_string(),
            colour: 7,
        };
        for l in std::iter::once(&zero).chain(layers) {
            d.record("LAYER", t, "AcDbLayerTableRecord", &l.name);
            d.pairs(&[(62, &l.colour.to_string()), (6, "Continuous")]);
        }
    });
    doc.table("STYLE", 1, |d, t| {
        d.record("STYLE", t, "AcDbTextStyleTableRecord", "Standard");
        d.pairs(&[
            (40, "0.0"),
            (41, "1.0"),
            (50, "0.0"),
            (71, "0"),
            (42, "2.5"),
            (3, "txt"),
            (4, ""),
        ]);
    });
    doc.table("VIEW", 0, |_, _| {});
    doc.table("UCS", 0, |_, _| {});
    doc.table("APPID", 1, |d, t| {
        d.record("APPID", t, "AcDbRegAppTableRecord", "ACAD");
    });
    doc.table("DIMSTYLE", 1, |d, t| {
        d.record("DIMSTYLE", t, "AcDbDimStyleTableRecord", "Standard");
    });
    let mut spaces = Vec::new();
    doc.table("BLOCK_RECORD", 2, |d, t| {
        for name in ["*Model_Space", "*Paper_Space"] {
            let h = d.handle();
            d.pairs(&[
                (0, "BLOCK_RECORD"),
                (5, &h),
                (330, t),
                (100, "AcDbSymbolTableRecord"),
                (100, "AcDbBlockTableRecord"),
                (2, name),
            ]);
            spaces.push((name, h));
        }
    });
    doc.pair(0, "ENDSEC");
    doc.pairs(&[(0, "SECTION"), (2, "BLOCKS")]);
    for (name, owner) in &spaces {
        doc.entity("BLOCK", owner, "0", "AcDbBlockBegin");
        doc.pairs(&[(2, name), (70, "0")]);
        doc.point(10, [0.0, 0.0]);
        doc.pairs(&[(3, name), (1, "")]);
        doc.entity("ENDBLK", owner, "0", "AcDbBlockEnd");
    }
    doc.pair(0, "ENDSEC");
    spaces[0].1.clone()
}

/// Text at `p`, `height` tall.
fn text(doc: &mut Doc, owner: &str, layer: &str, p: [f64; 2], height: f64, content: &str) {
    doc.entity("TEXT", owner, layer, "AcDbText");
    doc.point(10, p);
    doc.pairs(&[(40, &real(height)), (1, content), (100, "AcDbText")]);
}

/// One position's entities: each moving body's outline, label and points, a circle and a
/// label per joint; `layer(body id)` names the layer.
fn entities<'a>(
    doc: &mut Doc,
    owner: &str,
    solution: &Solution,
    at: &HashMap<&str, [f64; 2]>,
    layer: &dyn Fn(u32) -> &'a str,
    radius: f64,
) {
    let ground = solution.ground().map(|b| b.id);
    let joint_nodes: Vec<&str> = solution.joints.iter().map(|j| j.node.as_str()).collect();
    for b in &solution.bodies {
        let nodes: Vec<(f64, f64)> = b
            .nodes
            .iter()
            .filter_map(|n| at.get(n.as_str()).map(|p| (p[0], p[1])))
            .collect();
        if Some(b.id) != ground && !nodes.is_empty() {
            let hull = convex_hull(&nodes);
            let edges: Vec<((f64, f64), (f64, f64))> = match hull.len() {
                0 | 1 => Vec::new(),
                2 => vec![(hull[0], hull[1])],
                n => (0..n).map(|i| (hull[i], hull[(i + 1) % n])).collect(),
            };
            for (a, c) in edges {
                doc.entity("LINE", owner, layer(b.id), "AcDbLine");
                doc.point(10, [a.0, a.1]);
                doc.point(11, [c.0, c.1]);
            }
            let n = nodes.len() as f64;
            let centre = nodes
                .iter()
                .fold([0.0, 0.0], |s, p| [s[0] + p.0 / n, s[1] + p.1 / n]);
            text(
                doc,
                owner,
                layer(b.id),
                centre,
                1.2 * radius,
                &link_label(b),
            );
        }
        for n in b
            .nodes
            .iter()
            .filter(|n| !joint_nodes.contains(&n.as_str()))
        {
            if let Some(&p) = at.get(n.as_str()) {
                doc.entity("POINT", owner, layer(b.id), "AcDbPoint");
                doc.point(10, p);
                text(
                    doc,
                    owner,
                    layer(b.id),
                    [p[0] + radius, p[1] + radius],
                    radius,
                    n,
                );
            }
        }
    }
    for g in sliders(solution) {
        let Some(&c) = at.get(solution.nodes[g.k].name.as_str()) else {
            continue;
        };
        let g = g.now(solution, &|k| {
            at.get(solution.nodes.get(k)?.name.as_str()).copied()
        });
        let mut line = |body: u32, a: [f64; 2], b: [f64; 2]| {
            doc.entity("LINE", owner, layer(body), "AcDbLine");
            doc.point(10, a);
            doc.point(11, b);
        };
        line(g.guide, g.ends[0], g.ends[1]);
        let corners = g.corners(c);
        for i in 0..4 {
            line(g.block, corners[i], corners[(i + 1) % 4]);
        }
    }
    for j in &solution.joints {
        let Some(&p) = at.get(j.node.as_str()) else {
            continue;
        };
        let body = match ground {
            Some(g) if j.bodies.contains(&g) => g,
            _ => j.bodies[0],
        };
        doc.entity("CIRCLE", owner, layer(body), "AcDbCircle");
        doc.point(10, p);
        doc.pair(40, &real(radius));
        text(
            doc,
            owner,
            layer(body),
            [p[0] + radius, p[1] + radius],
            radius,
            &j.node,
        );
    }
}

/// A link's label: `L5`, or `L1 flap` for a named body.
fn link_label(b: &BodyOut) -> String {
    match &b.name {
        Some(n) => format!("L{} {n}", b.id),
        None => format!("L{}", b.id),
    }
}
