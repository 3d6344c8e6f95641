//! "Did you mean" hints: the closest known name by edit distance.

/// Edit distance between `a` and `b` (insertions, deletions, substitutions and swaps of two
/// adjacent characters each count one), ignoring ASCII case differences.
pub(super) fn distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().map(|c| c.to_ascii_lowercase()).collect();
    let b: Vec<char> = b.chars().map(|c| c.to_ascii_lowercase()).collect();
    // d[i][j] = distance between a[..i] and b[..j].
    let mut d = vec![vec![0; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1)
                .min(d[i][j - 1] + 1)
                .min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

/// The candidate closest to `name`, if it is close enough to be a plausible typo: at most one
/// edit for names of up to four characters, two for longer ones. Ties go to the first candidate.
pub(super) fn closest<'a>(
    name: &str,
    candidates: impl IntoIterator<Item = &'a str>,
) -> Option<&'a str> {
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
        assert_eq!(distance("atna", "atan"), 1);
        assert_eq!(distance("atna2", "atan"), 2);
    }

    #[test]
    fn closest_candidate() {
        let names = ["exp", "sqrt", "sin", "sinh", "log10"];
        assert_eq!(closest("sqr", names), Some("sqrt"));
        assert_eq!(closest("SIN", names), Some("sin"));
        assert_eq!(closest("log1", names), Some("log10"));
        assert_eq!(closest("sinhh", names), Some("sinh"));
        assert_eq!(closest("foo", names), None);
        assert_eq!(closest("atna2", ["atan", "atan2"]), Some("atan2"));
    }
}
