//! Plain-text layout of the tables: the width of the terminal and text
//! wrapped at word boundaries.

use std::io::IsTerminal;

/// The width to lay tables out in: the terminal's when stdout is one, else
/// `COLUMNS` if set, else 100.
pub fn width() -> usize {
    #[cfg(unix)]
    if std::io::stdout().is_terminal() {
        // SAFETY: TIOCGWINSZ fills the winsize struct it is given; a failure
        // leaves it zeroed, which is ignored below.
        let mut ws: libc::winsize = unsafe { std::mem::zeroed() };
        if unsafe { libc::ioctl(libc::STDOUT_FILENO, libc::TIOCGWINSZ, &mut ws) } == 0 && ws.ws_col >= 20 {
            return ws.ws_col as usize;
        }
    }
    std::env::var("COLUMNS").ok().and_then(|c| c.parse().ok()).filter(|&c: &usize| c >= 20).unwrap_or(100)
}

/// `text` cut into lines of at most `width` characters at spaces (a word
/// longer than the width is a line of its own, never cut).
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let lines = magswim::survey::summary::wrap(text, width);
    if lines.is_empty() { vec![String::new()] } else { lines }
}

/// Rows of a two-column table: the first column as wide as its longest
/// entry, the second wrapped at words into what is left of `width`, its
/// continuation lines aligned under it.
pub fn two_columns(rows: &[(String, String)], width: usize) -> String {
    let w = rows.iter().map(|(a, _)| a.chars().count()).max().unwrap_or(0);
    let rest = width.saturating_sub(w + 2).max(30);
    let mut out = String::new();
    for (a, b) in rows {
        for (k, line) in wrap(b, rest).into_iter().enumerate() {
            let first = if k == 0 { a.as_str() } else { "" };
            out.push_str(format!("{first:<w$}  {line}").trim_end());
            out.push('\n');
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_words_whole() {
        assert_eq!(wrap("a helix of the paper, appendix B", 12), ["a helix of", "the paper,", "appendix B"]);
        assert_eq!(wrap("unbreakable-word x", 5), ["unbreakable-word", "x"]);
        assert_eq!(wrap("", 5), [""]);
        let t = two_columns(&[("ab".into(), "one two three".into()), ("abcd".into(), "x".into())], 40);
        assert_eq!(t, "ab    one two three\nabcd  x\n");
        let t = two_columns(&[("ab".into(), "one two three four five six seven eight nine ten".into())], 36);
        assert_eq!(t, "ab  one two three four five six\n    seven eight nine ten\n");
    }
}
