//! The `magswim` command line. Errors print one line to stderr and exit
//! with status 2; `verify --strict` exits 1 when a claim is refuted.

mod cli;

fn main() {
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
