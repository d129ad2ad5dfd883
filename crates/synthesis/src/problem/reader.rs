//! A span-aware reader over the TOML document: typed getters that fail with located,
//! field-named errors, unknown-field detection with "did you mean" suggestions, and a record
//! of where every field was read (for the cross-field checks of `validate`).
//!
//! We read the document with `toml_edit` (the parser `toml` 0.8 itself uses), which keeps
//! the byte span of every key, value and table header. Going through serde would give spans
//! too, but not the field path of an error nor the list of known names a suggestion needs.

use std::cell::RefCell;
use std::collections::HashMap;
use std::ops::Range;

use toml_edit::{Item, TableLike, Value};

use super::error::{ErrorKind, ProblemError, Source, WithHelp};
use super::geometry::Point;

/// Where each field was read: path → byte span of its value (tables: of their header).
#[derive(Debug, Default)]
pub(crate) struct Spans(RefCell<HashMap<String, Range<usize>>>);

impl Spans {
    fn record(&self, path: &str, span: &Range<usize>) {
        self.0
            .borrow_mut()
            .entry(path.to_string())
            .or_insert_with(|| span.clone());
    }

    /// Whether the field `path` was read (is present in the file).
    pub fn contains(&self, path: &str) -> bool {
        self.0.borrow().contains_key(path)
    }

    /// The span of `path`, or of its nearest recorded ancestor (`bodies[1].d_min` →
    /// `bodies[1]` → ``), or 0..0.
    pub fn get(&self, path: &str) -> Range<usize> {
        let map = self.0.borrow();
        let mut p = path;
        loop {
            if let Some(s) = map.get(p) {
                return s.clone();
            }
            match p.rfind(['.', '[']) {
                Some(i) => p = &p[..i],
                None => return map.get("").cloned().unwrap_or(0..0),
            }
        }
    }
}

/// Shared state of one read: the source and the span record.
pub(crate) struct Ctx<'s> {
    pub src: Source<'s>,
    pub spans: Spans,
}

impl<'s> Ctx<'s> {
    pub fn err(
        &self,
        span: Range<usize>,
        field: &str,
        kind: ErrorKind,
        msg: impl Into<String>,
    ) -> ProblemError {
        self.src.error(span, field, kind, msg)
    }

    /// An error located at the recorded span of `path`.
    pub fn err_at(&self, path: &str, kind: ErrorKind, msg: impl Into<String>) -> ProblemError {
        self.src.error(self.spans.get(path), path, kind, msg)
    }
}

fn join(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_string()
    } else {
        format!("{parent}.{key}")
    }
}

/// A TOML type name with an article, for "found …".
fn describe_node(node: Node<'_>) -> String {
    let item = match node {
        Node::Item(i) => i,
        Node::Value(v) => return describe_value(v),
    };
    match item {
        Item::None => "nothing".into(),
        Item::Value(v) => describe_value(v),
        Item::Table(_) => "a table".into(),
        Item::ArrayOfTables(_) => "an array of tables".into(),
    }
}

fn describe_value(v: &Value) -> String {
    match v {
        Value::String(s) => format!("the string {:?}", s.value()),
        Value::Integer(i) => format!("the integer {}", i.value()),
        Value::Float(f) => format!("the float {}", f.value()),
        Value::Boolean(b) => format!("the boolean {}", b.value()),
        Value::Datetime(_) => "a date-time".into(),
        Value::Array(a) => format!("an array of {} elements", a.len()),
        Value::InlineTable(_) => "an inline table".into(),
    }
}

/// The known name closest to `unknown`, if it is close enough to be a plausible typo.
pub(crate) fn suggest<'k>(unknown: &str, known: &[&'k str]) -> Option<&'k str> {
    let lower = unknown.to_lowercase();
    known
        .iter()
        .map(|k| (strsim::damerau_levenshtein(&lower, &k.to_lowercase()), *k))
        .filter(|(d, k)| *d <= (k.len().max(unknown.len()) / 3).max(2))
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k)
        .or_else(|| {
            // Prefix typos of long names ("displ" for "displacements").
            known
                .iter()
                .find(|k| lower.len() >= 4 && k.to_lowercase().starts_with(&lower))
                .copied()
        })
}

fn list(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A table of the document: the root, a `[table]`, one `[[array]]` entry or an inline table.
pub(crate) struct TableView<'a, 's> {
    pub ctx: &'a Ctx<'s>,
    pub path: String,
    pub table: &'a dyn TableLike,
    /// Span used for "missing field" errors: the table header, or the value of an inline
    /// table.
    pub span: Range<usize>,
}

/// A node of the document: a table entry (`Item`) or an array element (`Value`).
#[derive(Clone, Copy)]
pub(crate) enum Node<'a> {
    Item(&'a Item),
    Value(&'a Value),
}

/// One field: the node, its path and span.
pub(crate) struct Field<'a, 's> {
    pub ctx: &'a Ctx<'s>,
    pub path: String,
    pub node: Node<'a>,
    /// Span of the value (of the key when the value has none).
    pub span: Range<usize>,
}

impl<'a, 's> TableView<'a, 's> {
    pub fn root(ctx: &'a Ctx<'s>, table: &'a dyn TableLike) -> Self {
        ctx.spans.record("", &(0..0));
        TableView {
            ctx,
            path: String::new(),
            table,
            span: 0..0,
        }
    }

    /// Fails on the first key not in `known`, suggesting the closest known name.
    pub fn check_fields(&self, known: &[&str]) -> Result<(), ProblemError> {
        for (key, _) in self.table.iter() {
            if known.contains(&key) {
                continue;
            }
            let span = self
                .table
                .get_key_value(key)
                .and_then(|(k, _)| k.span())
                .unwrap_or_else(|| self.span.clone());
            let path = join(&self.path, key);
            let what = if self.path.is_empty() {
                "top-level table or field"
            } else {
                "field"
            };
            let mut e = self.ctx.err(
                span,
                &path,
                ErrorKind::UnknownField,
                format!("unknown {what} `{key}`; expected one of {}", list(known)),
            );
            if let Some(s) = suggest(key, known) {
                e = e.with_help(format!("did you mean `{s}`?"));
            }
            return Err(e);
        }
        Ok(())
    }

    /// The keys of the table, in file order.
    pub fn keys(&self) -> Vec<String> {
        self.table.iter().map(|(k, _)| k.to_string()).collect()
    }

    /// The field `key`, if present.
    pub fn get(&self, key: &str) -> Option<Field<'a, 's>> {
        let (k, item) = self.table.get_key_value(key)?;
        if item.is_none() {
            return None;
        }
        let span = item
            .span()
            .or_else(|| k.span())
            .unwrap_or_else(|| self.span.clone());
        let path = join(&self.path, key);
        self.ctx.spans.record(&path, &span);
        Some(Field {
            ctx: self.ctx,
            path,
            node: Node::Item(item),
            span,
        })
    }

    /// The field `key`; `expected` says what it should be, for the error when it is absent.
    pub fn require(&self, key: &str, expected: &str) -> Result<Field<'a, 's>, ProblemError> {
        self.get(key).ok_or_else(|| {
            let whose = if self.path.is_empty() {
                "the file".to_string()
            } else {
                format!("`{}`", self.path)
            };
            self.ctx.err(
                self.span.clone(),
                &join(&self.path, key),
                ErrorKind::MissingField,
                format!("missing field `{key}` in {whose}: expected {expected}"),
            )
        })
    }
}

impl<'a, 's> Field<'a, 's> {
    fn wrong_type(&self, expected: &str) -> ProblemError {
        self.ctx.err(
            self.span.clone(),
            &self.path,
            ErrorKind::WrongType,
            format!("expected {expected}, found {}", describe_node(self.node)),
        )
    }

    pub fn invalid(&self, msg: impl Into<String>) -> ProblemError {
        self.ctx
            .err(self.span.clone(), &self.path, ErrorKind::InvalidValue, msg)
    }

    pub fn error(&self, kind: ErrorKind, msg: impl Into<String>) -> ProblemError {
        self.ctx.err(self.span.clone(), &self.path, kind, msg)
    }

    fn value(&self) -> Option<&'a Value> {
        match self.node {
            Node::Item(i) => i.as_value(),
            Node::Value(v) => Some(v),
        }
    }

    pub fn string(&self) -> Result<String, ProblemError> {
        match self.value() {
            Some(Value::String(s)) => Ok(s.value().clone()),
            _ => Err(self.wrong_type("a string")),
        }
    }

    /// A non-empty string (surrounding blanks are not kept).
    pub fn name(&self) -> Result<String, ProblemError> {
        let s = self.string()?;
        if s.trim().is_empty() {
            return Err(self.invalid("expected a non-empty name, found an empty string"));
        }
        Ok(s.trim().to_string())
    }

    pub fn bool(&self) -> Result<bool, ProblemError> {
        match self.value() {
            Some(Value::Boolean(b)) => Ok(*b.value()),
            _ => Err(self.wrong_type("a boolean (true or false)")),
        }
    }

    fn integer(&self, expected: &str) -> Result<i64, ProblemError> {
        match self.value() {
            Some(Value::Integer(i)) => Ok(*i.value()),
            Some(Value::Float(f)) if f.value().fract() == 0.0 && f.value().is_finite() => {
                Err(self.wrong_type(expected).with_help(format!(
                    "write it without a decimal point: {}",
                    *f.value() as i64
                )))
            }
            _ => Err(self.wrong_type(expected)),
        }
    }

    /// An integer in `min..=max`.
    pub fn int_in(&self, min: i64, max: i64, expected: &str) -> Result<i64, ProblemError> {
        let i = self.integer(expected)?;
        if i < min || i > max {
            return Err(self.error(
                ErrorKind::OutOfRange,
                format!("expected {expected}, found {i}"),
            ));
        }
        Ok(i)
    }

    /// A non-negative integer that fits `u32` (an element id).
    pub fn id(&self) -> Result<u32, ProblemError> {
        self.int_in(0, u32::MAX as i64, "a non-negative integer id")
            .map(|i| i as u32)
    }

    /// An integer ≥ `min`.
    pub fn count(&self, min: usize) -> Result<usize, ProblemError> {
        let expected = format!("an integer ≥ {min}");
        self.int_in(min as i64, i64::MAX, &expected)
            .map(|i| i as usize)
    }

    /// A finite number (integers are accepted).
    pub fn number(&self) -> Result<f64, ProblemError> {
        match self.value() {
            Some(v) => number_of(self, v, &self.path, self.span.clone()),
            None => Err(self.wrong_type("a number")),
        }
    }

    /// The elements of an array, each as a field `path[i]`.
    pub fn elements(&self, expected: &str) -> Result<Vec<Field<'a, 's>>, ProblemError> {
        let Some(Value::Array(a)) = self.value() else {
            return Err(self.wrong_type(expected));
        };
        Ok(a.iter()
            .enumerate()
            .map(|(i, v)| {
                let path = format!("{}[{i}]", self.path);
                let span = v.span().unwrap_or_else(|| self.span.clone());
                self.ctx.spans.record(&path, &span);
                Field {
                    ctx: self.ctx,
                    path,
                    node: Node::Value(v),
                    span,
                }
            })
            .collect())
    }

    /// A point `[x, y]` of finite numbers.
    pub fn point(&self) -> Result<Point, ProblemError> {
        let expected = "a point [x, y]";
        let el = self.elements(expected)?;
        if el.len() != 2 {
            return Err(self.error(
                ErrorKind::WrongLength,
                format!(
                    "expected a point [x, y] (2 numbers), found {} elements",
                    el.len()
                ),
            ));
        }
        Ok([el[0].coordinate()?, el[1].coordinate()?])
    }

    /// A finite number of magnitude at most [`super::MAX_COORDINATE`] (a point's coordinate).
    pub fn coordinate(&self) -> Result<f64, ProblemError> {
        let x = self.number()?;
        if x.abs() > super::MAX_COORDINATE {
            return Err(self
                .error(
                    ErrorKind::OutOfRange,
                    format!(
                        "coordinate too large: {x:e} exceeds the limit of {:e} problem units",
                        super::MAX_COORDINATE
                    ),
                )
                .with_help("use a unit in which the mechanism measures less than 1e9"));
        }
        Ok(x)
    }

    /// A list of points.
    pub fn points(&self) -> Result<Vec<Point>, ProblemError> {
        self.elements("an array of points [[x, y], ...]")?
            .iter()
            .map(Field::point)
            .collect()
    }

    /// A table (a `[table]` or an inline table).
    pub fn table(&self, expected: &str) -> Result<TableView<'a, 's>, ProblemError> {
        let t: &dyn TableLike = match (self.node, self.value()) {
            (Node::Item(Item::Table(t)), _) => t,
            (_, Some(Value::InlineTable(t))) => t,
            _ => return Err(self.wrong_type(expected)),
        };
        Ok(TableView {
            ctx: self.ctx,
            path: self.path.clone(),
            table: t,
            span: self.span.clone(),
        })
    }

    /// An array of tables: `[[name]]` entries or an array of inline tables.
    pub fn tables(&self, expected: &str) -> Result<Vec<TableView<'a, 's>>, ProblemError> {
        let mut out = Vec::new();
        match self.node {
            Node::Item(Item::ArrayOfTables(a)) => {
                for (i, t) in a.iter().enumerate() {
                    let path = format!("{}[{i}]", self.path);
                    let span = t.span().unwrap_or_else(|| self.span.clone());
                    self.ctx.spans.record(&path, &span);
                    out.push(TableView {
                        ctx: self.ctx,
                        path,
                        table: t,
                        span,
                    });
                }
            }
            _ if matches!(self.value(), Some(Value::Array(_))) => {
                for f in self.elements(expected)? {
                    let span = f.span.clone();
                    let path = f.path.clone();
                    let Node::Value(Value::InlineTable(t)) = f.node else {
                        return Err(f.wrong_type(expected));
                    };
                    out.push(TableView {
                        ctx: self.ctx,
                        path,
                        table: t,
                        span,
                    });
                }
            }
            _ => return Err(self.wrong_type(expected)),
        }
        Ok(out)
    }
}

fn number_of(
    f: &Field<'_, '_>,
    v: &Value,
    path: &str,
    span: Range<usize>,
) -> Result<f64, ProblemError> {
    let x = match v {
        Value::Integer(i) => *i.value() as f64,
        Value::Float(x) => *x.value(),
        _ => return Err(f.wrong_type("a number")),
    };
    if !x.is_finite() {
        return Err(f.ctx.err(
            span,
            path,
            ErrorKind::NonFinite,
            format!("expected a finite number, found {x}"),
        ));
    }
    Ok(x)
}
