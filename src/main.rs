//! `gaitlab`: the command line; everything lives in [`gaitlab::cli`].

fn main() -> std::process::ExitCode {
    gaitlab::cli::main()
}
