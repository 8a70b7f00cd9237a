//! The `cosine-astar` command-line interface.
fn main() {}
