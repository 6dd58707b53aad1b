//! README quotes the guide: its simulator speed is the "simulating" row of the guide's
//! accuracy-and-speed table (docs/guide/accuracy-and-speed.md), the one source of that figure,
//! with a link to the table, so a new measurement entered there cannot leave README behind.

use std::path::Path;

/// The numbers in `text`: runs of digits with `,` and `.` inside, and a trailing `×` kept (so
/// "5.4×" is not "5.4"); digits glued to a letter before them ("f32") are not numbers.
fn numbers(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let glued = i > 0 && chars[i - 1].is_alphanumeric();
        if chars[i].is_ascii_digit() && !glued {
            let mut j = i;
            while j < chars.len()
                && (chars[j].is_ascii_digit()
                    || ((chars[j] == ',' || chars[j] == '.')
                        && chars.get(j + 1).is_some_and(char::is_ascii_digit)))
            {
                j += 1;
            }
            if chars.get(j) == Some(&'×') {
                j += 1;
            }
            out.push(chars[i..j].iter().collect());
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// The "how fast" cell of the table row whose first cell is `topic`.
fn how_fast(table: &str, topic: &str) -> Option<String> {
    table.lines().find_map(|l| {
        let cells: Vec<&str> = l
            .trim()
            .trim_matches('|')
            .split('|')
            .map(str::trim)
            .collect();
        (cells.len() >= 3 && cells[0] == topic).then(|| cells[2].to_string())
    })
}

/// README's numbered finding that mentions the simulator's steps/s, as one line.
fn readme_speed_item(readme: &str) -> Option<String> {
    let mut items: Vec<String> = Vec::new();
    for l in readme.lines() {
        let t = l.trim_start();
        let numbered = t
            .split_once(". ")
            .is_some_and(|(k, _)| k.parse::<u32>().is_ok());
        if numbered {
            items.push(t.to_string());
        } else if l.starts_with("   ") && !t.is_empty() {
            if let Some(last) = items.last_mut() {
                last.push(' ');
                last.push_str(t);
            }
        } else {
            items.push(String::new());
        }
    }
    items.into_iter().find(|i| i.contains("steps/s"))
}

#[test]
fn readme_quotes_the_speed_table() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let table = std::fs::read_to_string(root.join("docs/guide/accuracy-and-speed.md")).unwrap();
    let readme = std::fs::read_to_string(root.join("README.md")).unwrap();
    let cell = how_fast(&table, "simulating").expect("the table has a simulating row");
    let item = readme_speed_item(&readme).expect("README states the simulator's speed");
    assert!(
        item.contains("(docs/guide/accuracy-and-speed.md#how-accurate-how-fast)"),
        "README's speed links the table: {item}"
    );
    let quoted = numbers(&item);
    let source = numbers(&cell);
    assert!(source.len() >= 3, "{cell}");
    for x in &source {
        assert!(
            quoted.contains(x),
            "README lacks the table's {x} ({cell}): {item}"
        );
    }
}

#[test]
fn the_number_reader_keeps_separators_and_factors_and_skips_names() {
    assert_eq!(
        numbers("12,200 steps/s at N = 20 (5.4× numpy, 3.06× JAX in f32)."),
        ["12,200", "20", "5.4×", "3.06×"]
    );
    let t = "| topic | accurate | fast |\n|---|---|---|\n| simulating | x | 1,000 steps/s |\n";
    assert_eq!(how_fast(t, "simulating").as_deref(), Some("1,000 steps/s"));
    assert_eq!(how_fast(t, "lattice"), None);
    let r = "4. **A**: one\n   two.\n5. **B**: 3 steps/s\n   ([t](x.md)).\n\n## Next\n";
    assert_eq!(
        readme_speed_item(r).as_deref(),
        Some("5. **B**: 3 steps/s ([t](x.md)).")
    );
}
