//! sead-ppg (skeleton)
