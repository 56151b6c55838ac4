use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = aero_host::cli::Cli::parse();
    match aero_host::cli::run(&cli) {
        Ok(text) => {
            println!("{text}");
            ExitCode::SUCCESS
        }
        Err(aero_host::cli::CliError::Rejected { output, message }) => {
            println!("{output}");
            eprintln!("error: {message}");
            ExitCode::from(1)
        }
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::from(2)
        }
    }
}
