//! "Did you mean …": the valid names closest to a mistyped one (keys, presets, figure IDs).

/// How alike two names must be (Jaro–Winkler, 1 = equal) to be offered. At 0.8 a swapped,
/// missing or extra letter is caught (`ragne_rad`, `fig8-positon`, `fig7x`), while a name
/// sharing only its first letters with every candidate (`fig99`) gets no suggestion.
const MIN_SIMILARITY: f64 = 0.8;

/// At most this many equally close names are offered.
const MAX_SUGGESTIONS: usize = 3;

/// The valid names closest to `typed`, best first; empty when none is close.
pub fn closest<'a>(typed: &str, names: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let scored: Vec<(f64, &str)> = names
        .into_iter()
        .map(|name| (strsim::jaro_winkler(typed, name), name))
        .filter(|(score, _)| *score >= MIN_SIMILARITY)
        .collect();
    let Some(best) = scored.iter().map(|(score, _)| *score).reduce(f64::max) else {
        return Vec::new();
    };
    // Names as close as the best one (within rounding) are offered together: `fig7` is as
    // close to fig7a as to fig7b.
    scored
        .into_iter()
        .filter(|(score, _)| best - score < 1e-9)
        .map(|(_, name)| name)
        .take(MAX_SUGGESTIONS)
        .collect()
}

/// "; did you mean `a`?" or "; did you mean `a` or `b`?", to end an error's line; empty when
/// no valid name is close to `typed`.
pub fn did_you_mean<'a>(typed: &str, names: impl IntoIterator<Item = &'a str>) -> String {
    let quoted: Vec<String> = closest(typed, names)
        .iter()
        .map(|name| format!("`{name}`"))
        .collect();
    match quoted.as_slice() {
        [] => String::new(),
        [one] => format!("; did you mean {one}?"),
        [init @ .., last] => format!("; did you mean {} or {last}?", init.join(", ")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn close_typos_are_named_and_far_ones_are_not() {
        let keys = ["range_rad", "variations", "variation_amplitude", "degree"];
        assert_eq!(closest("ragne_rad", keys), ["range_rad"]);
        assert_eq!(closest("variation", keys), ["variations"]);
        assert_eq!(closest("nothing_alike", keys), Vec::<&str>::new());
        let presets = [
            "fig7-height",
            "fig8-position",
            "fig12-noise",
            "fig10-humanoid",
        ];
        assert_eq!(closest("fig8-positon", presets), ["fig8-position"]);
        assert_eq!(closest("fig99", presets), Vec::<&str>::new());
    }

    #[test]
    fn ties_are_offered_together() {
        let ids = ["fig6", "fig7a", "fig7b", "fig7c", "fig8a"];
        assert_eq!(closest("fig7x", ids), ["fig7a", "fig7b", "fig7c"]);
        assert_eq!(
            did_you_mean("fig7x", ids),
            "; did you mean `fig7a`, `fig7b` or `fig7c`?"
        );
        assert_eq!(did_you_mean("fig8x", ids), "; did you mean `fig8a`?");
        assert_eq!(did_you_mean("zzz", ids), "");
    }
}
