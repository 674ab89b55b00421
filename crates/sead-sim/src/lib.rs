//! sead-sim (skeleton)
