use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = aero_host::cli::Cli::parse();
    match aero_host::cli::run(&cli) {
        Ok(text) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(2)
        }
    }
}
