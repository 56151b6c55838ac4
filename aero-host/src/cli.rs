//! Command-line definitions; each subcommand delegates to a library module.
