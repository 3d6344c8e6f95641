//! Energy: the power balance, the battery, and the aircraft's total energy.

mod balance;

pub use balance::{Balance, BalanceOptions, Battery, BatteryOptions};
