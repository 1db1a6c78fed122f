//! The learning curve's error axis: logarithmic by default, so the tuning stage's slow
//! decrease shows, with a length labelled in every decade the data spans ("1 mm", "1 cm",
//! "10 cm") and at 2 and 5 between where the decades leave room.

/// How the error axis is scaled.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ErrorScale {
    #[default]
    Log,
    Linear,
}

/// Height of a decade below which only the decades are labelled: 2 lies 0.3 decade above 1,
/// so a tick label (about 14 points high) needs this much to clear its neighbours.
const DECADE_PT_FOR_2_AND_5: f32 = 56.0;

/// The log axis's range (cm) for errors between `low_cm` and `high_cm` (both > 0): a little
/// room around them, at least half a decade centred on them (a flat curve stays mid-plot),
/// and further down to a 1, 2 or 5 × 10^k where none lies within, so some tick is always
/// labelled.
pub fn log_range_cm(low_cm: f64, high_cm: f64) -> (f64, f64) {
    let (mut below, mut top) = (low_cm.min(high_cm) / 1.25, high_cm.max(low_cm) * 1.25);
    let least_ratio = 10f64.powf(0.5);
    if top / below < least_ratio {
        let centre = (below * top).sqrt();
        (below, top) = (centre / least_ratio.sqrt(), centre * least_ratio.sqrt());
    }
    match nice_at_or_below(top) >= below {
        true => (below, top),
        false => (nice_at_or_below(below), top),
    }
}

/// The largest 1, 2 or 5 × 10^k at most `x` (> 0).
fn nice_at_or_below(x: f64) -> f64 {
    let decade = 10f64.powf(x.log10().floor());
    [5.0, 2.0, 1.0]
        .into_iter()
        .map(|m| m * decade)
        .find(|v| *v <= x * (1.0 + 1e-9))
        .unwrap_or(decade)
}

/// The labelled ticks (cm, label) of a log axis over `range_cm` whose decades are
/// `decade_pt` high on screen.
pub fn log_ticks_cm(range_cm: (f64, f64), decade_pt: f32) -> Vec<(f64, String)> {
    let (low, high) = range_cm;
    if !(low > 0.0 && high > low && high.is_finite()) {
        return Vec::new();
    }
    let (first, last) = (low.log10().floor() as i32, high.log10().ceil() as i32);
    let at = |multiples: &'static [f64]| -> Vec<(f64, String)> {
        (first..=last)
            .flat_map(|k| multiples.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|v| *v >= low * (1.0 - 1e-9) && *v <= high * (1.0 + 1e-9))
            .map(|v| (v, length_label(v)))
            .collect()
    };
    let decades = at(&[1.0]);
    // An axis inside one decade is labelled at its 2 and 5 whatever the room.
    let ticks = match decade_pt >= DECADE_PT_FOR_2_AND_5 || decades.is_empty() {
        true => at(&[1.0, 2.0, 5.0]),
        false => decades,
    };
    // Two labels at least, so that the scale reads, where the decades leave room.
    match ticks.len() < 2 && decade_pt >= DECADE_PT_FOR_FINER {
        true => at(&[1.0, 1.5, 2.0, 3.0, 5.0, 7.0]),
        false => ticks,
    }
}

/// Height of a decade from which 1.5, 3 and 7 may be labelled too: 1.5 lies 0.12 decade
/// below 2 (the closest pair), and a label needs about 14 points.
const DECADE_PT_FOR_FINER: f32 = 120.0;

/// A length given in cm, in the unit that reads best: "5 mm", "1 cm", "20 cm", "1 m".
pub fn length_label(cm: f64) -> String {
    let (value, unit) = match cm {
        c if c < 1.0 - 1e-9 => (10.0 * c, "mm"),
        c if c < 100.0 - 1e-9 => (c, "cm"),
        c => (c / 100.0, "m"),
    };
    let digits = format!("{value:.3}");
    let digits = digits.trim_end_matches('0').trim_end_matches('.');
    format!("{digits} {unit}")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn labels(range: (f64, f64), decade_pt: f32) -> Vec<String> {
        log_ticks_cm(range, decade_pt)
            .into_iter()
            .map(|(_, l)| l)
            .collect()
    }

    #[test]
    fn every_decade_the_data_spans_has_a_label() {
        for (low, high) in [(0.05, 30.0), (0.3, 12.0), (0.011, 0.9), (2.0, 250.0)] {
            let range = log_range_cm(low, high);
            for room in [20.0, 80.0] {
                let ticks = log_ticks_cm(range, room);
                let mut k = low.log10().ceil() as i32;
                while 10f64.powi(k) <= high {
                    let decade = 10f64.powi(k);
                    assert!(
                        ticks.iter().any(|(v, _)| (v / decade - 1.0).abs() < 1e-9),
                        "{decade} cm unlabelled for data {low}..{high}: {ticks:?}"
                    );
                    k += 1;
                }
                assert!(!ticks.is_empty());
            }
        }
        assert_eq!(
            labels(log_range_cm(0.05, 30.0), 20.0),
            ["1 mm", "1 cm", "10 cm"]
        );
    }

    #[test]
    fn two_and_five_appear_where_the_decades_leave_room() {
        let range = (0.1, 10.0);
        assert_eq!(labels(range, 20.0), ["1 mm", "1 cm", "10 cm"]);
        assert_eq!(
            labels(range, 80.0),
            ["1 mm", "2 mm", "5 mm", "1 cm", "2 cm", "5 cm", "10 cm"]
        );
    }

    #[test]
    fn a_tall_half_decade_gets_two_labels_at_least() {
        assert_eq!(labels((3.0, 9.4), 380.0), ["3 cm", "5 cm", "7 cm"]);
        assert_eq!(labels((3.0, 9.4), 60.0), ["5 cm"]);
    }

    #[test]
    fn data_inside_one_decade_still_gets_a_label() {
        let range = log_range_cm(3.1, 4.4);
        assert!(!labels(range, 20.0).is_empty(), "{range:?}");
    }

    #[test]
    fn lengths_read_in_their_unit() {
        assert_eq!(length_label(0.05), "0.5 mm");
        assert_eq!(length_label(0.2), "2 mm");
        assert_eq!(length_label(1.0), "1 cm");
        assert_eq!(length_label(50.0), "50 cm");
        assert_eq!(length_label(200.0), "2 m");
    }
}
