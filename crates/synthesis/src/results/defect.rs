//! Defects of a solution's motion, as the contract writes them: one sentence each.
//!
//! The file holds the sentence (the schema's `defects: [string]`); this type holds its
//! parts, so code reads the case and its numbers instead of matching text. Each case's
//! sentence is written from one template ([`Defect::template`]) and read back by the same
//! template, so a file round-trips exactly. Numbers are kept at the precision the sentence
//! prints (angles to 0.001°, distances to four significant digits), so a defect read from
//! a file equals the one that was written.

use std::fmt;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use super::sentence::{Field, as_printed, read_template, write_template};

/// A defect found when driving a solution through its precision positions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Defect {
    /// Position `to` is not reached from position `from` on the same branch: a dead point
    /// lies between them.
    BranchDeadPoint {
        /// Last position reached as synthesized.
        from: usize,
        /// The position not reached.
        to: usize,
        /// Input angle of the dead point, degrees from position 0.
        at_input_deg: f64,
    },
    /// At the input angle of position `to` the mechanism is in another assembly than
    /// synthesized.
    BranchModeChange {
        /// Last position reached as synthesized.
        from: usize,
        /// The position not reached.
        to: usize,
        /// Largest distance between an expected node and where it is.
        error: f64,
    },
    /// The motion stopped at a dead point.
    DeadPoint {
        /// Input angle, degrees from position 0.
        at_input_deg: f64,
    },
    /// The input turns back between two consecutive positions.
    Order {
        /// The earlier position.
        from: usize,
        /// The later position.
        to: usize,
    },
    /// The positions of a precision position are not a placement of the rigid bodies.
    NotAssembled {
        /// The precision position.
        position: usize,
        /// Largest distance error between two nodes of one body.
        error: f64,
    },
    /// The continuation stopped at a regular configuration (a solver failure).
    Stalled {
        /// Input angle, degrees from position 0.
        at_input_deg: f64,
    },
    /// The motion could not be analysed at all.
    NotAnalysed,
}

impl Defect {
    /// A dead point between positions, at `at_input` radians.
    pub fn branch_dead_point(from: usize, to: usize, at_input: f64) -> Self {
        Defect::BranchDeadPoint {
            from,
            to,
            at_input_deg: as_printed(Field::Degrees, at_input.to_degrees()),
        }
    }

    /// Another assembly at position `to`, off by `error`.
    pub fn branch_mode_change(from: usize, to: usize, error: f64) -> Self {
        Defect::BranchModeChange {
            from,
            to,
            error: as_printed(Field::Distance, error),
        }
    }

    /// A dead point at `at_input` radians.
    pub fn dead_point(at_input: f64) -> Self {
        Defect::DeadPoint {
            at_input_deg: as_printed(Field::Degrees, at_input.to_degrees()),
        }
    }

    /// Not assembled at `position`, distance error `error`.
    pub fn not_assembled(position: usize, error: f64) -> Self {
        Defect::NotAssembled {
            position,
            error: as_printed(Field::Distance, error),
        }
    }

    /// Stalled at `at_input` radians.
    pub fn stalled(at_input: f64) -> Self {
        Defect::Stalled {
            at_input_deg: as_printed(Field::Degrees, at_input.to_degrees()),
        }
    }

    /// The sentence's literal pieces, with how each number between them is printed.
    fn template(&self) -> (&'static [&'static str], &'static [Field]) {
        use Field::{Degrees, Distance, Index};
        match self {
            Defect::BranchDeadPoint { .. } => (
                &[
                    "branch defect: position ",
                    " is not reached from position ",
                    ": dead point at input ",
                    "°",
                ],
                &[Index, Index, Degrees],
            ),
            Defect::BranchModeChange { .. } => (
                &[
                    "branch defect: at the input angle of position ",
                    " the mechanism is in another assembly (off by ",
                    ") than synthesized; reached from position ",
                    "",
                ],
                &[Index, Distance, Index],
            ),
            Defect::DeadPoint { .. } => (&["dead point at input ", "°"], &[Degrees]),
            Defect::Order { .. } => (
                &[
                    "order defect: the input turns back between positions ",
                    " and ",
                    "",
                ],
                &[Index, Index],
            ),
            Defect::NotAssembled { .. } => (
                &["not assembled at position ", " (distance error ", ")"],
                &[Index, Distance],
            ),
            Defect::Stalled { .. } => (&["motion stalled at input ", "°"], &[Degrees]),
            Defect::NotAnalysed => (
                &[
                    "the motion could not be analysed (no input joint, or the position solver refused the linkage)",
                ],
                &[],
            ),
        }
    }

    /// The numbers of the sentence, in order.
    fn numbers(&self) -> Vec<f64> {
        match *self {
            Defect::BranchDeadPoint {
                from,
                to,
                at_input_deg,
            } => vec![to as f64, from as f64, at_input_deg],
            Defect::BranchModeChange { from, to, error } => vec![to as f64, error, from as f64],
            Defect::DeadPoint { at_input_deg } | Defect::Stalled { at_input_deg } => {
                vec![at_input_deg]
            }
            Defect::Order { from, to } => vec![from as f64, to as f64],
            Defect::NotAssembled { position, error } => vec![position as f64, error],
            Defect::NotAnalysed => Vec::new(),
        }
    }

    /// The case with these numbers (the inverse of [`Defect::numbers`]).
    fn with_numbers(&self, x: &[f64]) -> Self {
        let i = |k: usize| x[k] as usize;
        match self {
            Defect::BranchDeadPoint { .. } => Defect::BranchDeadPoint {
                to: i(0),
                from: i(1),
                at_input_deg: x[2],
            },
            Defect::BranchModeChange { .. } => Defect::BranchModeChange {
                to: i(0),
                error: x[1],
                from: i(2),
            },
            Defect::DeadPoint { .. } => Defect::DeadPoint { at_input_deg: x[0] },
            Defect::Stalled { .. } => Defect::Stalled { at_input_deg: x[0] },
            Defect::Order { .. } => Defect::Order {
                from: i(0),
                to: i(1),
            },
            Defect::NotAssembled { .. } => Defect::NotAssembled {
                position: i(0),
                error: x[1],
            },
            Defect::NotAnalysed => Defect::NotAnalysed,
        }
    }

    /// One example of every case (for reading: each template is tried in turn).
    const CASES: [Defect; 7] = [
        Defect::BranchDeadPoint {
            from: 0,
            to: 0,
            at_input_deg: 0.0,
        },
        Defect::BranchModeChange {
            from: 0,
            to: 0,
            error: 0.0,
        },
        Defect::DeadPoint { at_input_deg: 0.0 },
        Defect::Order { from: 0, to: 0 },
        Defect::NotAssembled {
            position: 0,
            error: 0.0,
        },
        Defect::Stalled { at_input_deg: 0.0 },
        Defect::NotAnalysed,
    ];

    /// Reads a sentence written by [`fmt::Display`].
    pub fn parse(text: &str) -> Option<Self> {
        Self::CASES.iter().find_map(|case| {
            let (pieces, fields) = case.template();
            let numbers = read_template(text, pieces, fields)?;
            let d = case.with_numbers(&numbers);
            (d.to_string() == text).then_some(d)
        })
    }
}

impl fmt::Display for Defect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (pieces, fields) = self.template();
        write_template(f, pieces, fields, &self.numbers())
    }
}

impl Serialize for Defect {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl<'de> Deserialize<'de> for Defect {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        Defect::parse(&text)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown defect: {text:?}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sentences_are_todays_and_read_back() {
        let cases = [
            (
                Defect::branch_dead_point(1, 2, 0.5),
                "branch defect: position 2 is not reached from position 1: dead point at input 28.648°",
            ),
            (
                Defect::branch_mode_change(0, 1, 1.23456e-4),
                "branch defect: at the input angle of position 1 the mechanism is in another assembly (off by 1.235e-4) than synthesized; reached from position 0",
            ),
            (Defect::dead_point(-0.1), "dead point at input -5.730°"),
            (
                Defect::Order { from: 1, to: 2 },
                "order defect: the input turns back between positions 1 and 2",
            ),
            (
                Defect::not_assembled(2, 3.0),
                "not assembled at position 2 (distance error 3.000e0)",
            ),
            (Defect::stalled(1.0), "motion stalled at input 57.296°"),
        ];
        for (d, text) in cases {
            assert_eq!(d.to_string(), text);
            assert_eq!(Defect::parse(text), Some(d), "{text}");
        }
        assert_eq!(
            Defect::parse(&Defect::NotAnalysed.to_string()),
            Some(Defect::NotAnalysed)
        );
        assert_eq!(Defect::parse("dead point at input x°"), None);
        assert_eq!(Defect::parse("something else"), None);
    }
}
