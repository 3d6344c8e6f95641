//! "Did you mean" hints: the closest known name by edit distance.

/// Edit (Levenshtein) distance between `a` and `b`, ignoring ASCII case differences.
pub(super) fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().map(|c| c.to_ascii_lowercase()).collect();
    let b: Vec<char> = b.chars().map(|c| c.to_ascii_lowercase()).collect();
    // prev[j] = distance between a[..i] and b[..j], for the previous row i.
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, &ca) in a.iter().enumerate() {
        let mut row = Vec::with_capacity(b.len() + 1);
        row.push(i + 1);
        for (j, &cb) in b.iter().enumerate() {
            let substitute = prev[j] + usize::from(ca != cb);
            let delete = prev[j + 1] + 1;
            let insert = row[j] + 1;
            row.push(substitute.min(delete).min(insert));
        }
        prev = row;
    }
    prev[b.len()]
}

/// The candidate closest to `name`, if it is close enough to be a plausible typo: at most one
/// edit for names of up to four characters, two for longer ones. Ties go to the first candidate.
pub(super) fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = if name.chars().count() <= 4 { 1 } else { 2 };
    let mut best: Option<(usize, &str)> = None;
    for c in candidates {
        let d = distance(name, c);
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, c));
        }
    }
    best.map(|(_, c)| c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance() {
        assert_eq!(distance("sqr", "sqrt"), 1);
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("", "abc"), 3);
        assert_eq!(distance("Exp", "exp"), 0);
        assert_eq!(distance("atna", "atan"), 2);
    }

    #[test]
    fn closest_candidate() {
        let names = ["exp", "sqrt", "sin", "sinh", "log10"];
        assert_eq!(closest("sqr", names), Some("sqrt"));
        assert_eq!(closest("SIN", names), Some("sin"));
        assert_eq!(closest("log1", names), Some("log10"));
        assert_eq!(closest("sinhh", names), Some("sinh"));
        assert_eq!(closest("foo", names), None);
    }
}
