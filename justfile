# Tasks for people (CI calls cargo directly, see .ci/run). Install just with `cargo install just --locked`.

# Build everything in release.
build:
    cargo build --release --workspace

# The README's test command (the Rust tests, then the Python package in a fresh venv).
test:
    scripts/test-all

# Criterion benchmarks of the iteration core (not run in CI).
bench:
    cargo bench -p wingrock-benches

# Format check and clippy with warnings as errors, including benches.
lint:
    cargo fmt --all --check
    cargo clippy --workspace --all-targets -- -D warnings

# API docs with equations (KaTeX header from docs/).
doc:
    cargo doc --workspace --no-deps

# The README's main job.
main:
    cargo run --release -p wingrock-cli -- sweep fixtures/delta80_table_sweep.toml --out out/table

# Everything CI runs.
ci:
    bash .ci/run
