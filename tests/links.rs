//! Links that hold: every relative link and image in README.md and docs/ (the guide included, the
//! built book excluded) points at a file that exists, and every `#anchor` names a heading of its
//! target as GitHub slugs it; inside docs/guide/, where mdBook renders the same files as a book,
//! also as mdBook slugs it. Markdown is read with pulldown-cmark, so links inside code are not links.

use pulldown_cmark::{Event, HeadingLevel, Options, Parser, Tag, TagEnd};
use std::collections::{BTreeMap, HashSet};
use std::path::{Component, Path, PathBuf};

/// A link or image found in a markdown file.
#[derive(Debug, Clone, PartialEq)]
struct Link {
    dest: String,
    image: bool,
}

/// What a markdown file offers and points at: its links, and its headings' text in order.
struct Doc {
    links: Vec<Link>,
    headings: Vec<String>,
    /// `id="…"` and `name="…"` attributes of raw HTML in the file.
    html_ids: Vec<String>,
}

fn parse(text: &str) -> Doc {
    let mut doc = Doc {
        links: Vec::new(),
        headings: Vec::new(),
        html_ids: Vec::new(),
    };
    let mut heading: Option<String> = None;
    let opts = Options::ENABLE_TABLES | Options::ENABLE_STRIKETHROUGH;
    for ev in Parser::new_ext(text, opts) {
        match ev {
            Event::Start(Tag::Heading { .. }) => heading = Some(String::new()),
            Event::End(TagEnd::Heading(_)) => doc.headings.extend(heading.take()),
            Event::Text(t) | Event::Code(t) => {
                if let Some(h) = heading.as_mut() {
                    h.push_str(&t);
                }
            }
            Event::Start(Tag::Link { dest_url, .. }) => doc.links.push(Link {
                dest: dest_url.to_string(),
                image: false,
            }),
            Event::Start(Tag::Image { dest_url, .. }) => doc.links.push(Link {
                dest: dest_url.to_string(),
                image: true,
            }),
            Event::Html(h) | Event::InlineHtml(h) => doc.html_ids.extend(html_ids(&h)),
            _ => {}
        }
    }
    doc
}

/// The values of `id="…"` and `name="…"` in a piece of HTML.
fn html_ids(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for key in ["id=\"", "name=\""] {
        let mut rest = html;
        while let Some(i) = rest.find(key) {
            rest = &rest[i + key.len()..];
            if let Some(j) = rest.find('"') {
                out.push(rest[..j].to_string());
                rest = &rest[j..];
            }
        }
    }
    out
}

/// Numbers GitHub drops from a slug: github-slugger keeps letters, marks, decimal and letter
/// numbers, `_`, `-` and spaces, so "other numbers" (super- and subscripts, fractions, circled
/// digits) go, although Rust counts them as alphanumeric.
fn other_number(c: char) -> bool {
    matches!(c, '²' | '³' | '¹' | '¼'..='¾' | '\u{2070}'..='\u{2089}' | '\u{2150}'..='\u{215F}' | '\u{2460}'..='\u{24FF}')
}

/// GitHub's heading anchor: lowercase, drop what is not a letter, a number, `_`, `-` or a
/// space, spaces to `-`.
fn github_slug(text: &str) -> String {
    text.to_lowercase()
        .chars()
        .filter(|&c| (c.is_alphanumeric() && !other_number(c)) || c == '_' || c == '-' || c == ' ')
        .map(|c| if c == ' ' { '-' } else { c })
        .collect()
}

/// mdBook's heading anchor (`normalize_id`): keep alphanumerics, `_` and `-`, ASCII-lowercased;
/// whitespace to `-`; drop the rest.
fn mdbook_slug(text: &str) -> String {
    text.trim()
        .chars()
        .filter_map(|c| {
            if c.is_alphanumeric() || c == '_' || c == '-' {
                Some(c.to_ascii_lowercase())
            } else if c.is_whitespace() {
                Some('-')
            } else {
                None
            }
        })
        .collect()
}

/// Every anchor of a file's headings under `slug`, with the "-1", "-2" of repeated headings.
fn anchors(headings: &[String], slug: fn(&str) -> String) -> HashSet<String> {
    let mut seen: BTreeMap<String, usize> = BTreeMap::new();
    let mut out = HashSet::new();
    for h in headings {
        let s = slug(h);
        let n = seen.entry(s.clone()).or_insert(0);
        out.insert(if *n == 0 {
            s.clone()
        } else {
            format!("{s}-{n}")
        });
        *n += 1;
    }
    out
}

/// `a/./b/../c` → `a/c`, without touching the file system.
fn normalize(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::ParentDir => {
                out.pop();
            }
            Component::CurDir => {}
            c => out.push(c),
        }
    }
    out
}

/// `%20` and friends in a link's path.
fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' && i + 2 < b.len() {
            if let Ok(v) = u8::from_str_radix(&s[i + 1..i + 3], 16) {
                out.push(v);
                i += 3;
                continue;
            }
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// Every problem with the links of the markdown files `files` (paths relative to `root`): a
/// missing file, or an anchor that no heading (nor HTML id) of its target has.
fn broken_links(root: &Path, files: &[PathBuf], guide: &Path) -> Vec<String> {
    let mut docs: BTreeMap<PathBuf, Doc> = BTreeMap::new();
    let load = |p: &Path, docs: &mut BTreeMap<PathBuf, Doc>| -> bool {
        if docs.contains_key(p) {
            return true;
        }
        match std::fs::read_to_string(root.join(p)) {
            Ok(t) => {
                docs.insert(p.to_path_buf(), parse(&t));
                true
            }
            Err(_) => false,
        }
    };
    let mut problems = Vec::new();
    for f in files {
        assert!(load(f, &mut docs), "cannot read {}", f.display());
        let links = docs[f].links.clone();
        for l in links {
            let d = l.dest.trim();
            if d.is_empty() || d.contains("://") || d.starts_with("mailto:") {
                continue;
            }
            let (path, anchor) = match d.split_once('#') {
                Some((p, a)) => (p, Some(a)),
                None => (d, None),
            };
            let target = if path.is_empty() {
                f.clone()
            } else {
                normalize(
                    &f.parent()
                        .unwrap_or(Path::new(""))
                        .join(percent_decode(path)),
                )
            };
            let what = if l.image { "image" } else { "link" };
            if !root.join(&target).exists() {
                problems.push(format!(
                    "{}: {what} {d}: {} does not exist",
                    f.display(),
                    target.display()
                ));
                continue;
            }
            let Some(anchor) = anchor else { continue };
            if target.extension().and_then(|e| e.to_str()) != Some("md") {
                problems.push(format!(
                    "{}: {what} {d}: an anchor into a file that is not markdown",
                    f.display()
                ));
                continue;
            }
            if !load(&target, &mut docs) {
                problems.push(format!("{}: {d}: cannot read the target", f.display()));
                continue;
            }
            let t = &docs[&target];
            let ids: HashSet<&str> = t.html_ids.iter().map(String::as_str).collect();
            let gh = anchors(&t.headings, github_slug);
            let mut missing = Vec::new();
            if !gh.contains(anchor) && !ids.contains(anchor) {
                missing.push("GitHub");
            }
            if target.starts_with(guide)
                && !anchors(&t.headings, mdbook_slug).contains(anchor)
                && !ids.contains(anchor)
            {
                missing.push("mdBook");
            }
            if !missing.is_empty() {
                problems.push(format!(
                    "{}: link {d}: no heading of {} has the anchor #{anchor} as {} slugs it",
                    f.display(),
                    target.display(),
                    missing.join(" and ")
                ));
            }
        }
    }
    problems
}

/// README.md and every .md under docs/, except the book mdBook builds.
fn project_markdown(root: &Path) -> Vec<PathBuf> {
    fn walk(root: &Path, dir: &Path, out: &mut Vec<PathBuf>) {
        let mut entries: Vec<_> = std::fs::read_dir(root.join(dir))
            .expect("docs/ is readable")
            .filter_map(|e| e.ok())
            .collect();
        entries.sort_by_key(|e| e.file_name());
        for e in entries {
            let rel = dir.join(e.file_name());
            if e.path().is_dir() {
                if rel != Path::new("docs/book") {
                    walk(root, &rel, out);
                }
            } else if rel.extension().and_then(|x| x.to_str()) == Some("md") {
                out.push(rel);
            }
        }
    }
    let mut out = vec![PathBuf::from("README.md")];
    walk(root, Path::new("docs"), &mut out);
    out
}

#[test]
fn every_relative_link_and_image_in_readme_and_docs_resolves() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = project_markdown(root);
    assert!(
        files.iter().any(|f| f.starts_with("docs/guide")),
        "the guide's chapters are among the files checked"
    );
    let problems = broken_links(root, &files, Path::new("docs/guide"));
    assert!(
        problems.is_empty(),
        "{} broken link(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}

#[test]
fn every_chapter_of_the_guide_is_in_its_summary_and_has_how_accurate_how_fast() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let summary = parse(&std::fs::read_to_string(root.join("docs/guide/SUMMARY.md")).unwrap());
    let listed: HashSet<String> = summary.links.iter().map(|l| l.dest.clone()).collect();
    for f in project_markdown(root) {
        let Ok(rest) = f.strip_prefix("docs/guide") else {
            continue;
        };
        let name = rest.to_string_lossy().into_owned();
        if name == "SUMMARY.md" {
            continue;
        }
        assert!(
            listed.contains(&name),
            "{name} is not in docs/guide/SUMMARY.md"
        );
        let text = std::fs::read_to_string(root.join(&f)).unwrap();
        let doc = parse(&text);
        assert!(
            doc.headings.iter().any(|h| h == "How accurate, how fast"),
            "{name} has no section \"How accurate, how fast\""
        );
        // Exactly one top heading: the chapter's title.
        let tops = Parser::new(&text)
            .filter(|e| {
                matches!(
                    e,
                    Event::Start(Tag::Heading {
                        level: HeadingLevel::H1,
                        ..
                    })
                )
            })
            .count();
        assert_eq!(tops, 1, "{name}: one `# title`");
    }
}

#[test]
fn the_checker_finds_a_missing_file_a_missing_image_and_a_wrong_anchor() {
    let dir = std::env::temp_dir().join(format!("fvk-links-{}", std::process::id()));
    let guide = dir.join("docs/guide");
    std::fs::create_dir_all(&guide).unwrap();
    std::fs::write(dir.join("docs/fig.svg"), "<svg/>").unwrap();
    std::fs::write(
        guide.join("a.md"),
        "# A\n\n## `lattice`: Γ(q) three ways\n\n## Repeated\n\n## Repeated\n\n\
         [ok](b.md#the-b-chapter) [ok](#repeated-1) ![ok](../fig.svg) [ok](../../README.md)\n\
         [gone](c.md) ![gone](../nofig.svg) [bad](b.md#nope) [case](#lattice-γq-three-ways)\n\
         [ascii](#lattice-q-three-ways) `[code](x.md)`\n\n```\n[fence](y.md)\n```\n",
    )
    .unwrap();
    std::fs::write(guide.join("b.md"), "# The B chapter\n").unwrap();
    std::fs::write(dir.join("README.md"), "[a](docs/guide/a.md#repeated)\n").unwrap();
    let files = vec![PathBuf::from("docs/guide/a.md"), PathBuf::from("README.md")];
    let p = broken_links(&dir, &files, Path::new("docs/guide"));
    std::fs::remove_dir_all(&dir).ok();
    let has = |s: &str| p.iter().any(|x| x.contains(s));
    assert!(has("link c.md"), "{p:?}");
    assert!(has("image ../nofig.svg"), "{p:?}");
    assert!(has("#nope as GitHub and mdBook"), "{p:?}");
    // GitHub lowercases Γ to γ, mdBook keeps it: one anchor cannot serve both, and each
    // spelling is refused by the other.
    assert!(has("#lattice-γq-three-ways as mdBook"), "{p:?}");
    assert!(has("#lattice-q-three-ways as GitHub and mdBook"), "{p:?}");
    assert_eq!(
        p.len(),
        5,
        "only the five: code and fenced blocks hold no links: {p:?}"
    );
}

#[test]
fn slugs_follow_github_and_mdbook() {
    // Worked by hand from github-slugger's and mdBook's rules.
    assert_eq!(github_slug("`ab`: A(g), B(g)"), "ab-ag-bg");
    assert_eq!(mdbook_slug("ab: A(g), B(g)"), "ab-ag-bg");
    assert_eq!(github_slug("N = 12, g = 0.1"), "n--12-g--01");
    assert_eq!(mdbook_slug("N = 12, g = 0.1"), "n--12-g--01");
    assert_eq!(
        github_slug("The paper's size, equilibrated"),
        "the-papers-size-equilibrated"
    );
    assert_eq!(github_slug("Γ(q) ≥ 2²"), "γq--2");
    assert_eq!(mdbook_slug("Γ(q) ≥ 2²"), "Γq--2²");
    assert_eq!(github_slug("snake_case and-dash"), "snake_case-and-dash");
    assert_eq!(percent_decode("a%20b.md"), "a b.md");
}
