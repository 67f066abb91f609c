//! Self-motion panel: play / pause / single step / reset of the eq. 8 motion
//! `θ̇ = (I − J⁺J)(ρ∇K + ∇I)`, its ρ and speed (a joint speed in rad/s, or fast: steps per
//! frame), what a slider drag does, the live K(t) and
//! I(t) plot, the pose drift and the stepper's finish message.

use egui::{DragValue, RichText, Slider, Ui};
use egui_plot::{Legend, Line, Plot, PlotPoints};

use crate::state::model::ArmModel;
use crate::state::pacing::{DEFAULT_JOINT_SPEED, JOINT_SPEED_RANGE};
use crate::state::selfmotion::{MAX_STEPS_PER_FRAME, MotionSettings, Pace, SelfMotion, TakeOver};
use crate::style::palette;

/// Accessible name of the play / pause button.
pub const PLAY: &str = "play";
/// Accessible name of the single-step button.
pub const STEP: &str = "step";
/// Accessible name of the reset button.
pub const RESET: &str = "reset";
/// Accessible name of the joint-speed slider (rad/s).
pub const JOINT_SPEED: &str = "joint speed";
/// Accessible name of the "fast" checkbox (steps per frame instead of a joint speed).
pub const FAST: &str = "fast";
/// Accessible name of the steps-per-frame slider (fast).
pub const STEPS_PER_FRAME: &str = "steps per frame";

/// Draws the panel and applies the button presses; returns where the play button is.
pub fn show(
    ui: &mut Ui,
    sm: &mut SelfMotion,
    settings: &mut MotionSettings,
    model: &mut ArmModel,
) -> egui::Rect {
    let play_rect = ui
        .horizontal(|ui| {
            let running = sm.is_running();
            let play = ui
                .button(if running { "Pause" } else { "Play" })
                .on_hover_text("run the self-motion of eq. 8 (the end effector stays put)")
                .accessible_name(PLAY);
            if play.clicked() {
                if running {
                    sm.pause();
                } else {
                    sm.play(model, settings.rho);
                }
            }
            if ui
                .add_enabled(!running, egui::Button::new("Step"))
                .on_hover_text("one stepper step")
                .accessible_name(STEP)
                .clicked()
            {
                sm.single_step(model, settings.rho);
            }
            if ui
                .add_enabled(sm.can_reset(), egui::Button::new("Reset"))
                .on_hover_text("back to where play was first pressed")
                .accessible_name(RESET)
                .clicked()
            {
                sm.reset(model);
            }
            ui.label(format!("steps: {}", sm.total_steps()));
            if running {
                ui.label(format!("{:.0} steps/s", sm.steps_per_second()));
            }
            play.rect
        })
        .inner;
    ui.horizontal(|ui| {
        ui.label("ρ")
            .on_hover_text("weight of K against I in eq. 8");
        let mut rho = settings.rho;
        if ui
            .add(
                DragValue::new(&mut rho)
                    .range(0.0..=100.0)
                    .speed(0.05)
                    .max_decimals(3),
            )
            .accessible_name("rho")
            .changed()
            && rho.is_finite()
        {
            settings.rho = rho;
            sm.invalidate();
        }
    });
    ui.horizontal(|ui| speed_controls(ui, settings));
    ui.horizontal(|ui| {
        ui.label("slider drag while running:");
        ui.radio_value(&mut settings.takeover, TakeOver::Pause, "pause");
        ui.radio_value(&mut settings.takeover, TakeOver::Continue, "continue");
    });
    let (dp, dr) = sm.drift();
    ui.label(format!(
        "pose drift: {:.1e} m, {:.1e} rad (held end-effector pose)",
        dp, dr
    ))
    .on_hover_text("largest pose error of any accepted step, after the Newton correction");
    if let Some(notice) = sm.notice() {
        ui.label(RichText::new(notice).color(palette::K_LINE));
    }
    if let Some(f) = sm.finish() {
        let color = if f.is_converged() {
            palette::BEST
        } else {
            palette::WORST
        };
        ui.label(RichText::new(f.message()).color(color));
    }
    if let Some(e) = sm.error() {
        ui.colored_label(palette::WORST, e);
    }
    history_plot(ui, sm);
    play_rect
}

/// The joint-speed slider, or with "fast" ticked the steps-per-frame slider.
fn speed_controls(ui: &mut Ui, settings: &mut MotionSettings) {
    ui.label("speed");
    let mut fast = settings.pace == Pace::Fast;
    let slider_width = (ui.available_width() - 150.0).clamp(60.0, 300.0);
    ui.spacing_mut().slider_width = slider_width;
    match settings.pace {
        Pace::JointSpeed(mut v) => {
            if ui
                .add(
                    Slider::new(&mut v, JOINT_SPEED_RANGE[0]..=JOINT_SPEED_RANGE[1])
                        .logarithmic(true)
                        .max_decimals(2)
                        .suffix(" rad/s"),
                )
                .on_hover_text("the shown motion's joint-space speed (wall clock)")
                .accessible_name(JOINT_SPEED)
                .changed()
            {
                settings.pace = Pace::JointSpeed(v).sanitized();
            }
        }
        Pace::Fast => {
            ui.add(
                Slider::new(&mut settings.steps_per_frame, 1..=MAX_STEPS_PER_FRAME)
                    .logarithmic(true)
                    .suffix(" steps/frame"),
            )
            .accessible_name(STEPS_PER_FRAME);
        }
    }
    if ui
        .checkbox(&mut fast, "fast")
        .on_hover_text("flat out: stepper steps per frame, each shown as it lands")
        .accessible_name(FAST)
        .changed()
    {
        settings.pace = if fast {
            Pace::Fast
        } else {
            Pace::JointSpeed(DEFAULT_JOINT_SPEED)
        };
    }
}

fn history_plot(ui: &mut Ui, sm: &SelfMotion) {
    let h = sm.history();
    let k: PlotPoints<'_> = h.iter().map(|s| [s.t, finite(s.k)]).collect();
    let i: PlotPoints<'_> = h.iter().map(|s| [s.t, finite(s.isotropy)]).collect();
    Plot::new("history_plot")
        .height(140.0)
        .legend(Legend::default())
        .include_y(0.0)
        .include_x(0.0)
        .x_axis_label("time (s)")
        .allow_scroll(false)
        .show(ui, |plot_ui| {
            plot_ui.line(Line::new("K(t)", k).color(palette::K_LINE).width(2.0));
            plot_ui.line(Line::new("I(t)", i).color(palette::BOUND_LINE).width(1.5));
        });
}

fn finite(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}
