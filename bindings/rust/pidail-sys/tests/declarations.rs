//! pidail-sys declares exactly the functions and enum values the headers do.
//!
//! The headers (include/pidail/*.h) are parsed crudely: after removing
//! comments, every `PIDAIL_API <return type> pidail_name(<params>);` is a
//! function, and every `NAME = VALUE` inside an `enum { ... }` a constant.
//! The C types are translated mechanically into the Rust spelling the sys
//! crate uses (`const float*` -> `*const f32`, `size_t` -> `usize`, ...) and
//! compared with this crate's own source text, declaration by declaration.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../..")
}

fn strip_c_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while !rest.is_empty() {
        if let Some(after) = rest.strip_prefix("/*") {
            rest = after.find("*/").map_or("", |end| &after[end + 2..]);
            out.push(' ');
        } else if let Some(after) = rest.strip_prefix("//") {
            rest = after.find('\n').map_or("", |end| &after[end..]);
        } else {
            let c = rest.chars().next().unwrap();
            out.push(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

fn header_text() -> String {
    let dir = repository().join("include/pidail");
    let mut paths: Vec<PathBuf> = fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {}", dir.display(), e))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().map_or(false, |x| x == "h"))
        .collect();
    paths.sort();
    assert!(!paths.is_empty(), "no headers in {}", dir.display());
    paths.iter().map(|p| strip_c_comments(&fs::read_to_string(p).unwrap())).collect::<Vec<_>>().join("\n")
}

fn sys_source_text() -> String {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths: Vec<PathBuf> = fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).collect();
    paths.sort();
    paths
        .iter()
        .filter(|p| p.extension().map_or(false, |x| x == "rs"))
        .map(|p| fs::read_to_string(p).unwrap())
        .collect::<Vec<_>>()
        .join("\n")
}

/// The headers' declarations: their text without preprocessor lines (which
/// define PIDAIL_API itself, among others), continuation lines included.
fn header_declarations() -> String {
    let mut out = String::new();
    let mut continued = false;
    for line in header_text().lines() {
        let directive = continued || line.trim_start().starts_with('#');
        continued = directive && line.trim_end().ends_with('\\');
        if !directive {
            out.push_str(line);
            out.push('\n');
        }
    }
    out
}

/// The text between the parenthesis at `open` and its match.
fn parenthesised(text: &str, open: usize) -> &str {
    let mut depth = 0;
    for (i, c) in text[open..].char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 {
                    return &text[open + 1..open + i];
                }
            }
            _ => {}
        }
    }
    panic!("unbalanced parentheses after: {}", &text[open..open.saturating_add(60).min(text.len())]);
}

/// Splits at top-level commas, dropping empty pieces (a trailing comma).
fn split_params(text: &str) -> Vec<String> {
    let (mut depth, mut current, mut parts) = (0, String::new(), Vec::new());
    for c in text.chars() {
        match c {
            '(' | '<' | '[' => depth += 1,
            ')' | '>' | ']' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(std::mem::take(&mut current));
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    parts.push(current);
    parts.into_iter().map(|p| p.split_whitespace().collect::<Vec<_>>().join(" ")).filter(|p| !p.is_empty()).collect()
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// A C type as the sys crate writes it: `const T*` is `*const T`, `T*` is `*mut T`.
fn rust_type(c_type: &str) -> String {
    let compact = c_type.replace('*', " * ");
    let tokens: Vec<&str> = compact.split_whitespace().collect();
    let stars = tokens.iter().filter(|t| **t == "*").count();
    let is_const = tokens.first() == Some(&"const");
    let base = tokens.iter().find(|t| **t != "const" && **t != "*").copied().unwrap_or("");
    let base = match base {
        "int32_t" | "pidail_status" => {
            if base == "pidail_status" {
                "pidail_status"
            } else {
                "i32"
            }
        }
        "int64_t" => "i64",
        "uint8_t" => "u8",
        "uint32_t" => "u32",
        "uint64_t" => "u64",
        "size_t" => "usize",
        "float" => "f32",
        "double" => "f64",
        "bool" => "bool",
        "char" => "c_char",
        "void" => "c_void",
        other => other,
    };
    let mut out = String::new();
    for level in 0..stars {
        // Only the pointee of the innermost pointer carries the leading const.
        out.push_str(if level == stars - 1 && is_const { "*const " } else { "*mut " });
    }
    out.push_str(base);
    out
}

/// name -> (parameter types, return type) from the headers.
fn header_functions() -> BTreeMap<String, (Vec<String>, String)> {
    let text = header_declarations();
    let mut out = BTreeMap::new();
    let mut rest = text.as_str();
    while let Some(at) = rest.find("PIDAIL_API") {
        let decl = &rest[at + "PIDAIL_API".len()..];
        let open = decl.find('(').expect("a PIDAIL_API declaration has a parameter list");
        let head = decl[..open].trim_end();
        let name_start = head.rfind(|c: char| !is_ident(c)).map_or(0, |i| i + 1);
        let name = head[name_start..].to_string();
        let ret = head[..name_start].trim();
        let params = parenthesised(decl, open);
        let types = if params.trim() == "void" || params.trim().is_empty() {
            Vec::new()
        } else {
            split_params(params)
                .iter()
                .map(|p| {
                    // Drop the parameter's name: the identifier at its end.
                    let cut = p.rfind(|c: char| !is_ident(c)).map_or(0, |i| i + 1);
                    rust_type(&p[..cut])
                })
                .collect()
        };
        let ret = if ret == "void" { String::new() } else { rust_type(ret) };
        assert!(name.starts_with("pidail_"), "odd declaration name {:?}", name);
        out.insert(name, (types, ret));
        rest = &decl[open..];
    }
    out
}

/// name -> (parameter types, return type) from the sys crate's `pub fn` declarations.
fn rust_functions() -> BTreeMap<String, (Vec<String>, String)> {
    let text = sys_source_text();
    let mut out = BTreeMap::new();
    let mut rest = text.as_str();
    while let Some(at) = rest.find("pub fn pidail_") {
        let decl = &rest[at + "pub fn ".len()..];
        let open = decl.find('(').unwrap();
        let name = decl[..open].to_string();
        let params = parenthesised(decl, open);
        let after = &decl[open + params.len() + 2..];
        let end = after.find(';').expect("an extern declaration ends with ;");
        let ret = after[..end].trim();
        let ret = ret.strip_prefix("->").map_or(String::new(), |r| r.split_whitespace().collect::<Vec<_>>().join(" "));
        let types = split_params(params)
            .iter()
            .map(|p| p.split_once(':').map_or(p.as_str(), |(_, t)| t).trim().to_string())
            .collect();
        assert!(out.insert(name.clone(), (types, ret)).is_none(), "{} is declared twice", name);
        rest = after;
    }
    out
}

#[test]
fn every_header_function_is_declared_with_its_signature() {
    let c = header_functions();
    let rust = rust_functions();
    // A parser that lost most declarations would pass the comparison below vacuously.
    assert!(c.len() >= 80, "the header parser found only {} functions; the C API exports over 80", c.len());
    let mut problems = Vec::new();
    for (name, signature) in &c {
        match rust.get(name) {
            None => problems.push(format!("{}: declared in the headers, missing from pidail-sys", name)),
            Some(r) if r != signature => {
                problems.push(format!("{}: headers say {:?}, pidail-sys says {:?}", name, signature, r))
            }
            Some(_) => {}
        }
    }
    for name in rust.keys().filter(|n| !c.contains_key(*n)) {
        problems.push(format!("{}: declared in pidail-sys but not in the headers", name));
    }
    assert!(problems.is_empty(), "declaration mismatches:\n  {}", problems.join("\n  "));
}

/// Every `NAME = VALUE` in the headers' enums.
fn header_enum_values() -> BTreeMap<String, i64> {
    let text = header_declarations();
    let mut out = BTreeMap::new();
    let mut rest = text.as_str();
    while let Some(at) = rest.find("enum ") {
        let after = &rest[at..];
        let (open, close) = match (after.find('{'), after.find('}')) {
            (Some(o), Some(c)) if o < c && !after[..o].contains(';') => (o, c),
            _ => {
                rest = &after[5..];
                continue;
            }
        };
        for item in after[open + 1..close].split(',') {
            if let Some((name, value)) = item.split_once('=') {
                out.insert(name.trim().to_string(), value.trim().parse::<i64>().expect("integer enum values"));
            }
        }
        rest = &after[close..];
    }
    out
}

/// Every `pub const PIDAIL_NAME: type = VALUE;` with an integer literal value.
fn rust_const_values() -> BTreeMap<String, i64> {
    let text = sys_source_text();
    text.lines()
        .filter_map(|line| line.trim().strip_prefix("pub const PIDAIL_"))
        .filter_map(|rest| {
            let (name, rest) = rest.split_once(':')?;
            let value = rest.split_once('=')?.1.trim().trim_end_matches(';');
            Some((format!("PIDAIL_{}", name.trim()), value.parse::<i64>().ok()?))
        })
        .collect()
}

#[test]
fn every_enum_value_matches_the_headers() {
    let c = header_enum_values();
    let rust = rust_const_values();
    assert!(c.len() > 40, "found only {} enum values in the headers", c.len());
    let problems: Vec<String> = c
        .iter()
        .filter(|(name, value)| rust.get(*name) != Some(value))
        .map(|(name, value)| format!("{} = {} in the headers, {:?} in pidail-sys", name, value, rust.get(name)))
        .collect();
    assert!(problems.is_empty(), "enum mismatches:\n  {}", problems.join("\n  "));
}

#[test]
fn version_constants_match_the_headers_and_the_library() {
    let text = header_text();
    let define = |name: &str| -> String {
        let at = text.find(&format!("#define {} ", name)).unwrap_or_else(|| panic!("no #define {}", name));
        text[at..].lines().next().unwrap().split_whitespace().nth(2).unwrap().to_string()
    };
    assert_eq!(define("PIDAIL_VERSION_MAJOR"), pidail_sys::PIDAIL_VERSION_MAJOR.to_string());
    assert_eq!(define("PIDAIL_VERSION_MINOR"), pidail_sys::PIDAIL_VERSION_MINOR.to_string());
    assert_eq!(define("PIDAIL_VERSION_PATCH"), pidail_sys::PIDAIL_VERSION_PATCH.to_string());
    assert_eq!(define("PIDAIL_VERSION_STRING"), format!("\"{}\"", pidail_sys::PIDAIL_VERSION_STRING));
    assert_eq!(define("PIDAIL_SEED_NONE"), "UINT64_MAX");
    assert_eq!(pidail_sys::PIDAIL_SEED_NONE, u64::MAX);
    // SAFETY: no arguments, no preconditions.
    unsafe {
        assert_eq!(pidail_sys::pidail_abi_version(), pidail_sys::PIDAIL_ABI_VERSION);
        assert_eq!(pidail_sys::pidail_version_number(), pidail_sys::PIDAIL_VERSION_NUMBER);
    }
}
