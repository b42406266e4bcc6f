//! The app's fonts: egui's own, then DejaVu Sans (shipped in `assets/fonts`, as the
//! report uses it) behind them for what they lack: the subscripts, superscripts and
//! combining marks of the paper's symbols (Γᵢ = γ p₀ᵢ², Yᵀ, q̇, p̂), which egui's fonts
//! drew as boxes (issue 36.10).

/// DejaVu Sans, the fallback.
const DEJAVU: &[u8] = include_bytes!("../../../assets/fonts/DejaVuSans.ttf");

/// egui's fonts with DejaVu Sans behind each family.
pub fn definitions() -> egui::FontDefinitions {
    let mut fonts = egui::FontDefinitions::default();
    fonts.font_data.insert(
        "dejavu-sans".into(),
        std::sync::Arc::new(egui::FontData::from_static(DEJAVU)),
    );
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts
            .families
            .entry(family)
            .or_default()
            .push("dejavu-sans".into());
    }
    fonts
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every character the app's sources, the lessons and the guide's pages hold has a
    /// glyph in the app's fonts (none falls back to the replacement box): the tooltips,
    /// labels, lesson texts and guide pages are all in those files.
    #[test]
    fn every_character_the_app_shows_has_a_glyph() {
        let root = env!("CARGO_MANIFEST_DIR");
        let mut files = Vec::new();
        let mut dirs = vec![
            std::path::PathBuf::from(format!("{root}/src/app")),
            std::path::PathBuf::from(format!("{root}/assets/lessons")),
            // the user guide's pages, which Help > User guide shows
            std::path::PathBuf::from(format!("{root}/docs/src")),
        ];
        while let Some(d) = dirs.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    dirs.push(p);
                } else if p
                    .extension()
                    .is_some_and(|x| x == "rs" || x == "toml" || x == "md")
                {
                    files.push(p);
                }
            }
        }
        files.push(format!("{root}/src/lessons.rs").into());
        files.push(format!("{root}/src/sim/keys.rs").into());
        let mut chars: Vec<char> = files
            .iter()
            .flat_map(|f| {
                std::fs::read_to_string(f)
                    .unwrap()
                    .chars()
                    .collect::<Vec<_>>()
            })
            .filter(|c| !c.is_ascii())
            .collect();
        chars.sort();
        chars.dedup();
        assert!(
            chars.contains(&'ᵀ') && chars.contains(&'Γ'),
            "the scan reads the sources"
        );
        let ctx = egui::Context::default();
        ctx.set_fonts(definitions());
        ctx.run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        let plain = egui::Context::default();
        plain
            .run_ui(egui::RawInput::default(), |_| {})
            .textures_delta
            .clear();
        let font = egui::FontId::proportional(14.0);
        let missing: Vec<char> = ctx.fonts_mut(|f| {
            chars
                .iter()
                .copied()
                .filter(|&c| !f.has_glyph(&font, c))
                .collect()
        });
        assert!(missing.is_empty(), "no glyph for {missing:?}");
        // and egui's fonts alone lacked some (the reason for the fallback)
        let lacking =
            plain.fonts_mut(|f| chars.iter().filter(|&&c| !f.has_glyph(&font, c)).count());
        assert!(lacking > 0);
    }
}
