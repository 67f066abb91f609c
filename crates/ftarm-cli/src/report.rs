//! Machine-readable reports of the measures (the CLI's `--json`): the core's report of one
//! configuration ([`ftarm::report`]), printed as it serialises.

pub use ftarm::report::ConfigReport as MeasureReport;
