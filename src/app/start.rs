//! How the app starts: the window ([`run_app`]), the settings a start uses, the
//! stick figure's renderer, the simulation thread and the comparisons the command line
//! asks.

use anyhow::{Context, Result};

use crate::app::panels::UiSettings;
use crate::app::sim_link::messages::Comparison;
use crate::app::sim_link::thread::{SimCommand, SimHandle, Speed};
use crate::app::state::{AppOptions, StartView};
use crate::app::style::apply_theme;
use crate::app::{GaitlabApp, automation, menu};
use crate::render::pipeline::StickRenderer;
use crate::sim::{Config, ControllerKind};

/// Opens the window and runs until it closes.
pub fn run_app(options: AppOptions) -> Result<()> {
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size(options.window_size.unwrap_or([1280.0, 800.0]))
            .with_min_inner_size([800.0, 500.0])
            .with_title("gaitlab: five-link exoskeleton walking lab"),
        renderer: eframe::Renderer::Wgpu,
        // dithering costs a software rasterizer about 6% of a frame and buys nothing
        // on flat UI colours
        dithering: false,
        ..Default::default()
    };
    let result = eframe::run_native(
        "gaitlab",
        native,
        Box::new(move |cc| {
            apply_theme(&cc.egui_ctx, true);
            let app = GaitlabApp::new(cc, options)
                .map_err(|e| -> Box<dyn std::error::Error + Send + Sync> { e.into() })?;
            apply_theme(&cc.egui_ctx, app.settings.dark);
            menu::apply_presenter(&cc.egui_ctx, app.settings.presenter);
            Ok(Box::new(app))
        }),
    );
    result.map_err(|e| anyhow::anyhow!("the window could not run: {e}"))?;
    if let Some(why) = automation::soak::SOAK_FAILURE.get() {
        anyhow::bail!("the soak failed: {why}");
    }
    Ok(())
}

/// The UI settings a start uses: the remembered ones (the defaults for a scripted run),
/// with what the command line asks.
pub(super) fn start_settings(
    options: &AppOptions,
    remembered: UiSettings,
    scripted: bool,
) -> UiSettings {
    let mut settings = if scripted {
        UiSettings::default()
    } else {
        remembered
    };
    if options.max_speed || options.soak.is_some() {
        settings.max_speed = true;
    }
    if options.soak.is_some() {
        settings.endless = true;
    }
    if options.lanes {
        settings.lanes = true;
    }
    for view in &options.views {
        match view {
            StartView::OnePlotPerJoint => settings.per_joint_plots = true,
            StartView::Presenter if !settings.presenter => {
                settings.presenter = true;
                settings.presenter_switched();
            }
            StartView::Presenter => {}
        }
    }
    settings
}

/// The stick figure's renderer, in egui-wgpu's callback resources.
pub(super) fn install_renderer(cc: &eframe::CreationContext<'_>) -> Result<()> {
    let render_state = cc
        .wgpu_render_state
        .as_ref()
        .context("gaitlab needs the wgpu renderer")?;
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(StickRenderer::new(
            &render_state.device,
            render_state.target_format,
        ));
    let info = render_state.adapter.get_info();
    log::info!(
        "wgpu adapter: {:?} {} ({:?})",
        info.backend,
        info.name,
        info.device_type
    );
    Ok(())
}

/// The simulation thread on `config`, at the settings' speed, with the comparisons the
/// command line asks (a soak compares both SMC laws unless told otherwise).
pub(super) fn start_sim(
    cc: &eframe::CreationContext<'_>,
    config: &Config,
    settings: &UiSettings,
    options: &AppOptions,
) -> Result<(SimHandle, Vec<Comparison>)> {
    let ctx = cc.egui_ctx.clone();
    let sim = SimHandle::spawn(config.clone(), true, move || ctx.request_repaint())?;
    let speed = if settings.max_speed {
        Speed::AsFastAsPossible
    } else {
        Speed::Factor(settings.speed)
    };
    sim.send(SimCommand::SetSpeed(speed));
    // a soak walks without stopping whatever the saved settings say
    if settings.pause_at_step && options.soak.is_none() {
        sim.send(SimCommand::PauseAtStepChange(true));
    }
    let mut compare = options.compare.clone();
    if options.soak.is_some() && compare.is_empty() {
        compare = vec![ControllerKind::SmcSign, ControllerKind::SmcBoundaryLayer];
    }
    let comparisons: Vec<Comparison> = compare
        .iter()
        .map(|&kind| {
            let mut c = config.controller;
            c.kind = kind;
            Comparison::law(kind.label(), c)
        })
        .collect();
    if !comparisons.is_empty() {
        sim.send(SimCommand::SetComparisons(comparisons.clone()));
    }
    Ok((sim, comparisons))
}
