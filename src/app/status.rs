//! The status JSON of the frame just drawn (`#ftarm-status`, docs/app.md "Status element for
//! tests"), built from the app's state, its panels and the diagnostics they recorded.

use super::FtApp;
use crate::diagnostics::web_status::{self, Status, rect_px};
use crate::state::{pacing, permalink};

impl FtApp {
    /// The status of the frame just drawn, from the state and the diagnostics.
    pub(super) fn build_status(&self) -> Status {
        let analysis_rects = self.analyses.rects();
        let d = &self.diagnostics;
        let rects = &d.rects;
        let m = self.state.model.report();
        let robot = self.state.model.robot();
        Status {
            k: finite(m.k),
            length_scale: robot.length_scale(),
            worst_joint: m.worst_joint,
            isotropy: finite(m.isotropy),
            theta_deg: self.state.model.theta_deg(),
            steps: self.selfmotion.total_steps(),
            running: self.selfmotion.is_running(),
            steps_per_s: self.selfmotion.steps_per_second(),
            joint_speed: match self.state.motion.pace {
                pacing::Pace::JointSpeed(v) => Some(v),
                pacing::Pace::Fast => None,
            },
            motion_s: self.selfmotion.clock(),
            step_us: self.selfmotion.step_micros(),
            frame_ms: d.frame_dt * 1e3,
            ui_ms: d.ui_ms,
            frames: d.frames,
            inputs: d.inputs.with_files(),
            robot: robot.name().to_owned(),
            robot_source: robot.spec().description.clone(),
            joint_names: (0..robot.dof()).map(|i| robot.joint_name(i)).collect(),
            ranges_deg: (0..robot.dof())
                .map(|i| self.state.model.range_deg(i))
                .collect(),
            link: permalink::encode(&self.state.model),
            view_extent: self.view.extent(),
            chain_picker: self.robot_panel.picker().map(|p| web_status::PickerStatus {
                file: p.file().to_owned(),
                base: p.base().to_owned(),
                tips: p.tips().iter().map(|t| t.link.clone()).collect(),
                tip: p.tip().map(str::to_owned),
                error: p.error().map(str::to_owned),
            }),
            renderer: d.renderer.clone(),
            sliders: rects.sliders.iter().map(|r| rect_px(*r)).collect(),
            play: rects.play.map(rect_px),
            view: rects.view.map(rect_px),
            locks: rects.locks.iter().map(|r| rect_px(*r)).collect(),
            presets: self
                .robot_panel
                .preset_rects()
                .iter()
                .map(|r| rect_px(*r))
                .collect(),
            files: self.robot_panel.button_rects().map(|r| r.map(rect_px)),
            file_status: self.robot_panel.status().map(|r| match r {
                Ok(s) => s.clone(),
                Err(e) => format!("error: {e}"),
            }),
            notice: self.notice.clone(),
            kernel_bench: d.kernel_bench,
            volume_bench: d.volume_bench.as_ref().map(|b| b.figures),
            finish: self.selfmotion.finish().map(|f| f.message().to_owned()),
            analysis_open: rects.analyses_button.map(rect_px),
            analysis_start: analysis_rects.start.map(rect_px),
            analysis_cancel: analysis_rects.cancel.map(rect_px),
            analysis_volume_tab: analysis_rects.volume_tab.map(rect_px),
            analysis: self.analysis_status(),
            manifold: self
                .manifold
                .status(&self.state.model, self.view.ghosts_drawn()),
            compare_open: rects.compare_button.map(rect_px),
            compare_run: self.compare.run_rect().map(rect_px),
            compare: self.compare.status(),
            manifold_open: rects.manifold_button.map(rect_px),
            manifold_trace: self.manifold.rects().0.map(rect_px),
            manifold_plot: self.manifold.rects().1.map(rect_px),
            tool_position: self
                .state
                .model
                .kinematics()
                .end_effector
                .translation
                .into(),
            tool_rotation: {
                let r = &self.state.model.kinematics().end_effector.rotation;
                [0, 1, 2].map(|i| [0, 1, 2].map(|k| r[(i, k)]))
            },
            failure_bars: rects.failure_bars.iter().map(|r| rect_px(*r)).collect(),
            ellipsoids: self.ellipsoid_status(),
            volume: self.analyses.volume.status(self.view.cells_drawn()),
            volume_load: rects.volume_load.map(rect_px),
            volume_png: rects.volume_png.map(rect_px),
        }
    }

    /// The ellipsoids drawn last frame, for the status.
    fn ellipsoid_status(&self) -> web_status::EllipsoidStatus {
        let shown = self.view.shown_ellipsoids();
        let axes = |whole: bool| {
            shown
                .iter()
                .find(|e| e.failure.is_none() == whole)
                .map(|e| e.semi_axes)
        };
        let o = &self.view.ellipsoids;
        web_status::EllipsoidStatus {
            shown: shown.len(),
            motion: o.motion().name().to_owned(),
            failure: shown.iter().find_map(|e| e.failure).map(|f| f + 1),
            pinned: o.pinned.map(|f| f + 1),
            semi_axes_m: axes(true),
            failure_semi_axes_m: axes(false),
        }
    }

    /// Where the last analysis run stands, for the status.
    fn analysis_status(&self) -> Option<web_status::AnalysisStatus> {
        self.analyses.state().map(|state| {
            let (done, total) = self.analyses.progress();
            web_status::AnalysisStatus {
                kind: self.analyses.run_kind().map_or("", |k| k.name()).to_owned(),
                state: state.name().to_owned(),
                done,
                total,
                runs: self.analyses.runs(),
            }
        })
    }
}

fn finite(x: f64) -> f64 {
    if x.is_finite() { x } else { 0.0 }
}
