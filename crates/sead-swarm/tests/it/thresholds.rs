//! Each method reaches a documented threshold in at least 9 of 10 seeds (filled in below).
