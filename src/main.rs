//! The native binary: the app in a window, or the teachers' command line.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match lousa::cli::parse(&args) {
        Ok(command) => std::process::exit(lousa::cli::run(command)),
        Err(message) => {
            eprintln!("{message}\n\n{}", lousa::cli::USAGE);
            std::process::exit(2);
        }
    }
}
