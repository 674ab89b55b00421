//! The sead command.
fn main() {}
