//! Neighbour lists for spheres: the discs' body (crates/granular/tests/lists/body.rs, its criteria in its header)
//! compiled against granular3d.
use granular3d as lib;

#[path = "../../granular/tests/lists/body.rs"]
mod body;
