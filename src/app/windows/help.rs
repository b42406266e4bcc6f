//! Help > What am I looking at (F1), and the keyboard shortcuts: one page a class can
//! read from the projector.

use crate::app::windows::window::{AppWindow, WindowContext};

/// The shortcuts, as the Help window lists them.
pub const SHORTCUTS: [(&str, &str); 13] = [
    ("Space", "play / pause"),
    (
        "Left / Right",
        "pause, and move the timeline 10 ms (at the live end: walk 10 ms on)",
    ),
    ("Shift+Left / Right", "move the timeline one walking step"),
    ("Home / End", "the first recorded instant / back to live"),
    ("R", "reset the run to its initial state"),
    (
        "Ctrl+S",
        "save a screenshot of the window at once, no dialog: beside the last one, \
         numbered on (gaitlab-window-ctc.png, then -2, -3, ...); never over a file",
    ),
    (
        "Ctrl+E",
        "export the recorded run as CSV at once, numbered the same way; in compare \
         mode one CSV per run",
    ),
    ("F1", "this page"),
    ("L", "the lessons: a guided sequence for a class"),
    ("H", "the run history: hold two runs against each other"),
    (
        "mouse wheel / drag",
        "zoom / pan the view; double-click resets it",
    ),
    (
        "Ctrl+drag",
        "push the biped's hip: an arrow from the hip to the pointer, 60 N·s a metre of \
         drag (at most 200 N·s), given on release",
    ),
    (
        "hover",
        "every control says what it is and which equation it belongs to",
    ),
];

/// What the screen shows, in a few paragraphs.
pub const WHAT_AM_I_LOOKING_AT: [(&str, &str); 9] = [
    (
        "The biped",
        "A planar five-link model of a lower-limb exoskeleton: stance shank and thigh, torso, \
         swing thigh and shank. Leg A is orange, leg B blue; they keep their colours when they \
         swap roles. The stance foot is pinned to the ground; the faint figure is the desired \
         posture q_d(t) the controller tracks.",
    ),
    (
        "A step",
        "Each step is single support: one foot on the ground while the other swings along the \
         dashed path (a cubic or quintic polynomial) and the hip moves forward at constant \
         height. At the end of the step the legs swap roles (the relabeling of eq. 13) and the \
         velocities are reset: the HUD says which leg stands and flashes at each swap; \
         Run > Pause at step change stops there.",
    ),
    (
        "The controllers",
        "Computed torque control (CTC) cancels the model's dynamics and imposes e'' + Kd e' + \
         Kp e = 0. Sliding mode control (SMC) drives the sliding surface s = e' + 2λe + λ²∫e to \
         zero with a switching term k sign(s), which resists the disturbance of eq. (50) but \
         chatters; the boundary layer k sat(s/φ) trades a little tracking for smooth torques.",
    ),
    (
        "The adaptive law",
        "Adaptive control (Slotine-Li) starts from the controller's own model of the links and \
         learns their masses and inertias as it walks: its estimates p̂ move with the tracking \
         error (p̂' = −Γ Yᵀ s), so a pack no controller knows about is learned over a few \
         steps. The third plot's \"adaptive estimates\" shows them; Paper > Lab: a pack the \
         adaptive law learns puts it beside CTC and SMC.",
    ),
    (
        "A person's gait",
        "The Gait panel's Measured choice walks a person's joint angles instead of the paper's \
         polynomials: the mean of 82 children walking at their own speed (Schwartz et al. \
         2008), or a CSV of your own (File > Import gait). Its curves are drawn in the panel, \
         the paper's gait dashed over them when asked; Paper > Lab: the paper's gait vs a \
         person's walks both, in lanes.",
    ),
    (
        "The plots",
        "Below: the tracking error e = q − q_d of each joint, the joint torques τ, and a third \
         plot you choose (q against q_d, the sliding surface, the disturbance, or \
         feasibility). The table compares the runs: RMS error per joint, RMS torque, \
         chattering, peak power and energy.",
    ),
    (
        "Could a real foot do this?",
        "The arrow at the stance foot is the force the ground must supply (F = M a_com − M g), \
         the grey bar is a sole 0.07 m behind to 0.18 m ahead of the ankle, and the dot is the \
         centre of pressure the ankle torque needs. Violet: a real foot holds it; red: it would \
         slip or tip. The paper's gait needs a glued foot; `gaitlab feasible-step` finds the \
         longest step that does not.",
    ),
    (
        "Changing things",
        "Gains, controller and disturbance apply at once; gait, model and plant from the next \
         step; dt and the initial state on reset. A refused value says why in red. The gait \
         stays periodic (x_hip = L_SL/4) unless you unlock it.",
    ),
    (
        "More",
        "Help > User guide has the whole guide, beside the biped: tuning, teaching a class, \
         the hardware, every preset key and CSV column. Help > Lessons (L) is a guided \
         sequence for a class.",
    ),
];

/// Help > What am I looking at (F1): the window and whether it is open.
#[derive(Default)]
pub(in crate::app) struct HelpWindow {
    open: bool,
}

impl AppWindow for HelpWindow {
    fn title(&self) -> &str {
        "What am I looking at?"
    }

    fn is_open(&self) -> bool {
        self.open
    }

    fn set_open(&mut self, open: bool) {
        self.open = open;
    }

    /// F1 toggles it; docked, it is drawn by [`AppWindow::dock_ui`].
    fn ui(&mut self, ctx: &egui::Context, _app: &mut WindowContext<'_>) {
        if ctx.input(|i| i.key_pressed(egui::Key::F1)) {
            self.open = !self.open;
        }
    }

    fn docked(&self) -> bool {
        true
    }

    fn dock_ui(&mut self, ui: &mut egui::Ui, _app: &mut WindowContext<'_>) {
        for (title, text) in WHAT_AM_I_LOOKING_AT {
            ui.label(egui::RichText::new(title).strong());
            ui.label(text);
            ui.add_space(6.0);
        }
        ui.separator();
        ui.label(egui::RichText::new("Keyboard and mouse").strong());
        // a key and what it does to a row, wrapped to the dock's width (a grid's
        // columns do not wrap, and widened the dock past the window)
        for (key, what) in SHORTCUTS {
            ui.horizontal_wrapped(|ui| {
                ui.monospace(key);
                ui.label(what);
            });
        }
    }
}
