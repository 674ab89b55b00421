//! sead-rendezvous (skeleton)
