//! The Ground section: what holds the stance foot, what heel strike does to the joint
//! rates, the sole and the floor (`[ground]`, `[feasibility]`, [`crate::sim::ground`]).

use crate::sim::ground::{Contact, GroundParams, HeelStrike};

/// The choices in the order shown, `None` the gait's own.
const CHOICES: [Option<HeelStrike>; 4] = [
    None,
    Some(HeelStrike::Reset),
    Some(HeelStrike::Carry),
    Some(HeelStrike::Impact),
];

/// What a choice is called, for a gait whose own is `own`.
fn choice_text(choice: Option<HeelStrike>, own: HeelStrike) -> String {
    match choice {
        None => format!("the gait's own ({})", own.label()),
        Some(HeelStrike::Reset) => "reset: q̇ = 0 (the paper's)".into(),
        Some(HeelStrike::Carry) => "carry: eq. 13 on q̇".into(),
        Some(HeelStrike::Impact) => "impact: a rigid foot lands".into(),
    }
}

/// What each choice does, in a sentence.
fn choice_help(choice: Option<HeelStrike>) -> &'static str {
    match choice {
        None => "reset for the paper's polynomial gait, carry for a measured one",
        Some(HeelStrike::Reset) => "the rates are set to zero at the switch, as in the paper",
        Some(HeelStrike::Carry) => {
            "the rates are relabeled like the angles (eq. 13), with no impact"
        }
        Some(HeelStrike::Impact) => {
            "a plastic, non-slipping impact of the swing foot: the rates jump, kinetic energy is lost \
             (the summary lists each impact); a run stops where the old stance foot would be \
             driven into the ground (double support)"
        }
    }
}

/// The heel strike combo; true when the choice changed. `keeps_rates`: whether the
/// gait carries its rates across the switch (a measured gait).
pub fn heel_strike_ui(ui: &mut egui::Ui, ground: &mut GroundParams, keeps_rates: bool) -> bool {
    let own = GroundParams::default().heel_strike_for(keeps_rates);
    let mut changed = false;
    ui.horizontal(|ui| {
        egui::ComboBox::from_id_salt("heel strike")
            .selected_text(choice_text(ground.heel_strike, own))
            .show_ui(ui, |ui| {
                for choice in CHOICES {
                    if ui
                        .selectable_label(ground.heel_strike == choice, choice_text(choice, own))
                        .on_hover_text(choice_help(choice))
                        .clicked()
                        && ground.heel_strike != choice
                    {
                        ground.heel_strike = choice;
                        changed = true;
                    }
                }
            })
            .response
            .on_hover_text(choice_help(ground.heel_strike));
        ui.label("heel strike");
    });
    changed
}

/// What each stance foot is called.
fn contact_text(contact: Contact) -> &'static str {
    match contact {
        Contact::Pinned => "pinned (the paper's)",
        Contact::Foot => "a foot on the ground",
    }
}

/// The stance foot's choice: pinned, or a sole on the ground; true when it changed.
pub fn contact_ui(ui: &mut egui::Ui, ground: &mut GroundParams) -> bool {
    let mut changed = false;
    ui.horizontal(|ui| {
        egui::ComboBox::from_id_salt("stance foot")
            .selected_text(contact_text(ground.contact))
            .show_ui(ui, |ui| {
                for contact in [Contact::Pinned, Contact::Foot] {
                    if ui
                        .selectable_label(ground.contact == contact, contact_text(contact))
                        .clicked()
                        && ground.contact != contact
                    {
                        ground.contact = contact;
                        changed = true;
                    }
                }
            })
            .response
            .on_hover_text(
                "A foot on the ground: the sole of the feasibility table (heel, toe, μ); \
                 the ankle torque is limited to keep the centre of pressure under it, and \
                 the run ends when the biped falls, or its foot slips or lifts",
            );
        ui.label("stance foot");
    });
    changed
}

/// The Ground section: what holds the stance foot, what heel strike does, and the
/// sole and floor a foot stands on (`[ground]`, `[feasibility]`); true when any
/// changed. `keeps_rates`: whether the gait carries its rates across the switch.
pub fn ground_ui(ui: &mut egui::Ui, config: &mut crate::sim::Config, keeps_rates: bool) -> bool {
    let mut changed = contact_ui(ui, &mut config.ground);
    changed |= heel_strike_ui(ui, &mut config.ground, keeps_rates);
    let sole = &mut config.feasibility;
    changed |= super::number(
        ui,
        "heel",
        &mut sole.heel_m,
        0.0..=1.0,
        "m",
        "feasibility.heel_m: the sole behind the ankle (a foot needs heel + toe of 1 cm at least)",
    );
    changed |= super::number(
        ui,
        "toe",
        &mut sole.toe_m,
        0.0..=1.0,
        "m",
        "feasibility.toe_m: the sole ahead of the ankle",
    );
    changed |= super::number(
        ui,
        "μ",
        &mut sole.friction_coefficient,
        0.05..=2.0,
        "",
        "feasibility.friction_coefficient: friction between sole and floor (0.6: rubber on concrete)",
    );
    ui.small(if config.ground.contact == Contact::Foot {
        "The ankle torque is limited to keep the centre of pressure on the sole; the run ends when the biped falls."
    } else {
        "The sole and floor the feasibility overlay judges the pinned foot against."
    });
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_choice_is_named_and_explained() {
        assert_eq!(
            choice_text(None, HeelStrike::Carry),
            "the gait's own (carry)"
        );
        assert_eq!(
            choice_text(None, HeelStrike::Reset),
            "the gait's own (reset)"
        );
        let texts: Vec<String> = CHOICES
            .iter()
            .map(|&c| choice_text(c, HeelStrike::Reset))
            .collect();
        for (i, a) in texts.iter().enumerate() {
            assert!(texts[i + 1..].iter().all(|b| b != a), "{a} twice");
        }
        assert!(choice_help(Some(HeelStrike::Impact)).contains("double support"));
    }
}
