#!/usr/bin/env bash
# The project's test command (README): formatting, lints, and every test in
# release mode (the solvers' verification cases are too slow in debug).
set -euo pipefail
cd "$(dirname "$0")"
cargo fmt --all -- --check
cargo clippy --workspace --all-targets -- -D warnings
cargo test --workspace --release
