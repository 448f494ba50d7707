//! Lines and whitespace-separated words of a text model file, with
//! 1-based line numbers for error messages.
//!
//! Every step consumes at least one byte, so a pass over the input is
//! linear in its length whatever the bytes are.

/// Splits text into lines at `\n` (a trailing `\r` is dropped), numbering
/// them from 1.
#[derive(Clone, Debug)]
pub(crate) struct Lines<'a> {
    rest: &'a [u8],
    number: u32,
    done: bool,
}

impl<'a> Lines<'a> {
    pub(crate) fn new(text: &'a [u8]) -> Self {
        Self { rest: text, number: 0, done: false }
    }
}

impl<'a> Iterator for Lines<'a> {
    type Item = (u32, &'a [u8]);

    fn next(&mut self) -> Option<(u32, &'a [u8])> {
        if self.done {
            return None;
        }
        self.number = self.number.saturating_add(1);
        let (line, rest) = match self.rest.iter().position(|&c| c == b'\n') {
            Some(i) => (&self.rest[..i], &self.rest[i + 1..]),
            None => {
                self.done = true;
                (self.rest, &[][..])
            }
        };
        self.rest = rest;
        Some((self.number, line.strip_suffix(b"\r").unwrap_or(line)))
    }
}

/// Whether `c` separates words (ASCII whitespace, including `\r`).
pub(crate) fn is_space(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\r' | b'\n' | 0x0b | 0x0c)
}

/// The words of one line (or of any text), split at whitespace.
#[derive(Clone, Debug)]
pub(crate) struct Words<'a> {
    rest: &'a [u8],
}

impl<'a> Words<'a> {
    pub(crate) fn new(text: &'a [u8]) -> Self {
        Self { rest: text }
    }
}

impl<'a> Iterator for Words<'a> {
    type Item = &'a [u8];

    fn next(&mut self) -> Option<&'a [u8]> {
        let start = self.rest.iter().position(|&c| !is_space(c))?;
        let rest = &self.rest[start..];
        let end = rest.iter().position(|&c| is_space(c)).unwrap_or(rest.len());
        self.rest = &rest[end..];
        Some(&rest[..end])
    }
}

/// Words across lines, each with the number of the line it is on.
#[derive(Clone, Debug)]
pub(crate) struct Tokens<'a> {
    lines: Lines<'a>,
    words: Words<'a>,
    line: u32,
}

impl<'a> Tokens<'a> {
    pub(crate) fn new(text: &'a [u8]) -> Self {
        Self { lines: Lines::new(text), words: Words::new(&[]), line: 0 }
    }

    /// The line of the last token returned, or of the end of the input once
    /// the tokens are exhausted.
    pub(crate) fn line(&self) -> u32 {
        self.line.max(1)
    }

    /// Drops the rest of the current line (e.g. a solid's name).
    pub(crate) fn skip_rest_of_line(&mut self) {
        self.words = Words::new(&[]);
    }
}

impl<'a> Iterator for Tokens<'a> {
    type Item = (u32, &'a [u8]);

    fn next(&mut self) -> Option<(u32, &'a [u8])> {
        loop {
            if let Some(w) = self.words.next() {
                return Some((self.line, w));
            }
            let (n, line) = self.lines.next()?;
            self.line = n;
            self.words = Words::new(line);
        }
    }
}

/// ASCII case-insensitive comparison of a word with a keyword.
pub(crate) fn is_keyword(word: &[u8], keyword: &str) -> bool {
    word.eq_ignore_ascii_case(keyword.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_words_and_tokens() {
        let text = b"solid a b\r\n  facet  normal\n\n\tx";
        let lines: heapless::Vec<_, 8> = Lines::new(text).collect();
        assert_eq!(lines.len(), 4);
        assert_eq!(lines[0], (1, &b"solid a b"[..]));
        assert_eq!(lines[3], (4, &b"\tx"[..]));
        let mut t = Tokens::new(text);
        assert_eq!(t.next(), Some((1, &b"solid"[..])));
        t.skip_rest_of_line();
        assert_eq!(t.next(), Some((2, &b"facet"[..])));
        assert_eq!(t.next(), Some((2, &b"normal"[..])));
        assert_eq!(t.next(), Some((4, &b"x"[..])));
        assert_eq!(t.next(), None);
        assert_eq!(t.line(), 4);
        assert!(is_keyword(b"Endfacet", "endfacet"));
    }
}
