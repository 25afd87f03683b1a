//! A reader for RAI's `.g` graph files: frames `name (parent) { key:value ... }`, `Include`,
//! comments, and the value kinds the manipulation-puzzle scenes use.
//!
//! The reader is lenient where RAI is (commas optional, `:` or `=`, stray closing brackets
//! after a value are skipped with a warning) and strict elsewhere: every error names the file
//! and line.

use std::path::{Path, PathBuf};

use crate::puzzle::error::LoadError;

/// Deepest `Include` nesting accepted; deeper is taken as a cycle.
const MAX_INCLUDE_DEPTH: usize = 16;

/// A value of a frame attribute.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A bare key: `{ contact }`.
    Flag,
    Number(f64),
    /// `[1 2 3]`, commas optional.
    Numbers(Vec<f64>),
    /// `'text'` or `"text"`.
    Str(String),
    /// A bare word: `ssBox`, `transXY`.
    Ident(String),
    /// The inside of `<...>`: a transformation such as `t(1 2 0) d(90 0 0 1)`.
    Transform(String),
    /// A nested set `{ object table }` or `{ a:1 }`.
    Set(Vec<Attr>),
    /// `(a b)`: a list of words.
    Words(Vec<String>),
}

/// One `key:value` of a frame.
#[derive(Debug, Clone, PartialEq)]
pub struct Attr {
    pub key: String,
    pub value: Value,
    /// 1-based line of the key.
    pub line: usize,
}

/// A frame: `name (parent) { attrs }`.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    pub name: String,
    pub parents: Vec<String>,
    pub attrs: Vec<Attr>,
    /// The file the frame was read from (an included file, possibly).
    pub file: PathBuf,
    /// 1-based line of the frame's name.
    pub line: usize,
}

impl Frame {
    /// The attribute `key`; a later occurrence overrides an earlier one, as in RAI.
    pub fn get(&self, key: &str) -> Option<&Attr> {
        self.attrs.iter().rev().find(|a| a.key == key)
    }
}

/// Everything read from a file and its includes, in order.
#[derive(Debug, Default)]
pub struct Graph {
    pub frames: Vec<Frame>,
    /// Problems that were tolerated, each with its place.
    pub warnings: Vec<String>,
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Word(String),
    Num(f64),
    Str(String),
    Transform(String),
    Punct(char),
}

struct Lexer<'a> {
    chars: std::iter::Peekable<std::str::CharIndices<'a>>,
    text: &'a str,
    line: usize,
}

fn is_word_char(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | '/' | '+')
}

impl<'a> Lexer<'a> {
    fn new(text: &'a str) -> Self {
        Self {
            chars: text.char_indices().peekable(),
            text,
            line: 1,
        }
    }

    /// The next token with its line, `Ok(None)` at the end.
    fn next(&mut self) -> Result<Option<(Tok, usize)>, (usize, String)> {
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

/// The tokens of a file, all at once (the files are small).
fn tokenize(text: &str, path: &Path) -> Result<Vec<(Tok, usize)>, LoadError> {
    let mut lx = Lexer::new(text);
    let mut toks = Vec::new();
    loop {
        match lx.next() {
            Ok(Some(t)) => toks.push(t),
            Ok(None) => return Ok(toks),
            Err((line, msg)) => return Err(err(path, line, None, msg)),
        }
    }
}

fn err(path: &Path, line: usize, field: Option<String>, msg: impl Into<String>) -> LoadError {
    LoadError {
        path: path.to_path_buf(),
        line: Some(line),
        column: None,
        field,
        message: msg.into(),
    }
}

struct Parser<'a> {
    toks: Vec<(Tok, usize)>,
    pos: usize,
    path: &'a Path,
    last_line: usize,
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }

    fn line(&self) -> usize {
        self.toks.get(self.pos).map_or(self.last_line, |t| t.1)
    }

    fn bump(&mut self) -> Option<Tok> {
        let t = self.toks.get(self.pos).cloned();
        if let Some((_, l)) = &t {
            self.last_line = *l;
        }
        self.pos += 1;
        t.map(|t| t.0)
    }

    fn eat(&mut self, c: char) -> bool {
        if self.peek() == Some(&Tok::Punct(c)) {
            self.pos += 1;
            true
        } else {
            false
        }
    }

    fn fail<T>(&self, field: Option<String>, msg: impl Into<String>) -> Result<T, LoadError> {
        Err(err(self.path, self.line(), field, msg))
    }

    /// Attributes up to the closing `}` (consumed).
    fn attrs(&mut self, frame: &str, warnings: &mut Vec<String>) -> Result<Vec<Attr>, LoadError> {
        let mut out = Vec::new();
        loop {
            let line = self.line();
            match self.bump() {
                None => {
                    return self.fail(
                        Some(format!("frame '{frame}'")),
                        "'{' not closed by '}' before the end of the file",
                    );
                }
                Some(Tok::Punct('}')) => return Ok(out),
                Some(Tok::Punct(',' | ';')) => {}
                Some(Tok::Punct(c @ (']' | ')'))) => {
                    warnings.push(format!(
                        "{}:{line}: frame '{frame}': stray '{c}' ignored",
                        self.path.display()
                    ));
                }
                Some(Tok::Word(key)) | Some(Tok::Str(key)) => {
                    let value = if self.eat(':') || self.eat('=') {
                        self.value(frame, &key, warnings)?
                    } else {
                        Value::Flag
                    };
                    out.push(Attr { key, value, line });
                }
                Some(t) => {
                    return Err(err(
                        self.path,
                        line,
                        Some(format!("frame '{frame}'")),
                        format!("expected a key, found {}", describe(&t)),
                    ));
                }
            }
        }
    }

    fn value(
        &mut self,
        frame: &str,
        key: &str,
        warnings: &mut Vec<String>,
    ) -> Result<Value, LoadError> {
        let field = || Some(format!("frame '{frame}': {key}"));
        let line = self.line();
        match self.bump() {
            Some(Tok::Num(x)) => Ok(Value::Number(x)),
            Some(Tok::Str(s)) => Ok(Value::Str(s)),
            Some(Tok::Word(w)) => Ok(Value::Ident(w)),
            Some(Tok::Transform(t)) => Ok(Value::Transform(t)),
            Some(Tok::Punct('{')) => Ok(Value::Set(self.attrs(frame, warnings)?)),
            Some(Tok::Punct('[')) => {
                let mut xs = Vec::new();
                loop {
                    match self.bump() {
                        Some(Tok::Num(x)) => xs.push(x),
                        Some(Tok::Punct(',' | ';')) => {}
                        Some(Tok::Punct(']')) => return Ok(Value::Numbers(xs)),
                        Some(t) => {
                            return Err(err(
                                self.path,
                                self.last_line,
                                field(),
                                format!("expected a number or ']', found {}", describe(&t)),
                            ));
                        }
                        None => {
                            return Err(err(
                                self.path,
                                line,
                                field(),
                                "'[' not closed by ']' before the end of the file",
                            ));
                        }
                    }
                }
            }
            Some(Tok::Punct('(')) => {
                let mut ws = Vec::new();
                loop {
                    match self.bump() {
                        Some(Tok::Word(w)) | Some(Tok::Str(w)) => ws.push(w),
                        Some(Tok::Punct(',')) => {}
                        Some(Tok::Punct(')')) => return Ok(Value::Words(ws)),
                        Some(t) => {
                            return Err(err(
                                self.path,
                                self.last_line,
                                field(),
                                format!("expected a name or ')', found {}", describe(&t)),
                            ));
                        }
                        None => {
                            return Err(err(
                                self.path,
                                line,
                                field(),
                                "'(' not closed by ')' before the end of the file",
                            ));
                        }
                    }
                }
            }
            Some(t) => Err(err(
                self.path,
                line,
                field(),
                format!("expected a value, found {}", describe(&t)),
            )),
            None => Err(err(
                self.path,
                line,
                field(),
                "expected a value, found the end of the file",
            )),
        }
    }
}

fn describe(t: &Tok) -> String {
    match t {
        Tok::Word(w) => format!("'{w}'"),
        Tok::Num(x) => format!("the number {x}"),
        Tok::Str(s) => format!("the string '{s}'"),
        Tok::Transform(s) => format!("'<{s}>'"),
        Tok::Punct(c) => format!("'{c}'"),
    }
}

/// Reads a `.g` file and the files it includes.
pub fn read_graph(path: &Path) -> Result<Graph, LoadError> {
    let mut g = Graph::default();
    read_into(path, &mut g, 0, None)?;
    Ok(g)
}

/// Reads `.g` text as if it were the file `path` (includes resolve relative to it).
pub fn parse_graph_str(text: &str, path: &Path) -> Result<Graph, LoadError> {
    let mut g = Graph::default();
    parse_into(text, path, &mut g, 0)?;
    Ok(g)
}

fn read_into(
    path: &Path,
    g: &mut Graph,
    depth: usize,
    from: Option<(&Path, usize)>,
) -> Result<(), LoadError> {
    let text = std::fs::read_to_string(path).map_err(|e| match from {
        Some((file, line)) => err(
            file,
            line,
            None,
            format!("cannot read included file {}: {e}", path.display()),
        ),
        None => LoadError::file(path, format!("cannot read: {e}")),
    })?;
    parse_into(&text, path, g, depth)
}

fn parse_into(text: &str, path: &Path, g: &mut Graph, depth: usize) -> Result<(), LoadError> {
    let toks = tokenize(text, path)?;
    let mut p = Parser {
        toks,
        pos: 0,
        path,
        last_line: 1,
    };
    while let Some(tok) = p.peek().cloned() {
        let line = p.line();
        match tok {
            Tok::Word(w) if w == "Include" => {
                p.bump();
                p.eat(':');
                p.eat('=');
                let Some(Tok::Str(file)) = p.bump() else {
                    return Err(err(
                        path,
                        line,
                        Some("Include".into()),
                        "expected a quoted file name after Include",
                    ));
                };
                if depth >= MAX_INCLUDE_DEPTH {
                    return Err(err(
                        path,
                        line,
                        Some("Include".into()),
                        format!(
                            "includes nested deeper than {MAX_INCLUDE_DEPTH}: is there a cycle?"
                        ),
                    ));
                }
                let base = path.parent().unwrap_or(Path::new(""));
                read_into(&base.join(&file), g, depth + 1, Some((path, line)))?;
            }
            Tok::Word(_) | Tok::Str(_) | Tok::Punct('(') | Tok::Punct('{') => {
                let name = match tok {
                    Tok::Word(w) | Tok::Str(w) => {
                        p.bump();
                        w
                    }
                    _ => String::new(),
                };
                let mut parents = Vec::new();
                if p.eat('(') {
                    loop {
                        match p.bump() {
                            Some(Tok::Word(w)) | Some(Tok::Str(w)) => parents.push(w),
                            Some(Tok::Punct(',')) => {}
                            Some(Tok::Punct(')')) => break,
                            other => {
                                let found = other
                                    .as_ref()
                                    .map_or("the end of the file".to_string(), describe);
                                return Err(err(
                                    path,
                                    line,
                                    Some(format!("frame '{name}'")),
                                    format!("expected a parent name or ')', found {found}"),
                                ));
                            }
                        }
                    }
                }
                let attrs = if p.eat('{') {
                    p.attrs(&name, &mut g.warnings)?
                } else {
                    Vec::new()
                };
                g.frames.push(Frame {
                    name,
                    parents,
                    attrs,
                    file: path.to_path_buf(),
                    line,
                });
            }
            Tok::Punct(c @ (']' | ')' | '}' | ',' | ';')) => {
                p.bump();
                g.warnings
                    .push(format!("{}:{line}: stray '{c}' ignored", path.display()));
            }
            other => {
                return Err(err(
                    path,
                    line,
                    None,
                    format!("expected a frame or Include, found {}", describe(&other)),
                ));
            }
        }
    }
    Ok(())
}
