//! Where the toolkit meets the machine and other programs.

pub mod system_needs;
