//! The `sphfsi` program: its command line is [`cli`].

mod cli;

fn main() -> std::process::ExitCode {
    cli::main()
}
