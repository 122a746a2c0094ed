//! The `magswim` command line. Errors print one line to stderr and exit
//! with status 2 (a bad command line: clap's own message, with the
//! subcommand's usage, also status 2); `verify --strict` exits 1 when a
//! claim is refuted.

mod cli;

fn main() {
    // `magswim … | head` should end quietly, as other command-line tools do,
    // not panic on a closed pipe
    #[cfg(unix)]
    // SAFETY: restoring the default disposition of SIGPIPE before any thread
    // starts is the documented use of signal(2).
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let code = match cli::run() {
        Ok(code) => code,
        Err(e) => {
            let msg = format!("{e:#}").replace('\n', "; ");
            eprintln!("magswim: error: {msg}");
            2
        }
    };
    std::process::exit(code);
}
