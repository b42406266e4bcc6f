//! The clinical gait file (issue 19): every bad input refused with the line and the
//! column at fault, the optional columns checked as the required ones, the rule on
//! gaps between samples, and `--cycle-s` over the file's own cycle time.

use approx::assert_relative_eq;

use gaitlab_sim::measured::parse_gait_csv;

/// Each bad file gets an error that names the line and the column.
#[test]
#[expect(
    clippy::too_many_lines,
    reason = "a test reads as one story: its setup, its checks"
)]
fn bad_files_are_refused_with_the_line_and_the_column() {
    let good: Vec<String> = (0..25)
        .map(|i| {
            let p = 4.0 * i as f64;
            format!(
                "{p},{},{}",
                20.0 * (p / 15.9).sin(),
                30.0 + 25.0 * (p / 15.9).cos()
            )
        })
        .collect();
    let file =
        |header: &str, rows: &[String]| format!("# cycle_s = 1.1\n{header}\n{}\n", rows.join("\n"));
    let header = "cycle_pct,hip_flexion_deg,knee_flexion_deg";
    assert!(parse_gait_csv(file(header, &good).as_bytes(), None).is_ok());
    let with = |i: usize, row: &str| {
        let mut rows = good.clone();
        rows[i] = row.to_string();
        file(header, &rows)
    };
    let cases: Vec<(String, Option<usize>, Option<&str>, &str)> = vec![
        (
            file("cycle_pct,hip_flexion_deg", &good),
            Some(2),
            Some("knee_flexion_deg"),
            "missing",
        ),
        (
            file("cycle_pct,hip_flex,knee_flexion_deg", &good),
            Some(2),
            Some("hip_flex"),
            "unknown column",
        ),
        (
            with(3, "12,abc,40"),
            Some(6),
            Some("hip_flexion_deg"),
            "not a number",
        ),
        (with(3, "12,1"), Some(6), None, "fields"),
        (
            file(header, &good[..19]),
            None,
            Some("cycle_pct"),
            "at least 20",
        ),
        (with(5, "8,1,2"), Some(8), Some("cycle_pct"), "increase"),
        (with(24, "101,1,2"), Some(27), Some("cycle_pct"), "0 to 100"),
        (
            with(4, "16,190,2"),
            Some(7),
            Some("hip_flexion_deg"),
            "±180",
        ),
        (
            with(4, "16,1,inf"),
            Some(7),
            Some("knee_flexion_deg"),
            "finite",
        ),
        (
            file(header, &[good.clone(), vec!["100,9,30".into()]].concat()),
            Some(28),
            Some("hip_flexion_deg"),
            "agree within 1",
        ),
        (
            file(header, &good).replace("1.1", "12"),
            Some(1),
            None,
            "at most 10",
        ),
        (
            file(header, &good).replace("1.1", "0"),
            Some(1),
            None,
            "above 0",
        ),
        (
            file(header, &good).replace("# cycle_s = 1.1\n", ""),
            None,
            None,
            "--cycle-s",
        ),
        (String::new(), None, None, "empty"),
        ("\n  \n".into(), None, None, "empty"),
        (format!("{header}\n1,2\0,3\n"), Some(2), None, "binary"),
        ("cycle_pct,hip\u{0}".into(), Some(1), None, "binary"),
    ];
    for (text, line, column, says) in cases {
        let e = parse_gait_csv(text.as_bytes(), None).unwrap_err();
        assert_eq!(e.line, line, "{e}");
        assert_eq!(e.column.as_deref(), column, "{e}");
        assert!(e.to_string().contains(says), "'{e}' should say '{says}'");
    }
    // the optional columns are checked as the required ones
    for (column, k) in [
        ("ankle_dorsiflexion_deg", 3),
        ("pelvis_tilt_deg", 4),
        ("trunk_tilt_deg", 5),
    ] {
        let rows: Vec<String> = good
            .iter()
            .enumerate()
            .map(|(i, r)| {
                format!("{r},1,2,3").replacen(
                    ",1,2,3",
                    if i == 9 { ",190,190,190" } else { ",1,2,3" },
                    1,
                )
            })
            .collect();
        let text = file(
            &format!("{header},ankle_dorsiflexion_deg,pelvis_tilt_deg,trunk_tilt_deg"),
            &rows,
        );
        let e = parse_gait_csv(text.as_bytes(), None).unwrap_err();
        // the first column at fault is the ankle; each in turn when the others are fine
        if k == 3 {
            assert_eq!(
                (e.line, e.column.as_deref()),
                (Some(12), Some(column)),
                "{e}"
            );
        }
        let only: Vec<String> = good
            .iter()
            .enumerate()
            .map(|(i, r)| {
                let mut v = ["1"; 3];
                if i == 9 {
                    v[k - 3] = "190";
                }
                format!("{r},{}", v.join(","))
            })
            .collect();
        let text = file(
            &format!("{header},ankle_dorsiflexion_deg,pelvis_tilt_deg,trunk_tilt_deg"),
            &only,
        );
        let e = parse_gait_csv(text.as_bytes(), None).unwrap_err();
        assert_eq!(
            (e.line, e.column.as_deref()),
            (Some(12), Some(column)),
            "{e}"
        );
        assert!(e.message.contains("±180"), "{e}");
    }
    // no more than 20 % of the cycle between two samples, across heel strike too
    let spaced = |pct: &[f64]| {
        pct.iter()
            .map(|p| format!("{p},{},{}", 20.0 * (p / 15.9).sin(), 30.0))
            .collect::<Vec<_>>()
    };
    let inside: Vec<f64> = (0..12)
        .map(|i| 4.0 * i as f64)
        .chain((0..12).map(|i| 70.0 + 2.5 * i as f64))
        .collect();
    let e = parse_gait_csv(file(header, &spaced(&inside)).as_bytes(), None).unwrap_err();
    assert_eq!(
        (e.line, e.column.as_deref()),
        (Some(14), Some("cycle_pct")),
        "{e}"
    );
    assert!(
        e.message
            .contains("26% of the cycle without a sample after 44%"),
        "{e}"
    );
    let across: Vec<f64> = (0..20).map(|i| 12.0 + 4.0 * i as f64).collect();
    let e = parse_gait_csv(file(header, &spaced(&across)).as_bytes(), None).unwrap_err();
    assert!(
        e.message
            .contains("24% of the cycle without a sample after 88%"),
        "{e}"
    );
    let just: Vec<f64> = (0..21).map(|i| 10.0 + 4.0 * i as f64).collect();
    assert!(
        parse_gait_csv(file(header, &spaced(&just)).as_bytes(), None).is_ok(),
        "a gap of 20 % is allowed"
    );
    // invalid UTF-8
    let mut bytes = file(header, &good).into_bytes();
    bytes.extend_from_slice(b"\xff\xfe,1,2\n");
    let e = parse_gait_csv(&bytes, None).unwrap_err();
    assert_eq!(e.line, Some(28), "{e}");
    // --cycle-s wins over the file, and is checked
    let text = file(header, &good);
    assert_relative_eq!(
        parse_gait_csv(text.as_bytes(), Some(0.9)).unwrap().cycle_s,
        0.9
    );
    let e = parse_gait_csv(text.as_bytes(), Some(-1.0)).unwrap_err();
    assert_eq!(e.column.as_deref(), Some("--cycle-s"));
}

/// A sample that parses as a number but is not finite (inf, NaN) is refused as such,
/// with the value, before any other check reads it.
#[test]
fn a_sample_that_is_not_finite_is_refused_as_such() {
    let rows: Vec<String> = (0..25)
        .map(|i| {
            let p = 4.0 * i as f64;
            format!(
                "{p},{},{}",
                20.0 * (p / 15.9).sin(),
                30.0 + 25.0 * (p / 15.9).cos()
            )
        })
        .collect();
    for (bad, shown) in [("inf", "inf"), ("NaN", "NaN"), ("-inf", "-inf")] {
        let mut rows = rows.clone();
        rows[4] = format!("16,1,{bad}");
        let text = format!(
            "# cycle_s = 1.1\ncycle_pct,hip_flexion_deg,knee_flexion_deg\n{}\n",
            rows.join("\n")
        );
        let err = parse_gait_csv(text.as_bytes(), None)
            .unwrap_err()
            .to_string();
        assert!(
            err.contains(&format!("must be a finite number (got {shown})")),
            "{bad}: {err}"
        );
    }
}
