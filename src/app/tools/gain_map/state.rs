//! The Gain map window's state ([`GainMapState`]) and what it asks of the app
//! ([`MapAction`]).

use crate::sim::Config;

use super::job::MapJob;
use super::spec::MapSpec;

/// What the window asks the app to do.
#[derive(Clone, Debug, PartialEq)]
pub enum MapAction {
    /// Load this configuration (a cell's), with a note for the status bar.
    Load {
        /// The cell's configuration (its steps those of the map).
        config: Box<Config>,
        /// What was loaded, for the status bar.
        what: String,
    },
}

/// The Gain map window's state.
#[derive(Default)]
pub struct GainMapState {
    /// The window is open.
    pub open: bool,
    /// The form.
    pub spec: MapSpec,
    /// The map running or shown.
    pub job: Option<MapJob>,
    /// Why the last Run was refused.
    pub error: Option<crate::app::error::AppError>,
    /// The cell loaded last (outlined).
    pub selected: Option<usize>,
    /// The map's cells as the window last drew them.
    pub cells: super::heat_map::CellImage,
}

impl GainMapState {
    /// An untouched form (the default of some law, nothing run) follows the law of
    /// `base`: opened on a CTC run it sweeps K_p × K_d, on an SMC run k and λ or φ.
    pub fn follow_law(&mut self, base: &Config) {
        let untouched = self.job.is_none()
            && crate::sim::ControllerKind::ALL.iter().any(|&kind| {
                let mut c = base.clone();
                c.controller.kind = kind;
                self.spec == MapSpec::new(&c)
            });
        if untouched {
            self.spec = MapSpec::new(base);
        }
    }
}
