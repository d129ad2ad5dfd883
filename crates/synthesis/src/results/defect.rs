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
        /// Input angle of the dead point, degrees from position 0 (0 for a stroke input).
        at_input_deg: f64,
        /// *Extension* (linear actuator): the stroke of the dead point, problem units
        /// from position 0; `None` for an input angle.
        at_input_stroke: Option<f64>,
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
        /// Input angle, degrees from position 0 (0 for a stroke input).
        at_input_deg: f64,
        /// *Extension* (linear actuator): the stroke, problem units from position 0.
        at_input_stroke: Option<f64>,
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
        /// Input angle, degrees from position 0 (0 for a stroke input).
        at_input_deg: f64,
        /// *Extension* (linear actuator): the stroke, problem units from position 0.
        at_input_stroke: Option<f64>,
    },
    /// The motion could not be analysed at all.
    NotAnalysed,
}

impl Defect {
    /// A dead point between positions, at the input value `at`.
    pub fn branch_dead_point(from: usize, to: usize, at: InputAt) -> Self {
        let (at_input_deg, at_input_stroke) = at.fields();
        Defect::BranchDeadPoint {
            from,
            to,
            at_input_deg,
            at_input_stroke,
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

    /// A dead point at the input value `at`.
    pub fn dead_point(at: InputAt) -> Self {
        let (at_input_deg, at_input_stroke) = at.fields();
        Defect::DeadPoint {
            at_input_deg,
            at_input_stroke,
        }
    }

    /// Not assembled at `position`, distance error `error`.
    pub fn not_assembled(position: usize, error: f64) -> Self {
        Defect::NotAssembled {
            position,
            error: as_printed(Field::Distance, error),
        }
    }

    /// Stalled at the input value `at`.
    pub fn stalled(at: InputAt) -> Self {
        let (at_input_deg, at_input_stroke) = at.fields();
        Defect::Stalled {
            at_input_deg,
            at_input_stroke,
        }
    }

    /// Whether the defect's input value is a stroke (a linear actuator's).
    fn at_stroke(&self) -> bool {
        matches!(
            self,
            Defect::BranchDeadPoint {
                at_input_stroke: Some(_),
                ..
            } | Defect::DeadPoint {
                at_input_stroke: Some(_),
                ..
            } | Defect::Stalled {
                at_input_stroke: Some(_),
                ..
            }
        )
    }

    /// The sentence's literal pieces, with how each number between them is printed.
    fn template(&self) -> (&'static [&'static str], &'static [Field]) {
        use Field::{Degrees, Distance, Index};
        // A stroke input's defects say "at stroke", a length (problem units).
        let stroke = self.at_stroke();
        match self {
            Defect::BranchDeadPoint { .. } if stroke => (
                &[
                    "branch defect: position ",
                    " is not reached from position ",
                    ": dead point at stroke ",
                    "",
                ],
                &[Index, Index, Distance],
            ),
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
            Defect::DeadPoint { .. } if stroke => (&["dead point at stroke ", ""], &[Distance]),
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
            Defect::Stalled { .. } if stroke => (&["motion stalled at stroke ", ""], &[Distance]),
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
                at_input_stroke,
            } => vec![
                to as f64,
                from as f64,
                at_input_stroke.unwrap_or(at_input_deg),
            ],
            Defect::BranchModeChange { from, to, error } => vec![to as f64, error, from as f64],
            Defect::DeadPoint {
                at_input_deg,
                at_input_stroke,
            }
            | Defect::Stalled {
                at_input_deg,
                at_input_stroke,
            } => {
                vec![at_input_stroke.unwrap_or(at_input_deg)]
            }
            Defect::Order { from, to } => vec![from as f64, to as f64],
            Defect::NotAssembled { position, error } => vec![position as f64, error],
            Defect::NotAnalysed => Vec::new(),
        }
    }

    /// The case with these numbers (the inverse of [`Defect::numbers`]).
    fn with_numbers(&self, x: &[f64]) -> Self {
        let i = |k: usize| x[k] as usize;
        // The input value as the case has it: an angle, or a stroke (the angle then 0).
        let at = |v: f64| {
            if self.at_stroke() {
                (0.0, Some(v))
            } else {
                (v, None)
            }
        };
        match self {
            Defect::BranchDeadPoint { .. } => Defect::BranchDeadPoint {
                to: i(0),
                from: i(1),
                at_input_deg: at(x[2]).0,
                at_input_stroke: at(x[2]).1,
            },
            Defect::BranchModeChange { .. } => Defect::BranchModeChange {
                to: i(0),
                error: x[1],
                from: i(2),
            },
            Defect::DeadPoint { .. } => Defect::DeadPoint {
                at_input_deg: at(x[0]).0,
                at_input_stroke: at(x[0]).1,
            },
            Defect::Stalled { .. } => Defect::Stalled {
                at_input_deg: at(x[0]).0,
                at_input_stroke: at(x[0]).1,
            },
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
    const CASES: [Defect; 10] = [
        Defect::BranchDeadPoint {
            from: 0,
            to: 0,
            at_input_deg: 0.0,
            at_input_stroke: None,
        },
        Defect::BranchDeadPoint {
            from: 0,
            to: 0,
            at_input_deg: 0.0,
            at_input_stroke: Some(0.0),
        },
        Defect::BranchModeChange {
            from: 0,
            to: 0,
            error: 0.0,
        },
        Defect::DeadPoint {
            at_input_deg: 0.0,
            at_input_stroke: None,
        },
        Defect::DeadPoint {
            at_input_deg: 0.0,
            at_input_stroke: Some(0.0),
        },
        Defect::Order { from: 0, to: 0 },
        Defect::NotAssembled {
            position: 0,
            error: 0.0,
        },
        Defect::Stalled {
            at_input_deg: 0.0,
            at_input_stroke: None,
        },
        Defect::Stalled {
            at_input_deg: 0.0,
            at_input_stroke: Some(0.0),
        },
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

/// Where along the motion a defect lies: an input angle, or a linear actuator's stroke.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputAt {
    /// An input angle, radians from position 0.
    Angle(f64),
    /// A stroke, problem units from position 0.
    Stroke(f64),
}

impl InputAt {
    /// The value as a defect holds it, at the precision its sentence prints:
    /// `(at_input_deg, at_input_stroke)`, the angle 0 for a stroke.
    fn fields(self) -> (f64, Option<f64>) {
        match self {
            InputAt::Angle(a) => (as_printed(Field::Degrees, a.to_degrees()), None),
            InputAt::Stroke(s) => (0.0, Some(as_printed(Field::Distance, s))),
        }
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
                Defect::branch_dead_point(1, 2, InputAt::Angle(0.5)),
                "branch defect: position 2 is not reached from position 1: dead point at input 28.648°",
            ),
            (
                Defect::branch_dead_point(1, 2, InputAt::Stroke(0.5)),
                "branch defect: position 2 is not reached from position 1: dead point at stroke 5.000e-1",
            ),
            (
                Defect::dead_point(InputAt::Stroke(-0.123456)),
                "dead point at stroke -1.235e-1",
            ),
            (
                Defect::stalled(InputAt::Stroke(2.5)),
                "motion stalled at stroke 2.500e0",
            ),
            (
                Defect::branch_mode_change(0, 1, 1.23456e-4),
                "branch defect: at the input angle of position 1 the mechanism is in another assembly (off by 1.235e-4) than synthesized; reached from position 0",
            ),
            (
                Defect::dead_point(InputAt::Angle(-0.1)),
                "dead point at input -5.730°",
            ),
            (
                Defect::Order { from: 1, to: 2 },
                "order defect: the input turns back between positions 1 and 2",
            ),
            (
                Defect::not_assembled(2, 3.0),
                "not assembled at position 2 (distance error 3.000e0)",
            ),
            (
                Defect::stalled(InputAt::Angle(1.0)),
                "motion stalled at input 57.296°",
            ),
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
        // A stroke is no angle: the two read back as different cases.
        let stroke = Defect::parse("dead point at stroke 5.000e-1").unwrap();
        assert_eq!(
            stroke,
            Defect::DeadPoint {
                at_input_deg: 0.0,
                at_input_stroke: Some(0.5)
            }
        );
        assert_eq!(Defect::parse("something else"), None);
    }
}
