//! Neighbour lists for discs: the shared body (tests/lists/body.rs, its criteria in its header).
use granular as lib;

#[path = "lists/body.rs"]
mod body;
