//! Sentences with numbers in them, written from a template and read back by the same one:
//! how the contract's closed sets of messages ([`super::Defect`], [`super::Forced`]) are
//! kept as typed values while the file holds today's words.

use std::fmt;

/// How a number is printed in a sentence.
#[derive(Clone, Copy)]
pub(crate) enum Field {
    /// An index.
    Index,
    /// Degrees, three decimals.
    Degrees,
    /// A distance, scientific with three decimals.
    Distance,
    /// A bound, six decimals.
    Fixed6,
}

impl Field {
    /// The number as the sentence prints it.
    pub(crate) fn print(self, x: f64) -> String {
        match self {
            Field::Index => format!("{}", x as usize),
            Field::Degrees => format!("{x:.3}"),
            Field::Distance => format!("{x:.3e}"),
            Field::Fixed6 => format!("{x:.6}"),
        }
    }
}

/// A value at the precision its sentence prints (so a sentence read back gives the value
/// that was written).
pub(crate) fn as_printed(field: Field, x: f64) -> f64 {
    field.print(x).parse().unwrap_or(x)
}

/// Writes `pieces[0] x0 pieces[1] x1 … pieces[n]`.
pub(crate) fn write_template(
    f: &mut fmt::Formatter<'_>,
    pieces: &[&str],
    fields: &[Field],
    numbers: &[f64],
) -> fmt::Result {
    f.write_str(pieces[0])?;
    for ((field, &x), piece) in fields.iter().zip(numbers).zip(&pieces[1..]) {
        f.write_str(&field.print(x))?;
        f.write_str(piece)?;
    }
    Ok(())
}

/// The numbers between the literal `pieces` of `text`, or `None` when it does not match.
pub(crate) fn read_template(text: &str, pieces: &[&str], fields: &[Field]) -> Option<Vec<f64>> {
    let mut rest = text.strip_prefix(pieces[0])?;
    let mut out = Vec::with_capacity(fields.len());
    for (k, field) in fields.iter().enumerate() {
        let next = pieces[k + 1];
        let end = if next.is_empty() {
            rest.len()
        } else {
            rest.find(next)?
        };
        let number = &rest[..end];
        out.push(match field {
            Field::Index => number.parse::<usize>().ok()? as f64,
            _ => number.parse::<f64>().ok()?,
        });
        rest = &rest[end + next.len()..];
    }
    rest.is_empty().then_some(out)
}
