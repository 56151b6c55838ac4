use aero_host::cli::CliError;
use clap::Parser;
use std::io::Write;
use std::process::ExitCode;

/// Exit status when the command ran but a requested result is missing.
const EXIT_INCOMPLETE: u8 = 1;
/// Exit status for bad input or a failed command.
const EXIT_ERROR: u8 = 2;

fn main() -> ExitCode {
    let cli = aero_host::cli::Cli::parse();
    match aero_host::cli::run(&cli) {
        Ok(text) => print_output(&text).unwrap_or_else(|code| code),
        Err(CliError::Incomplete { output, message }) => {
            if let Err(code) = print_output(&output) {
                return code;
            }
            report_error(&message);
            ExitCode::from(EXIT_INCOMPLETE)
        }
        Err(error) => {
            report_error(&error.to_string());
            ExitCode::from(EXIT_ERROR)
        }
    }
}

/// Writes the result to stdout. A closed pipe (`| head`) ends the program
/// quietly with success: the reader has what it wanted. Any other write
/// error (`> /dev/full`) is an error, since the output was lost.
fn print_output(text: &str) -> Result<ExitCode, ExitCode> {
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|()| out.flush()) {
        Ok(()) => Ok(ExitCode::SUCCESS),
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Err(ExitCode::SUCCESS),
        Err(e) => {
            report_error(&format!("writing the output: {e}"));
            Err(ExitCode::from(EXIT_ERROR))
        }
    }
}

/// `eprintln!` panics when stderr is closed; a lost message is all we can do then.
fn report_error(message: &str) {
    let _ = writeln!(std::io::stderr(), "error: {message}");
}
