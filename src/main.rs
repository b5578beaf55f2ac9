//! The native binary: the app in a window, or the teachers' command line.

use clap::Parser;

fn main() {
    std::process::exit(lousa::cli::run(lousa::cli::Cli::parse()));
}
