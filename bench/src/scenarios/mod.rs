//! One module per scenario.

pub mod game;
pub mod seed;
pub mod vacuum;

#[cfg(test)]
mod agree;
