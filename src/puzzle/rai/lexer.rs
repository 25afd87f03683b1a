//! The tokens of RAI's `.g` graph files: words, numbers, quoted strings, `<..>` contents and
//! punctuation, each with its 1-based line; `#` starts a comment to the end of the line.

#[derive(Debug, Clone, PartialEq)]
pub(super) enum Tok {
    Word(String),
    Num(f64),
    Str(String),
    Transform(String),
    Punct(char),
}

pub(super) struct Lexer<'a> {
    chars: std::iter::Peekable<std::str::CharIndices<'a>>,
    text: &'a str,
    line: usize,
}

fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | '/' | '+')
}

impl<'a> Lexer<'a> {
    pub(super) fn new(text: &'a str) -> Self {
        Self {
            chars: text.char_indices().peekable(),
            text,
            line: 1,
        }
    }

    /// The next token with its line, `Ok(None)` at the end.
    pub(super) fn next(&mut self) -> Result<Option<(Tok, usize)>, (usize, String)> {
        loop {
            let Some(&(i, c)) = self.chars.peek() else {
                return Ok(None);
            };
            match c {
                '\n' => {
                    self.line += 1;
                    self.chars.next();
                }
                c if c.is_whitespace() => {
                    self.chars.next();
                }
                '#' => {
                    while let Some(&(_, c)) = self.chars.peek() {
                        if c == '\n' {
                            break;
                        }
                        self.chars.next();
                    }
                }
                '\'' | '"' => {
                    let line = self.line;
                    self.chars.next();
                    let mut s = String::new();
                    loop {
                        match self.chars.next() {
                            Some((_, q)) if q == c => break,
                            Some((_, '\\')) => match self.chars.next() {
                                Some((_, 'n')) => s.push('\n'),
                                Some((_, e)) if e != '\n' => s.push(e),
                                _ => return Err((line, "string not closed on its line".into())),
                            },
                            Some((_, '\n')) => {
                                return Err((line, "string not closed on its line".into()));
                            }
                            Some((_, ch)) => s.push(ch),
                            None => {
                                return Err((
                                    line,
                                    "string not closed before the end of the file".into(),
                                ));
                            }
                        }
                    }
                    return Ok(Some((Tok::Str(s), line)));
                }
                '<' => {
                    let line = self.line;
                    self.chars.next();
                    let mut s = String::new();
                    loop {
                        match self.chars.next() {
                            Some((_, '>')) => break,
                            Some((_, '\n')) => {
                                self.line += 1;
                                s.push(' ');
                            }
                            Some((_, ch)) => s.push(ch),
                            None => {
                                return Err((
                                    line,
                                    "'<' not closed by '>' before the end of the file".into(),
                                ));
                            }
                        }
                    }
                    return Ok(Some((Tok::Transform(s), line)));
                }
                '{' | '}' | '(' | ')' | '[' | ']' | ':' | '=' | ',' | ';' => {
                    self.chars.next();
                    return Ok(Some((Tok::Punct(c), self.line)));
                }
                c if is_word_char(c) => {
                    let start = i;
                    let mut end = i;
                    while let Some(&(j, ch)) = self.chars.peek() {
                        if !is_word_char(ch) {
                            break;
                        }
                        end = j + ch.len_utf8();
                        self.chars.next();
                    }
                    let w = &self.text[start..end];
                    let looks_numeric = w.starts_with(|c: char| c.is_ascii_digit())
                        || (w.len() > 1
                            && w.starts_with(['-', '+', '.'])
                            && w[1..].starts_with(|c: char| c.is_ascii_digit() || c == '.'));
                    let tok = match (looks_numeric, w.parse::<f64>()) {
                        (true, Ok(x)) => Tok::Num(x),
                        _ => Tok::Word(w.to_string()),
                    };
                    return Ok(Some((tok, self.line)));
                }
                other => return Err((self.line, format!("unexpected character '{other}'"))),
            }
        }
    }
}
