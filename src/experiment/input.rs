//! Reading experiment and base files within fixed resource limits, before the typed parse sees
//! them: regular files only, at most [`MAX_FILE_BYTES`], UTF-8 (a byte-order mark is skipped),
//! nesting at most [`MAX_DEPTH`] levels, and at most [`MAX_NODES`] values and
//! [`MAX_EXPANDED_BYTES`] of text after YAML aliases (`*name`) are expanded. docs/experiments.md
//! ("Limits") states the same numbers.

use serde::de::{self, DeserializeSeed, Deserializer, MapAccess, SeqAccess, Visitor};
use std::cell::Cell;
use std::fmt;
use std::io::Read;
use std::path::Path;

/// The largest experiment or base file read.
pub const MAX_FILE_BYTES: u64 = 1 << 20;
/// The deepest nesting of mappings and lists.
pub const MAX_DEPTH: usize = 32;
/// The most values (scalars, lists, mappings) of a file once its aliases are expanded.
pub const MAX_NODES: usize = 100_000;
/// The most text (bytes of all scalars) of a file once its aliases are expanded.
pub const MAX_EXPANDED_BYTES: usize = 4 << 20;

/// What is wrong with a file, where (1-based line and column), and what to do.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub line: Option<usize>,
    pub column: Option<usize>,
    pub message: String,
    pub hint: Option<String>,
}

impl Problem {
    fn new(message: impl Into<String>, hint: impl Into<String>) -> Problem {
        Problem {
            line: None,
            column: None,
            message: message.into(),
            hint: Some(hint.into()),
        }
    }

    fn at(mut self, line: usize, column: usize) -> Problem {
        self.line = Some(line);
        self.column = Some(column);
        self
    }
}

/// The text of an experiment or base file: a regular file (never a directory, FIFO or device) of
/// at most [`MAX_FILE_BYTES`], in UTF-8; a leading byte-order mark is dropped.
pub(super) fn read_text(path: &Path) -> Result<String, Problem> {
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => Problem::new(
            "the file does not exist",
            "check the path; experiment files are *.yaml files such as experiments/03-single-crack.yaml",
        ),
        _ => Problem::new(
            format!("cannot read the file: {e}"),
            "check the path and its permissions",
        ),
    })?;
    if meta.is_dir() {
        return Err(Problem::new(
            "this is a directory, not an experiment file",
            "name the *.yaml files, or use `gearcrack report --experiments DIR` for a directory",
        ));
    }
    let not_regular = || {
        Problem::new(
            "this is not a regular file (a FIFO, device or socket)",
            "name a *.yaml file saved on disk",
        )
    };
    if !meta.is_file() {
        return Err(not_regular());
    }
    let too_big = |len: u64| {
        Problem::new(
            format!(
                "the file has {len} bytes, more than the {MAX_FILE_BYTES} bytes an experiment file may have"
            ),
            "experiment files are short; split the study into several files",
        )
    };
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_big(meta.len()));
    }
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        // never block on a FIFO swapped in after the check above
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(rustix::fs::OFlags::NONBLOCK.bits() as i32);
    }
    let file = options.open(path).map_err(|e| {
        Problem::new(
            format!("cannot read the file: {e}"),
            "check its permissions",
        )
    })?;
    if !file.metadata().is_ok_and(|m| m.is_file()) {
        return Err(not_regular());
    }
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Problem::new(format!("cannot read the file: {e}"), "check the file"))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_big(bytes.len() as u64));
    }
    decode(&bytes)
}

/// The text of a file's bytes: at most [`MAX_FILE_BYTES`], UTF-8, without a byte-order mark.
pub(super) fn decode(bytes: &[u8]) -> Result<String, Problem> {
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(Problem::new(
            format!(
                "the file has {} bytes, more than the {MAX_FILE_BYTES} bytes an experiment file may have",
                bytes.len()
            ),
            "experiment files are short; split the study into several files",
        ));
    }
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    match std::str::from_utf8(bytes) {
        Ok(s) => Ok(s.to_string()),
        Err(e) => {
            let before = &bytes[..e.valid_up_to()];
            let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
            let start = before
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(0, |i| i + 1);
            let column = String::from_utf8_lossy(&before[start..]).chars().count() + 1;
            Err(Problem::new(
                "the file is not UTF-8 text (an invalid byte here)",
                "save the file as UTF-8; YAML experiment files are plain text",
            )
            .at(line, column))
        }
    }
}

/// Checks, before the YAML parser sees it, what would cost it unbounded time or memory (flow
/// nesting deeper than [`MAX_DEPTH`]), then, with a parse that keeps nothing, the nesting depth
/// and the size after alias expansion. Syntax errors are left to the typed parse, which reports
/// them with the same parser.
pub(super) fn check_text(text: &str) -> Result<(), Problem> {
    if text
        .lines()
        .all(|l| l.trim().is_empty() || l.trim_start().starts_with('#'))
    {
        return Err(Problem::new(
            "the file is empty (only blank lines or comments)",
            "an experiment needs at least `title`, `base`, `sweeps` and `outputs`; see docs/experiments.md",
        ));
    }
    flow_depth(text)?;
    let budget = Budget::default();
    match Count(&budget).deserialize(serde_yaml::Deserializer::from_str(text)) {
        Ok(()) => Ok(()),
        Err(e) => match budget.exceeded.take() {
            Some(mut p) => {
                if let Some(l) = e.location() {
                    p = p.at(l.line(), l.column());
                }
                Err(p)
            }
            None => Ok(()),
        },
    }
}

/// Flow collections (`[...]`, `{...}`) nested deeper than [`MAX_DEPTH`], found by a scan that
/// skips quoted text and comments.
fn flow_depth(text: &str) -> Result<(), Problem> {
    let mut depth = 0usize;
    // quoted text may span lines
    let mut quote: Option<char> = None;
    for (i, line) in text.lines().enumerate() {
        let mut prev = ' ';
        let mut chars = line.chars().enumerate().peekable();
        while let Some((col, c)) = chars.next() {
            match quote {
                Some('"') if c == '\\' => {
                    chars.next();
                }
                Some(q) if c == q => {
                    // '' inside a single-quoted string is a quote
                    if q == '\'' && chars.peek().is_some_and(|&(_, n)| n == '\'') {
                        chars.next();
                    } else {
                        quote = None;
                    }
                }
                Some(_) => {}
                None => {
                    let token_start = prev.is_whitespace() || "[{,:".contains(prev);
                    match c {
                        '#' if prev.is_whitespace() => break,
                        '"' | '\'' if token_start => quote = Some(c),
                        '[' | '{' => {
                            depth += 1;
                            if depth > MAX_DEPTH {
                                return Err(depth_problem().at(i + 1, col + 1));
                            }
                        }
                        ']' | '}' => depth = depth.saturating_sub(1),
                        _ => {}
                    }
                }
            }
            prev = c;
        }
    }
    Ok(())
}

fn depth_problem() -> Problem {
    Problem::new(
        format!("the YAML nests deeper than {MAX_DEPTH} levels"),
        "experiment files need a few levels of nesting; flatten the lists and mappings",
    )
}

#[derive(Default)]
struct Budget {
    nodes: Cell<usize>,
    bytes: Cell<usize>,
    depth: Cell<usize>,
    exceeded: Cell<Option<Problem>>,
}

impl Budget {
    fn tick<E: de::Error>(&self, bytes: usize) -> Result<(), E> {
        self.nodes.set(self.nodes.get() + 1);
        self.bytes.set(self.bytes.get().saturating_add(bytes));
        if self.nodes.get() > MAX_NODES {
            return self.fail(Problem::new(
                format!(
                    "the YAML holds more than {MAX_NODES} values once its aliases (`*name`) are expanded"
                ),
                "write the values out instead of repeating anchors, and keep lists short",
            ));
        }
        if self.bytes.get() > MAX_EXPANDED_BYTES {
            return self.fail(Problem::new(
                format!(
                    "the YAML holds more than {MAX_EXPANDED_BYTES} bytes of text once its aliases (`*name`) are expanded"
                ),
                "write the values out instead of repeating anchors",
            ));
        }
        Ok(())
    }

    fn fail<E: de::Error>(&self, p: Problem) -> Result<(), E> {
        let msg = p.message.clone();
        self.exceeded.set(Some(p));
        Err(E::custom(msg))
    }

    fn enter<E: de::Error>(&self) -> Result<(), E> {
        self.tick(0)?;
        self.depth.set(self.depth.get() + 1);
        if self.depth.get() > MAX_DEPTH {
            return self.fail(depth_problem());
        }
        Ok(())
    }

    fn leave(&self) {
        self.depth.set(self.depth.get() - 1);
    }
}

/// Visits every value (aliases replayed by the parser) and keeps nothing.
#[derive(Clone, Copy)]
struct Count<'a>(&'a Budget);

impl<'de> DeserializeSeed<'de> for Count<'_> {
    type Value = ();
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Count<'_> {
    type Value = ();
    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("any YAML value")
    }
    fn visit_bool<E: de::Error>(self, _: bool) -> Result<(), E> {
        self.0.tick(1)
    }
    fn visit_i64<E: de::Error>(self, _: i64) -> Result<(), E> {
        self.0.tick(8)
    }
    fn visit_u64<E: de::Error>(self, _: u64) -> Result<(), E> {
        self.0.tick(8)
    }
    fn visit_f64<E: de::Error>(self, _: f64) -> Result<(), E> {
        self.0.tick(8)
    }
    fn visit_str<E: de::Error>(self, s: &str) -> Result<(), E> {
        self.0.tick(s.len())
    }
    fn visit_unit<E: de::Error>(self) -> Result<(), E> {
        self.0.tick(0)
    }
    fn visit_none<E: de::Error>(self) -> Result<(), E> {
        self.0.tick(0)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        self.deserialize(d)
    }
    fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<(), D::Error> {
        self.deserialize(d)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        self.0.enter()?;
        while seq.next_element_seed(self)?.is_some() {}
        self.0.leave();
        Ok(())
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<(), A::Error> {
        self.0.enter()?;
        while map.next_key_seed(self)?.is_some() {
            map.next_value_seed(self)?;
        }
        self.0.leave();
        Ok(())
    }
    fn visit_enum<A: de::EnumAccess<'de>>(self, data: A) -> Result<(), A::Error> {
        // a tagged value `!tag value`
        use de::VariantAccess;
        let ((), variant) = data.variant_seed(self)?;
        variant.newtype_variant_seed(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Instant;

    #[test]
    fn bounded_reads() {
        let dir = tempfile::tempdir().unwrap();
        let p = |n: &str| dir.path().join(n);
        assert!(
            read_text(&p("missing.yaml"))
                .unwrap_err()
                .message
                .contains("does not exist")
        );
        assert!(
            read_text(dir.path())
                .unwrap_err()
                .message
                .contains("directory")
        );
        std::fs::write(p("big.yaml"), vec![b'#'; MAX_FILE_BYTES as usize + 1]).unwrap();
        assert!(
            read_text(&p("big.yaml"))
                .unwrap_err()
                .message
                .contains("bytes")
        );
        std::fs::write(p("bom.yaml"), b"\xEF\xBB\xBFtitle: t\n").unwrap();
        assert_eq!(read_text(&p("bom.yaml")).unwrap(), "title: t\n");
        std::fs::write(p("latin1.yaml"), b"title: t\nx: caf\xE9\n").unwrap();
        let e = read_text(&p("latin1.yaml")).unwrap_err();
        assert_eq!((e.line, e.column), (Some(2), Some(7)), "{e:?}");
        assert!(
            read_text(Path::new("/dev/zero"))
                .unwrap_err()
                .message
                .contains("regular")
        );
        #[cfg(unix)]
        {
            let fifo = p("fifo.yaml");
            assert!(
                std::process::Command::new("mkfifo")
                    .arg(&fifo)
                    .status()
                    .unwrap()
                    .success()
            );
            assert!(read_text(&fifo).unwrap_err().message.contains("regular"));
        }
    }

    #[test]
    fn depth_and_expansion_are_bounded_and_quick() {
        let deep_flow = format!("a: {}1{}\n", "[".repeat(100_000), "]".repeat(100_000));
        let t = Instant::now();
        let e = check_text(&deep_flow).unwrap_err();
        assert!(e.message.contains("nests deeper"), "{e:?}");
        assert_eq!((e.line, e.column), (Some(1), Some(4 + MAX_DEPTH)));
        let deep_maps = format!("a: {}1{}\n", "{b: ".repeat(100_000), "}".repeat(100_000));
        assert!(
            check_text(&deep_maps)
                .unwrap_err()
                .message
                .contains("nests deeper")
        );
        let deep_block = format!(
            "a:\n{}\n",
            (0..200)
                .map(|i| format!("{}b{i}:", " ".repeat(i + 1)))
                .collect::<Vec<_>>()
                .join("\n")
        );
        assert!(
            check_text(&deep_block)
                .unwrap_err()
                .message
                .contains("nests deeper")
        );
        let compact = format!("a: \n  {}1\n", "- ".repeat(100_000));
        let e = check_text(&compact);
        assert!(e.is_err_and(|e| e.message.contains("nests deeper")));
        // one string repeated: 100 kB of file, 10 MB expanded (within the parser's own limit)
        let amp = format!(
            "a: &a \"{}\"\nb: [{}]\n",
            "x".repeat(100_000),
            vec!["*a"; 100].join(", ")
        );
        let e = check_text(&amp).unwrap_err();
        assert!(e.message.contains("bytes of text"), "{e:?}");
        // the classic billion laughs: the parser's own limit, left to the typed parse
        let mut laughs = String::from("a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n");
        for (x, y) in ["ab", "bc", "cd", "de", "ef", "fg", "gh", "hi"]
            .iter()
            .map(|p| (&p[..1], &p[1..]))
        {
            laughs.push_str(&format!(
                "{y}: &{y} [{}]\n",
                vec![format!("*{x}"); 9].join(", ")
            ));
        }
        check_text(&laughs).unwrap();
        assert!(serde_yaml::from_str::<serde_yaml::Value>(&laughs).is_err());
        let list = format!(
            "a: &a [{}]\nb: [{}]\n",
            vec!["1"; 1000].join(", "),
            vec!["*a"; 200].join(", ")
        );
        assert!(check_text(&list).unwrap_err().message.contains("values"));
        assert!(t.elapsed().as_secs_f64() < 5.0, "{:?}", t.elapsed());
        // fine: a few aliases, quoted brackets, comments with brackets
        check_text("a: &a [1, 2]\nb: *a\nc: \"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\" # [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\n").unwrap();
        for f in std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/experiments")).unwrap() {
            let p = f.unwrap().path();
            if p.is_file() {
                check_text(&read_text(&p).unwrap()).unwrap();
            }
        }
        check_text(
            &read_text(Path::new(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/experiments/base/paper.yaml"
            )))
            .unwrap(),
        )
        .unwrap();
        assert!(
            check_text("# only a comment\n\n")
                .unwrap_err()
                .message
                .contains("empty")
        );
        // syntax errors are left to the typed parse
        check_text("a: [1, 2\n").unwrap();
    }
}
