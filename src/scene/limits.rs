//! Limits on the YAML text of a scene (or sweep, or `--set` value), checked before the YAML
//! parser reads it: its size, and how deeply it nests. The parser's time grows with the
//! square of the depth (100 kB of `[` took 25 s), so the depth is found by a linear scan.

use super::error::{Origin, Problem, SceneError};

/// The largest scene file (bytes): the shipped scenes and sweeps are under 4 kB.
pub const MAX_BYTES: u64 = 1 << 20;

/// The deepest nesting (block indentation levels, sequence entries and flow brackets
/// together): the shipped scenes and sweeps reach at most 8 (tests/it/scene_checks.rs).
pub const MAX_DEPTH: usize = 32;

/// Rejects a text larger than [`MAX_BYTES`] or nested deeper than [`MAX_DEPTH`].
pub fn check_text(text: &str) -> Result<(), SceneError> {
    check_size(text.len() as u64)?;
    match too_deep(text) {
        Some((line, column)) => Err(whole(Origin::Text { line, column }, depth_message())),
        None => Ok(()),
    }
}

/// Rejects a file of `bytes` bytes before it is read.
pub fn check_size(bytes: u64) -> Result<(), SceneError> {
    if bytes > MAX_BYTES {
        return Err(whole(
            Origin::Unplaced,
            format!("{bytes} bytes, above the size limit of {MAX_BYTES} bytes (1 MiB) for a scene"),
        ));
    }
    Ok(())
}

/// What a text nested too deeply is told.
pub(super) fn depth_message() -> String {
    format!(
        "nested deeper than the depth limit of {MAX_DEPTH} levels (indentation, list entries and brackets)"
    )
}

fn whole(origin: Origin, message: String) -> SceneError {
    SceneError { field: String::new(), origin, problem: Problem::Message(message) }
}

/// Line and column (from 1) where `text` first nests deeper than [`MAX_DEPTH`], if it does.
///
/// Conservative: it may count a level the parser would not (a bracket inside a plain scalar,
/// indentation inside a flow collection) but never misses one. Quoted scalars, comments and
/// the lines of block scalars (`|`, `>`) hold no levels and are skipped.
pub(super) fn too_deep(text: &str) -> Option<(usize, usize)> {
    // Columns of the open block nodes, innermost last.
    let mut indents: Vec<usize> = Vec::new();
    let mut flow = 0usize;
    let mut quote: Option<char> = None;
    // The indentation of the line that opened a block scalar: deeper lines are its text.
    let mut block_scalar: Option<usize> = None;
    for (l, line) in text.lines().enumerate() {
        let chars: Vec<char> = line.chars().collect();
        let indent = chars.iter().take_while(|&&c| c == ' ').count();
        let blank = indent == chars.len();
        let mut k = 0;
        if quote.is_none() {
            if let Some(parent) = block_scalar {
                if blank || indent > parent {
                    continue;
                }
                block_scalar = None;
            }
            if blank || chars[indent] == '#' {
                continue;
            }
            // Each `- ` or `? ` opens one more block node on the same line.
            k = indent;
            loop {
                while indents.last().is_some_and(|&open| open >= k) {
                    indents.pop();
                }
                indents.push(k);
                if indents.len() + flow > MAX_DEPTH {
                    return Some((l + 1, k + 1));
                }
                let marker = matches!(chars[k], '-' | '?') && chars.get(k + 1).is_none_or(|&c| c == ' ');
                if !marker {
                    break;
                }
                k += 1;
                while chars.get(k) == Some(&' ') {
                    k += 1;
                }
                if k == chars.len() {
                    break;
                }
            }
        }
        while k < chars.len() {
            let c = chars[k];
            let after_space = k == 0 || matches!(chars[k - 1], ' ' | '\t');
            match quote {
                Some('\'') if c == '\'' => {
                    // '' is a quote inside a single-quoted scalar.
                    if chars.get(k + 1) == Some(&'\'') {
                        k += 1;
                    } else {
                        quote = None;
                    }
                }
                Some('"') if c == '\\' => k += 1,
                Some('"') if c == '"' => quote = None,
                Some(_) => {}
                None => match c {
                    '#' if after_space => break,
                    '\'' | '"' if k == 0 || matches!(chars[k - 1], ' ' | '\t' | '[' | '{' | ',' | ':') => {
                        quote = Some(c)
                    }
                    '[' | '{' => {
                        flow += 1;
                        if indents.len() + flow > MAX_DEPTH {
                            return Some((l + 1, k + 1));
                        }
                    }
                    ']' | '}' => flow = flow.saturating_sub(1),
                    _ => {}
                },
            }
            k += 1;
        }
        // `key: |`, `- >-`, `key: |2 # text`: the deeper lines that follow are the scalar's.
        let head: String = chars[..k.min(chars.len())].iter().collect();
        let token = head.trim_end().rsplit([' ', '\t']).next().unwrap_or("");
        if quote.is_none()
            && flow == 0
            && token.starts_with(['|', '>'])
            && token[1..].chars().all(|c| matches!(c, '-' | '+' | '1'..='9'))
        {
            block_scalar = Some(indent);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn depth_ok(text: &str) -> bool {
        too_deep(text).is_none()
    }

    #[test]
    fn brackets_indentation_and_list_entries_each_count() {
        let nested = |n: usize| format!("a: {}1{}\n", "[".repeat(n), "]".repeat(n));
        assert!(depth_ok(&nested(MAX_DEPTH - 1)));
        assert_eq!(too_deep(&nested(MAX_DEPTH)), Some((1, 3 + MAX_DEPTH)));
        let indented: String = (0..MAX_DEPTH).map(|k| format!("{}k{k}:\n", " ".repeat(k))).collect();
        assert!(depth_ok(&indented));
        assert_eq!(
            too_deep(&format!("{indented}{}deep: 1\n", " ".repeat(MAX_DEPTH))),
            Some((MAX_DEPTH + 1, MAX_DEPTH + 1))
        );
        let dashes = |n: usize| format!("{}x\n", "- ".repeat(n));
        assert!(depth_ok(&dashes(MAX_DEPTH - 1)));
        assert!(!depth_ok(&dashes(MAX_DEPTH)));
        // Closed brackets give their levels back.
        assert!(depth_ok(&nested(20).repeat(100)));
    }

    #[test]
    fn quotes_comments_and_block_scalars_hold_no_levels() {
        let many = "[".repeat(100);
        assert!(depth_ok(&format!("a: '{many} it''s'\nb: \"{many} \\\" {many}\"\n")));
        assert!(depth_ok(&format!("a: 1  # {many}\n# {many}\n")));
        assert!(depth_ok(&format!("a: |\n  {many}\n\n  'x\nb: >- # text\n    {many}\nc: 1\n")));
        // A quote inside a plain scalar opens nothing, so the brackets after it still count.
        assert!(!depth_ok(&format!("a: it's {many}\n")));
        // Back at the key's indentation the block scalar has ended.
        assert!(!depth_ok(&format!("a: |\n  text\nb: {many}\n")));
    }
}
