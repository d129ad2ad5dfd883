//! Helpers shared by test binaries of this crate.

pub mod v1_poses;
