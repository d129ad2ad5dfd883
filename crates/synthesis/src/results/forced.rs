//! Which constraint the precision positions force, and by how much, as the contract words
//! it (`alternatives[].forced`): one sentence per bound above zero.

use std::fmt;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::Violations;
use super::sentence::{Field, as_printed, read_template, write_template};

/// A violation term that no choice of the variables brings to zero, with its lower bound
/// (at the six decimals the sentence prints).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Forced {
    /// Joints fixed by the positions lie outside the allowed space by up to this.
    Space(f64),
    /// Nodes fixed by the positions are closer than L_min, short by this.
    MinLength(f64),
    /// Joints fixed by the positions invert a transmission angle by this, radians.
    Transmission(f64),
}

impl Forced {
    /// The sentences for the bounds above zero, in the contract's order (space, length,
    /// transmission).
    pub fn of(bounds: &Violations) -> Vec<Forced> {
        [
            (bounds.space, Forced::Space as fn(f64) -> Forced),
            (bounds.min_length, Forced::MinLength),
            (bounds.transmission, Forced::Transmission),
        ]
        .into_iter()
        .filter(|(b, _)| *b > 0.0)
        .map(|(b, make)| make(as_printed(Field::Fixed6, b)))
        .collect()
    }

    fn template(self) -> [&'static str; 2] {
        match self {
            Forced::Space(_) => [
                "joints fixed by the precision positions lie up to ",
                " outside the allowed space",
            ],
            Forced::MinLength(_) => [
                "nodes fixed by the precision positions are closer than L_min (shortfall ",
                ")",
            ],
            Forced::Transmission(_) => [
                "joints fixed by the precision positions invert a transmission angle (",
                " rad)",
            ],
        }
    }

    fn value(self) -> f64 {
        match self {
            Forced::Space(x) | Forced::MinLength(x) | Forced::Transmission(x) => x,
        }
    }

    /// Reads a sentence written by [`fmt::Display`].
    pub fn parse(text: &str) -> Option<Self> {
        [Forced::Space, Forced::MinLength, Forced::Transmission]
            .into_iter()
            .find_map(|make| {
                let pieces = make(0.0).template();
                let x = read_template(text, &pieces, &[Field::Fixed6])?;
                let f = make(x[0]);
                (f.to_string() == text).then_some(f)
            })
    }
}

impl fmt::Display for Forced {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write_template(f, &self.template(), &[Field::Fixed6], &[self.value()])
    }
}

impl Serialize for Forced {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Forced {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        Forced::parse(&text)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown forced bound: {text:?}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn todays_sentences_for_positive_bounds_only() {
        let b = Violations {
            min_length: 0.25,
            transmission: 0.0,
            space: 1.0 / 3.0,
        };
        let f = Forced::of(&b);
        let text: Vec<String> = f.iter().map(Forced::to_string).collect();
        assert_eq!(
            text,
            [
                "joints fixed by the precision positions lie up to 0.333333 outside the allowed space",
                "nodes fixed by the precision positions are closer than L_min (shortfall 0.250000)",
            ]
        );
        for (t, f) in text.iter().zip(&f) {
            assert_eq!(Forced::parse(t).as_ref(), Some(f));
        }
        assert_eq!(
            Forced::parse(
                "joints fixed by the precision positions invert a transmission angle (0.100000 rad)"
            ),
            Some(Forced::Transmission(0.1))
        );
        assert_eq!(Forced::parse("joints fixed elsewhere"), None);
    }
}
