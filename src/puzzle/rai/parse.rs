//! A reader for RAI's `.g` graph files: frames `name (parent) { key:value ... }`, `Include`,
//! comments, and the value kinds the manipulation-puzzle scenes use.
//!
//! Both dialects of this problem class are read (see docs/puzzle-format.md): the benchmark's
//! (`Include 'file'`, `Q:<t(..)>`) and robotic 0.4's (`Include: <file>`, `Q:"t(..)"`, matrices
//! `[a b; c d]`, `Edit name { .. }`, `Delete: name`). The reader notes which constructs of each
//! it met, in [`Graph::hints`].
//!
//! Frames defined twice are both kept, as robotic keeps them; `Edit` merges its attributes into
//! every earlier frame of that name and `Delete:` removes them all, as robotic does.
//!
//! The reader is lenient where RAI is (commas optional, `:` or `=`, stray closing brackets
//! after a value are skipped with a warning) and strict elsewhere: every error names the file
//! and line.

use std::path::{Path, PathBuf};

use super::lexer::{Lexer, Tok};
use crate::limits::{
    MAX_FILE_BYTES, MAX_FRAMES, MAX_INCLUDE_DEPTH, MAX_INCLUDED_FILES, MAX_NESTING,
};
use crate::puzzle::error::LoadError;

/// A value of a frame attribute.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A bare key: `{ contact }`.
    Flag,
    Number(f64),
    /// `[1 2 3]`, commas optional.
    Numbers(Vec<f64>),
    /// `[1 2; 3 4]`: a matrix, rows separated by `;` (robotic's 2 x n joint limits).
    Matrix {
        rows: usize,
        /// Row-major; every row has the same length.
        values: Vec<f64>,
    },
    /// `'text'` or `"text"`.
    Str(String),
    /// A bare word: `ssBox`, `transXY`.
    Ident(String),
    /// The inside of `<...>`: in the benchmark's dialect a transformation such as
    /// `t(1 2 0) d(90 0 0 1)` (robotic 0.4 reads it as a file name).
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
    /// The file of the key when it is not the frame's own (an `Edit` in another file).
    pub file: Option<PathBuf>,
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
    /// The frames in definition order, includes expanded in place and `Edit` / `Delete:`
    /// applied: the order of robotic's `Config.getFrames()`.
    pub frames: Vec<Frame>,
    /// Problems that were tolerated, each with its place.
    pub warnings: Vec<String>,
    /// What was read that has no bearing on the puzzle (shown under `-v`), each with its place.
    pub notes: Vec<String>,
    /// Constructs met that belong to one dialect only.
    pub hints: DialectHints,
    /// Frames, `Include`s, `Edit`s and `Delete:`s read so far, for [`MAX_FRAMES`].
    statements: usize,
}

/// Where constructs of one dialect only were met: `file:line: construct`.
#[derive(Debug, Default, Clone)]
pub struct DialectHints {
    /// The benchmark's (robotic before 0.4): `Include 'file'`, `Q:<t(..)>`.
    pub benchmark: Vec<String>,
    /// robotic 0.4's: `Include: <file>`, `Q:"t(..)"`, `[a; b]` matrices, `Edit`, `Delete:`.
    pub robotic: Vec<String>,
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
    /// How many `{ }` sets the parser is inside, in attribute values.
    nesting: usize,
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

    /// The frame name after a keyword (`Edit`, `Delete:`), or an error saying what was expected.
    fn name_after(&mut self, keyword: &str, line: usize, what: &str) -> Result<String, LoadError> {
        match self.bump() {
            Some(Tok::Word(n)) | Some(Tok::Str(n)) => Ok(n),
            _ => Err(err(
                self.path,
                line,
                Some(keyword.into()),
                format!("expected {what}"),
            )),
        }
    }

    /// What follows a frame's name: `(parents)` and `{ attrs }`, both optional.
    fn frame_rest(
        &mut self,
        name: &str,
        line: usize,
        warnings: &mut Vec<String>,
    ) -> Result<(Vec<String>, Vec<Attr>), LoadError> {
        let mut parents = Vec::new();
        if self.eat('(') {
            loop {
                match self.bump() {
                    Some(Tok::Word(w)) | Some(Tok::Str(w)) => parents.push(w),
                    Some(Tok::Punct(',')) => {}
                    Some(Tok::Punct(')')) => break,
                    other => {
                        let found = other
                            .as_ref()
                            .map_or("the end of the file".to_string(), describe);
                        return Err(err(
                            self.path,
                            line,
                            Some(format!("frame '{name}'")),
                            format!("expected a parent name or ')', found {found}"),
                        ));
                    }
                }
            }
        }
        let attrs = if self.eat('{') {
            self.attrs(name, warnings)?
        } else {
            Vec::new()
        };
        Ok((parents, attrs))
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
                    out.push(Attr {
                        key,
                        value,
                        line,
                        file: None,
                    });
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
            Some(Tok::Punct('{')) => {
                if self.nesting >= MAX_NESTING {
                    return Err(err(
                        self.path,
                        line,
                        field(),
                        format!("sets nested deeper than {MAX_NESTING}"),
                    ));
                }
                self.nesting += 1;
                let attrs = self.attrs(frame, warnings);
                self.nesting -= 1;
                Ok(Value::Set(attrs?))
            }
            Some(Tok::Punct('[')) => {
                let mut xs = Vec::new();
                // Row lengths of a `;`-separated matrix, the last row still open.
                let mut rows: Vec<usize> = Vec::new();
                loop {
                    match self.bump() {
                        Some(Tok::Num(x)) => xs.push(x),
                        Some(Tok::Punct(',')) => {}
                        Some(Tok::Punct(';')) => rows.push(xs.len()),
                        Some(Tok::Punct(']')) => {
                            if rows.is_empty() {
                                return Ok(Value::Numbers(xs));
                            }
                            rows.push(xs.len());
                            return matrix(&rows, xs).map_err(|m| err(self.path, line, field(), m));
                        }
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

/// `Delete: name` at `here`: removes every frame of that name read so far, as robotic does.
fn delete(g: &mut Graph, name: &str, here: &str) {
    g.hints.robotic.push(format!("{here}: Delete: {name}"));
    let before = g.frames.len();
    g.frames.retain(|f| f.name != name);
    match before - g.frames.len() {
        0 => g.warnings.push(format!(
            "{here}: Delete: no frame '{name}' defined before this line; nothing deleted"
        )),
        n => g
            .notes
            .push(format!("{here}: Delete: removed {n} frame(s) '{name}'")),
    }
}

/// `Edit name (parents) { attrs }` at `here` in `path`: merges the attributes into every frame of
/// that name read so far (later keys win) and sets the parent if one is given, as robotic does.
fn edit(
    g: &mut Graph,
    name: &str,
    parents: Vec<String>,
    attrs: Vec<Attr>,
    path: &Path,
    here: &str,
) {
    g.hints.robotic.push(format!("{here}: Edit {name}"));
    let mut hit = 0;
    for f in g.frames.iter_mut().filter(|f| f.name == name) {
        hit += 1;
        if !parents.is_empty() {
            f.parents = parents.clone();
        }
        let own = f.file == path;
        f.attrs.extend(attrs.iter().cloned().map(|mut a| {
            if !own {
                a.file = Some(path.to_path_buf());
            }
            a
        }));
    }
    if hit == 0 {
        g.warnings.push(format!(
            "{here}: Edit: no frame '{name}' defined before this line; nothing edited"
        ));
    } else {
        g.notes
            .push(format!("{here}: Edit: changed {hit} frame(s) '{name}'"));
    }
}

/// A matrix from its values and the running counts at each row end; rows must be equal.
fn matrix(ends: &[usize], values: Vec<f64>) -> Result<Value, String> {
    let mut start = 0;
    let mut width = None;
    for &end in ends {
        let n = end - start;
        if n == 0 && end == values.len() && width.is_some() {
            break; // a trailing ';' before ']'
        }
        match width {
            None => width = Some(n),
            Some(w) if w != n => {
                return Err(format!(
                    "a matrix's rows must have the same length: one has {w} numbers, another {n}"
                ));
            }
            Some(_) => {}
        }
        start = end;
    }
    let w = width.unwrap_or(0);
    let rows = values.len().checked_div(w).unwrap_or(0);
    Ok(Value::Matrix { rows, values })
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

/// Reads a `.g` file and the files it includes, from the file system.
pub fn read_graph(path: &Path) -> Result<Graph, LoadError> {
    read_graph_with(path, &|p: &Path| {
        crate::fsutil::read_text_limited(p, MAX_FILE_BYTES)
    })
}

/// Reads a `.g` file and the files it includes through `read`, which returns a file's text or
/// why it cannot (an in-memory file set, say). At most [`MAX_INCLUDED_FILES`] files and
/// [`MAX_FILE_BYTES`] bytes in all are read, nested at most [`MAX_INCLUDE_DEPTH`] deep.
pub fn read_graph_with(path: &Path, read: ReadFile<'_>) -> Result<Graph, LoadError> {
    let mut g = Graph::default();
    let mut r = Reading {
        read,
        files: 0,
        bytes: 0,
    };
    read_into(path, &mut g, &mut r, 0, None)?;
    Ok(g)
}

/// Reads `.g` text as if it were the file `path` (includes resolve relative to it).
pub fn parse_graph_str(text: &str, path: &Path) -> Result<Graph, LoadError> {
    let mut g = Graph::default();
    let mut r = Reading {
        read: &|p: &Path| crate::fsutil::read_text_limited(p, MAX_FILE_BYTES),
        files: 1,
        bytes: text.len() as u64,
    };
    parse_into(text, path, &mut g, &mut r, 0)?;
    Ok(g)
}

/// How a `.g` reader gets a file's text: `Ok(text)` or `Err(why not)`.
pub type ReadFile<'a> = &'a dyn Fn(&Path) -> Result<String, String>;

/// What one scene's reading has used so far.
struct Reading<'a> {
    read: ReadFile<'a>,
    files: usize,
    bytes: u64,
}

fn read_into(
    path: &Path,
    g: &mut Graph,
    r: &mut Reading<'_>,
    depth: usize,
    from: Option<(&Path, usize)>,
) -> Result<(), LoadError> {
    let refuse = |msg: String| match from {
        Some((file, line)) => err(
            file,
            line,
            Some("Include".into()),
            format!("cannot read included file {}: {msg}", path.display()),
        ),
        None => LoadError::file(path, msg),
    };
    if r.files >= MAX_INCLUDED_FILES {
        return Err(refuse(format!(
            "the scene reads more than {MAX_INCLUDED_FILES} files in all (docs/limits.md)"
        )));
    }
    let text = (r.read)(path).map_err(refuse)?;
    r.files += 1;
    r.bytes += text.len() as u64;
    if r.bytes > MAX_FILE_BYTES {
        return Err(refuse(format!(
            "the scene and its includes have more than {MAX_FILE_BYTES} bytes in all (docs/limits.md)"
        )));
    }
    parse_into(&text, path, g, r, depth)
}

fn parse_into(
    text: &str,
    path: &Path,
    g: &mut Graph,
    r: &mut Reading<'_>,
    depth: usize,
) -> Result<(), LoadError> {
    let toks = tokenize(text, path)?;
    let mut p = Parser {
        toks,
        pos: 0,
        path,
        last_line: 1,
        nesting: 0,
    };
    while let Some(tok) = p.peek().cloned() {
        let line = p.line();
        if matches!(&tok, Tok::Word(_) | Tok::Str(_) | Tok::Punct('(' | '{')) {
            g.statements += 1;
            if g.statements > MAX_FRAMES {
                return Err(err(
                    path,
                    line,
                    None,
                    format!(
                        "more than {MAX_FRAMES} frames, Edit and Delete statements (docs/limits.md)"
                    ),
                ));
            }
        }
        let here = || format!("{}:{line}", path.display());
        match tok {
            Tok::Word(w) if w == "Include" => {
                p.bump();
                let _ = p.eat(':') || p.eat('=');
                let file = match p.bump() {
                    Some(Tok::Str(f)) => {
                        g.hints.benchmark.push(format!("{}: Include '{f}'", here()));
                        f
                    }
                    Some(Tok::Transform(f)) => {
                        g.hints
                            .robotic
                            .push(format!("{}: Include: <{}>", here(), f.trim()));
                        f.trim().to_string()
                    }
                    _ => {
                        return Err(err(
                            path,
                            line,
                            Some("Include".into()),
                            "expected a file name after Include: <file> or 'file'",
                        ));
                    }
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
                read_into(&base.join(&file), g, r, depth + 1, Some((path, line)))?;
            }
            Tok::Word(w) if w == "Delete" => {
                p.bump();
                if !(p.eat(':') || p.eat('=')) {
                    return Err(err(
                        path,
                        line,
                        Some("Delete".into()),
                        "expected 'Delete: name' (robotic reads no other form)",
                    ));
                }
                let name = p.name_after("Delete", line, "the name of the frame to delete")?;
                delete(g, &name, &here());
            }
            Tok::Word(w) if w == "Edit" => {
                p.bump();
                let name = p.name_after(
                    "Edit",
                    line,
                    "the name of the frame to edit: Edit name { key:value }",
                )?;
                let (parents, attrs) = p.frame_rest(&name, line, &mut g.warnings)?;
                edit(g, &name, parents, attrs, path, &here());
            }
            Tok::Word(_) | Tok::Str(_) | Tok::Punct('(') | Tok::Punct('{') => {
                let name = match tok {
                    Tok::Word(w) | Tok::Str(w) => {
                        p.bump();
                        w
                    }
                    _ => String::new(),
                };
                let (parents, attrs) = p.frame_rest(&name, line, &mut g.warnings)?;
                if let Some(first) = g.frames.iter().find(|f| f.name == name && !name.is_empty()) {
                    g.notes.push(format!(
                        "{}: frame '{name}' defined a second time (first at {}:{}): both are \
                         kept, as robotic keeps them; a parent named '{name}' is the first",
                        here(),
                        first.file.display(),
                        first.line
                    ));
                }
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
