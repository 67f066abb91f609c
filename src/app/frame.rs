//! One frame of the app: `logic` (the state's updates, the runs' polling, the files
//! received), then `ui` (the panels, the 3D view and the windows), then the status.

use egui::{RichText, Ui};

use super::FtApp;
use crate::diagnostics::web_status;
use crate::panels::robot_panel::RobotAction;
use crate::panels::{
    analysis_panel, compare_panel, failure_chart, joint_panel, length_scale_control,
    manifold_panel, readouts, selfmotion_panel,
};
use crate::state::model::ArmModel;
use crate::state::{file_io, permalink};
use crate::style::{palette, shown_text};

impl FtApp {
    /// Runs one frame into `ui` (the root ui of the window): the state updates (stepper,
    /// analyses), then the panels, then the status and the smoke-test exit.
    pub fn show(&mut self, ui: &mut Ui) {
        let t_start = web_time::Instant::now();
        self.logic(ui.ctx());
        self.ui(ui);
        self.picture.view_rect = self.diagnostics.rects.view;
        let status = self.build_status();
        web_status::publish(&status);
        self.diagnostics.status = Some(status);
        self.diagnostics.ui_ms = t_start.elapsed().as_secs_f64() * 1e3;
        self.smoke_exit(ui.ctx());
    }

    /// The frame's state updates, before any ui: the diagnostics' frame count and benchmarks,
    /// the self-motion stepper on its time budget, the runs' polling and the files received
    /// (a drop, Load…), parsed here and not in the ui.
    ///
    /// Not [`eframe::App::logic`]: eframe also calls that while the window is hidden.
    fn logic(&mut self, ctx: &egui::Context) {
        self.diagnostics.on_frame_start(ctx);
        self.diagnostics.benchmarks(
            ctx,
            self.state.model.robot(),
            &mut self.analyses.volume.view,
        );
        let dt = self.diagnostics.frame_dt;
        // The shown motion is paced by the stable frame time (egui's prediction after an
        // idle gap), so pressing play after a pause does not jump.
        let motion_dt = f64::from(ctx.input(|i| i.stable_dt));
        self.selfmotion
            .on_frame(&mut self.state.model, &self.state.motion, motion_dt);
        if self.selfmotion.is_running() {
            ctx.request_repaint();
        }
        self.analyses.on_frame(ctx, dt);
        self.manifold.on_frame(ctx, dt);
        if let Some(theta) = self.manifold.advance_glide(&self.state.model, motion_dt) {
            // Gliding along the traced manifold (a click on its plot): the pose is held.
            self.selfmotion.pause();
            self.selfmotion.invalidate();
            self.state.model.set_theta(&theta);
            ctx.request_repaint();
        }
        self.compare.on_frame(ctx, dt);
        self.analyses.volume.poll(self.state.model.robot());
        self.picture(ctx);
        // A robot file dropped onto the window or the page loads like one from Load….
        let dropped = ctx.input(|i| i.raw.dropped_files.clone());
        if let Some(file) = dropped.first() {
            self.robot_panel.offer_dropped(ctx, file);
            if dropped.len() > 1 {
                self.notice = Some(format!(
                    "{} files dropped; loading the first only",
                    dropped.len()
                ));
            }
        }
        if let Some(robot) = self.robot_panel.receive_files() {
            self.set_model(ArmModel::new(robot));
        }
    }

    /// The PNG of the 3D view: *Save PNG…* asks for a screenshot of the window, which arrives
    /// in a later frame's events; the view's part of it is saved (a file dialog natively, a
    /// download in the browser).
    fn picture(&mut self, ctx: &egui::Context) {
        if self.analyses.volume.take_png_request() {
            self.picture.request(ctx);
        }
        if let Some(png) = self.picture.take_png(ctx.pixels_per_point()) {
            let saved = match png {
                Ok(png) => file_io::save_bytes(file_io::TextKind::Png, "ftarm-view.png", &png),
                Err(e) => Some(Err(e)),
            };
            self.analyses.volume.png_saved(saved);
        }
    }

    /// Lays out the panels, the 3D view and the windows; applies the user's edits and
    /// records where the controls went for the diagnostics.
    fn ui(&mut self, ui: &mut Ui) {
        egui::Panel::top("top_bar").show(ui, |ui| self.top_bar(ui));
        let (edits, play) = egui::Panel::left("left_panel")
            .resizable(true)
            .default_size(400.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical()
                    .show(ui, |ui| self.left_panel(ui))
                    .inner
            })
            .inner;
        if let Some(j) = edits.moved {
            self.selfmotion.user_moved(j, self.state.motion.takeover);
        }
        if edits.locks_changed {
            self.selfmotion.invalidate();
        }
        egui::Panel::right("right_panel")
            .resizable(true)
            .default_size(480.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.right_panel(ui));
            });
        self.view.ghosts = self.manifold.ghosts(&self.state.model);
        let view = egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                let rect = ui.available_rect_before_wrap();
                self.view.show(
                    ui,
                    &self.state.model,
                    &mut self.state.view,
                    self.gpu,
                    &mut self.analyses.volume.view,
                );
                if ui.input(|i| !i.raw.hovered_files.is_empty()) {
                    ui.painter().text(
                        rect.center(),
                        egui::Align2::CENTER_CENTER,
                        "Drop a robot JSON or URDF file to load it",
                        egui::FontId::proportional(22.0),
                        egui::Color32::WHITE,
                    );
                }
                rect
            })
            .inner;
        if self.analyses.open {
            self.analyses.show(ui.ctx(), &self.state.model, view);
        }
        let rects = &mut self.diagnostics.rects;
        (rects.volume_load, rects.volume_png) = self.analyses.volume.take_rects();
        if self.manifold.open
            && let Some(theta) =
                self.manifold
                    .show(ui.ctx(), &self.state.model, self.state.motion.rho, view)
        {
            // A traced point holds the pose: the arm moves along its manifold.
            self.selfmotion.pause();
            self.selfmotion.invalidate();
            self.state.model.set_theta(&theta);
        }
        if self.compare.open
            && let Some(robot) = self.compare.show(ui.ctx(), self.state.model.robot(), view)
        {
            // "Open": the compared arm (with its length scale) replaces the main view's.
            self.set_model(ArmModel::new(robot));
        }
        let rects = &mut self.diagnostics.rects;
        rects.sliders = edits.slider_rects;
        rects.locks = edits.lock_rects;
        rects.play = Some(play);
        rects.view = Some(view);
    }

    /// The joints and the self-motion; returns the joint edits and the play button.
    fn left_panel(&mut self, ui: &mut Ui) -> (joint_panel::JointEdits, egui::Rect) {
        ui.heading("Joints");
        let edits = joint_panel::show(ui, &mut self.state.model, self.selfmotion.is_running());
        ui.separator();
        ui.heading("Self-motion (eq. 8)");
        let play = selfmotion_panel::show(
            ui,
            &mut self.selfmotion,
            &mut self.state.motion,
            &mut self.state.model,
        );
        (edits, play)
    }

    /// The failure chart, the readouts and the robot panel.
    fn right_panel(&mut self, ui: &mut Ui) {
        ui.heading("Failure tolerance fσm (eqs. 2–4)");
        let chart = failure_chart::show(
            ui,
            self.state.model.report(),
            self.state.model.robot(),
            200.0,
        );
        // A hovered bar shows that failure's ellipsoid; a click pins it (again: unpins).
        self.view.ellipsoids.hovered = chart.hovered;
        if let Some(f) = chart.clicked {
            self.view.ellipsoids.click(f);
        }
        self.diagnostics.rects.failure_bars = chart.bars;
        readouts::show(ui, self.state.model.report());
        if let Some(l) = length_scale_control::show(ui, self.state.model.robot()) {
            match self.state.model.robot().with_length_scale(l) {
                Ok(r) => {
                    // The DH editor's draft keeps the new L for later edits.
                    self.robot_panel.sync(&r);
                    self.state.model.replace_robot(r);
                    self.selfmotion.clear();
                }
                Err(e) => self.notice = Some(e.to_string()),
            }
        }
        ui.separator();
        ui.heading("Robot");
        match self.robot_panel.show(ui, self.state.model.robot()) {
            Some(RobotAction::Load(r)) => {
                self.set_model(ArmModel::new(r));
            }
            Some(RobotAction::Edit(r)) => {
                self.state.model.replace_robot(r);
                self.selfmotion.clear();
            }
            None => {}
        }
    }

    fn top_bar(&mut self, ui: &mut Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.strong("ftarm");
            ui.label("— kinematic fault tolerance (Ben-Gharbia, Maciejewski, Roberts, ICRA 2015)");
            ui.separator();
            ui.label(RichText::new(readouts::k_text(self.state.model.report())).strong());
            ui.separator();
            if ui
                .button("Copy link")
                .on_hover_text("copy a permalink to this robot, θ and locks")
                .clicked()
            {
                let url = permalink::publish(&permalink::encode(&self.state.model));
                ui.ctx().copy_text(url.clone());
                self.link_copied = Some(url);
            }
            let analyses = ui
                .selectable_label(self.analyses.open, "Analyses")
                .on_hover_text("trajectories, workspace slices and the σave table (§III–IV)")
                .accessible_name(analysis_panel::OPEN);
            if analyses.clicked() {
                self.analyses.open = !self.analyses.open;
            }
            self.diagnostics.rects.analyses_button = Some(analyses.rect);
            let manifold = ui
                .selectable_label(self.manifold.open, "Manifold")
                .on_hover_text("the whole self-motion manifold of this pose, K along it (§IV)")
                .accessible_name(manifold_panel::OPEN);
            if manifold.clicked() {
                self.manifold.open = !self.manifold.open;
            }
            self.diagnostics.rects.manifold_button = Some(manifold.rect);
            let compare = ui
                .selectable_label(self.compare.open, "Compare")
                .on_hover_text("arms side by side: K's distribution, structural zeros, best K")
                .accessible_name(compare_panel::OPEN);
            if compare.clicked() {
                self.compare.open = !self.compare.open;
            }
            self.diagnostics.rects.compare_button = Some(compare.rect);
            if let Some(url) = &self.link_copied {
                ui.label(RichText::new(format!("copied: {url}")).small());
            }
        });
        if let Some(n) = self.notice.clone() {
            ui.horizontal(|ui| {
                let n = shown_text::shown(ui, &n);
                ui.colored_label(palette::K_LINE, format!("Note: {n}"));
                if ui.small_button("dismiss").clicked() {
                    self.notice = None;
                }
            });
        }
    }

    /// The smoke test's exit ([`crate::diagnostics::smoke`]), with the figures it checks.
    fn smoke_exit(&mut self, ctx: &egui::Context) {
        let d = &mut self.diagnostics;
        let (model, selfmotion) = (&self.state.model, &self.selfmotion);
        let (frames, renderer) = (d.frames, d.renderer.clone());
        let volume_bench = d.volume_bench.as_ref().map(|b| b.figures);
        d.smoke.on_frame(ctx, frames, &renderer, || {
            let mut lines = vec![format!(
                "drew {frames} frames with renderer {renderer}, K = {:.4}, self-motion {} steps \
                 ({:.0} steps/s while drawing, {:.0} µs per step)",
                model.report().k,
                selfmotion.total_steps(),
                selfmotion.steps_per_second(),
                selfmotion.step_micros()
            )];
            if let Some(b) = volume_bench {
                lines.push(format!(
                    "volume bench: {}",
                    serde_json::to_string(&b).unwrap_or_default()
                ));
            }
            lines
        });
    }
}
