//! `babble render --reach X,Y[,Z]`: the target x* each frame reaches for, one finite number per
//! coordinate the task observes, in metres.

use babble::engine::Observation;

use super::args::UsageError;

/// x* from `text`, for a task observing `observation`; `example` is a target of the task,
/// for the message when `text` is not one.
pub fn parse_reach(
    text: &str,
    observation: Observation,
    example: &[f64],
) -> Result<Vec<f64>, UsageError> {
    let names = observation.names();
    let allowed = format!(
        "--reach takes {} finite number{} in metres, {} (e.g. --reach {})",
        names.len(),
        if names.len() == 1 { "" } else { "s" },
        names.join(","),
        example
            .iter()
            .map(|v| format!("{v:.2}"))
            .collect::<Vec<_>>()
            .join(",")
    );
    let values = text
        .split(',')
        .map(|part| {
            let part = part.trim();
            match part.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                Ok(_) => Err(format!("`{part}` is not a finite number")),
                Err(_) => Err(format!("`{part}` is not a number")),
            }
        })
        .collect::<Result<Vec<f64>, String>>()
        .map_err(|why| UsageError(format!("--reach `{text}`: {why}; {allowed}")))?;
    if values.len() != names.len() {
        return Err(UsageError(format!(
            "--reach `{text}`: {} number{} given, but this task observes {} ({}); {allowed}",
            values.len(),
            if values.len() == 1 { "" } else { "s" },
            names.len(),
            names.join(", "),
        )));
    }
    Ok(values)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_target_has_one_finite_number_per_observed_coordinate() {
        let planar = Observation::PLANAR_POSITION;
        assert_eq!(
            parse_reach("0.5, -0.25", planar, &[0.5, 0.5]).ok(),
            Some(vec![0.5, -0.25])
        );
        let wrong = parse_reach("0.5,0.2,0.1", planar, &[0.5, 0.5])
            .expect_err("three for two")
            .0;
        assert!(wrong.contains("3 numbers given"), "{wrong}");
        assert!(wrong.contains("observes 2 (x, y)"), "{wrong}");
        assert!(wrong.contains("e.g. --reach 0.50,0.50"), "{wrong}");
        for (bad, why) in [
            ("nan,0.1", "`nan` is not a finite number"),
            ("inf,0.1", "`inf` is not a finite number"),
            ("a,0.1", "`a` is not a number"),
            ("0.1,", "`` is not a number"),
        ] {
            let e = parse_reach(bad, planar, &[0.5, 0.5]).expect_err(bad).0;
            assert!(e.contains(why), "{bad}: {e}");
            assert!(
                e.contains("--reach takes 2 finite numbers in metres, x,y"),
                "{e}"
            );
        }
        let height = parse_reach("0.3,0.1", Observation::PLANAR_HEIGHT, &[1.2])
            .expect_err("two for one")
            .0;
        assert!(height.contains("observes 1 (y)"), "{height}");
        assert!(
            height.contains("takes 1 finite number in metres, y"),
            "{height}"
        );
    }
}
