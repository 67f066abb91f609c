//! The Compare window: arms side by side, as `ftarm compare` does — per arm
//! the distribution of K (eq. 3) over N uniform configurations, the joint whose failure sets
//! it, whether K is structurally zero (and why), the best K of a short optimize run, σave
//! (eq. 6), the reach and the length scale L. The arms are any presets plus the arm in the main
//! view when it is not one. Runs go through [`crate::runs::analysis_runner`] (a background thread
//! natively, time-sliced in the browser), cancellable with the finished arms kept; the table
//! sorts by a click on a column header and "Open" loads an arm into the main view.

use egui::{DragValue, ProgressBar, RichText, Ui};
use egui_plot::{Bar, BarChart, BoxElem, BoxPlot, BoxSpread, Legend, Plot};

use crate::diagnostics::web_status::{CompareArmStatus, CompareStatus};
use crate::panels::robot_panel::{preset_key_of, preset_label};
use crate::runs::analysis_runner::{AnyJob, CompareOutcome, Outcome, RunState, Runner, Spec};
use crate::state::file_io::{TextKind, save_text};
use crate::style::palette;
use ftarm::analysis::compare::{ArmComparison, CompareConfig};
use ftarm::error::Error;
use ftarm::model::length_scale::LengthScale;
use ftarm::model::presets::{PRESETS, preset};
use ftarm::model::robot::Robot;

/// Accessible name of the top bar's button that opens the window.
pub const OPEN: &str = "compare";
/// Accessible name of the run button.
pub const RUN: &str = "compare run";
/// Accessible name of the cancel button.
pub const CANCEL: &str = "compare cancel";
/// Accessible name of the CSV export button.
pub const EXPORT: &str = "compare export";
/// Text (and accessible name) of the checkbox of the arm in the main view.
pub const THIS_ARM: &str = "this arm";
/// Configurations per arm in the window (the CLI's default is 2000).
pub const DEFAULT_CONFIGS: usize = 500;
/// The presets picked when the window first opens: a structurally intolerant S-R-S arm and
/// the paper's optimized one.
pub const DEFAULT_PICKED: [&str; 2] = ["pa10", "optimized"];

/// Accessible name of the "Open" button of the arm called `name`.
pub fn open_name(name: &str) -> String {
    format!("compare open {name}")
}

/// Accessible name of the checkbox of the preset `key` (or of [`THIS_ARM`]).
pub fn pick_name(key: &str) -> String {
    format!("compare pick {key}")
}

/// Accessible name of the header button that sorts by `column`.
pub fn sort_name(column: Column) -> String {
    format!("compare sort {}", column.key())
}

/// Which L every arm is compared with ([`ftarm::model::length_scale`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Scale {
    /// Each arm's own (1 m unless its file sets one).
    Own,
    /// L = 1 m: the paper's units.
    OneMetre,
    /// `auto`: each arm's characteristic length.
    Auto,
}

impl Scale {
    /// Every choice.
    pub const ALL: [Self; 3] = [Self::Own, Self::OneMetre, Self::Auto];

    /// Radio label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Own => "each arm's own",
            Self::OneMetre => "1 m",
            Self::Auto => "auto",
        }
    }

    /// `robot` with this length scale.
    pub fn apply(self, robot: &Robot) -> Result<Robot, Error> {
        match self {
            Self::Own => Ok(robot.clone()),
            Self::OneMetre => LengthScale::Metres(1.0).apply(robot, "length scale"),
            Self::Auto => LengthScale::Auto.apply(robot, "length scale"),
        }
    }
}

/// A column of the results table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Column {
    /// The arm's name.
    Name,
    /// Median K.
    Median,
    /// 90th percentile.
    P90,
    /// 99th percentile.
    P99,
    /// Largest K sampled.
    Max,
    /// Fraction K > γ.
    Above,
    /// Best K found.
    BestK,
    /// Structural zero (sorted by its joint).
    Structural,
    /// σave (eq. 6).
    SigmaAve,
    /// Reach, m.
    Reach,
    /// Length scale, m.
    LengthScale,
}

impl Column {
    /// Every column, in table order.
    pub const ALL: [Self; 11] = [
        Self::Name,
        Self::Median,
        Self::P90,
        Self::P99,
        Self::Max,
        Self::Above,
        Self::BestK,
        Self::Structural,
        Self::SigmaAve,
        Self::Reach,
        Self::LengthScale,
    ];

    /// Header text.
    pub fn label(self) -> &'static str {
        match self {
            Self::Name => "arm",
            Self::Median => "K median",
            Self::P90 => "K p90",
            Self::P99 => "K p99",
            Self::Max => "K max",
            Self::Above => "K > γ",
            Self::BestK => "best K",
            Self::Structural => "structural zero",
            Self::SigmaAve => "σave",
            Self::Reach => "reach [m]",
            Self::LengthScale => "L [m]",
        }
    }

    /// Short key for the accessible name.
    pub fn key(self) -> &'static str {
        match self {
            Self::Name => "name",
            Self::Median => "median",
            Self::P90 => "p90",
            Self::P99 => "p99",
            Self::Max => "max",
            Self::Above => "above",
            Self::BestK => "best",
            Self::Structural => "structural",
            Self::SigmaAve => "sigma_ave",
            Self::Reach => "reach",
            Self::LengthScale => "length_scale",
        }
    }

    /// Orders `a` before `b` ascending (numbers by `total_cmp`; a structural zero by its
    /// joint, the tolerant arms last).
    fn cmp(self, a: &ArmComparison, b: &ArmComparison) -> std::cmp::Ordering {
        let num = |f: fn(&ArmComparison) -> f64| f(a).total_cmp(&f(b));
        match self {
            Self::Name => a.name.cmp(&b.name),
            Self::Median => num(|r| r.k_median),
            Self::P90 => num(|r| r.k_p90),
            Self::P99 => num(|r| r.k_p99),
            Self::Max => num(|r| r.k_max),
            Self::Above => num(|r| r.fraction_above),
            Self::BestK => num(|r| r.best_k),
            Self::Structural => {
                let key = |r: &ArmComparison| (!r.structural_zero, r.structural_joint);
                key(a).cmp(&key(b))
            }
            Self::SigmaAve => num(|r| r.sigma_ave),
            Self::Reach => num(|r| r.reach),
            Self::LengthScale => num(|r| r.length_scale),
        }
    }
}

/// The run in progress or last finished, with the robots it compares (row i is robot i).
#[derive(Debug)]
struct Run {
    runner: Runner,
    robots: Vec<Robot>,
}

/// The window's state.
#[derive(Debug)]
pub struct ComparePanel {
    /// Whether the window is shown.
    pub open: bool,
    /// Per preset of [`PRESETS`]: whether it is compared.
    picked: Vec<bool>,
    this_arm: bool,
    /// N, γ, seed and optimize starts.
    config: CompareConfig,
    scale: Scale,
    threaded: bool,
    run: Option<Run>,
    error: Option<String>,
    export: Option<Result<String, String>>,
    /// The sort column and whether descending; `None`: in the order compared.
    sort: Option<(Column, bool)>,
    run_rect: Option<egui::Rect>,
}

impl Default for ComparePanel {
    fn default() -> Self {
        Self {
            open: false,
            picked: PRESETS
                .iter()
                .map(|p| DEFAULT_PICKED.contains(&p.key))
                .collect(),
            this_arm: false,
            config: CompareConfig {
                configs: DEFAULT_CONFIGS,
                ..CompareConfig::default()
            },
            scale: Scale::Own,
            threaded: cfg!(not(target_arch = "wasm32")),
            run: None,
            error: None,
            export: None,
            sort: None,
            run_rect: None,
        }
    }
}

impl ComparePanel {
    /// Runs time-sliced on the UI thread even natively (tests).
    pub fn set_threaded(&mut self, threaded: bool) {
        self.threaded = threaded;
    }

    /// N, γ, seed and starts, mutably (tests set values the fields' ranges would refuse).
    pub fn config_mut(&mut self) -> &mut CompareConfig {
        &mut self.config
    }

    /// The N, γ, seed and starts of the next run.
    pub fn config(&self) -> &CompareConfig {
        &self.config
    }

    /// Picks (or drops) the preset `key`; false if there is no such preset.
    pub fn pick(&mut self, key: &str, on: bool) -> bool {
        match PRESETS.iter().position(|p| p.key == key) {
            Some(i) => {
                self.picked[i] = on;
                true
            }
            None => false,
        }
    }

    /// Sets the length scale of the next run.
    pub fn set_scale(&mut self, scale: Scale) {
        self.scale = scale;
    }

    /// The sort column and direction (`true`: descending).
    pub fn sort(&self) -> Option<(Column, bool)> {
        self.sort
    }

    /// The state of the last run, if any.
    pub fn state(&self) -> Option<RunState> {
        self.run.as_ref().map(|r| r.runner.state())
    }

    /// Units done and in all of the last run.
    pub fn progress(&self) -> (usize, usize) {
        self.run.as_ref().map_or((0, 0), |r| r.runner.progress())
    }

    /// The last run's (partial) comparison.
    pub fn outcome(&self) -> Option<CompareOutcome> {
        match self.run.as_ref()?.runner.outcome()? {
            Outcome::Compare(c) => Some(c),
            _ => None,
        }
    }

    /// The robots of the last run, in order, with the length scale applied.
    pub fn robots(&self) -> &[Robot] {
        self.run.as_ref().map_or(&[], |r| &r.robots)
    }

    /// Why the last Run was refused, if it was.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Where the Run button was drawn last frame (none while the window is closed).
    pub fn run_rect(&self) -> Option<egui::Rect> {
        self.run_rect.filter(|_| self.open)
    }

    /// The robots to compare: the picked presets in their order, then the arm in the main
    /// view (`current`) when picked and not a preset, each with the chosen length scale.
    pub fn chosen(&self, current: &Robot) -> Result<Vec<Robot>, Error> {
        let mut robots: Vec<Robot> = PRESETS
            .iter()
            .zip(&self.picked)
            .filter(|(_, on)| **on)
            .filter_map(|(p, _)| preset(p.key))
            .collect();
        if self.this_arm && preset_key_of(current).is_none() {
            robots.push(current.clone());
        }
        if robots.is_empty() {
            return Err(Error::invalid("arms", "pick at least one arm to compare"));
        }
        robots.iter().map(|r| self.scale.apply(r)).collect()
    }

    /// Starts a comparison of the chosen arms (replacing a run in progress); bad settings
    /// (N < 2, γ not finite, no arm) leave a message instead.
    pub fn start(&mut self, current: &Robot, ctx: &egui::Context) {
        self.run = None;
        self.export = None;
        let job = self
            .chosen(current)
            .map_err(ftarm::analysis::AnalysisError::from)
            .and_then(|robots| {
                let spec = Spec::Compare(robots.clone(), self.config.clone());
                AnyJob::new(&spec, current, &[]).map(|job| (job, robots))
            });
        match job {
            Ok((job, robots)) => {
                self.error = None;
                self.run = Some(Run {
                    runner: Runner::start(job, self.threaded, ctx),
                    robots,
                });
            }
            Err(e) => self.error = Some(e.to_string()),
        }
    }

    /// Cancels the run in progress (the finished arms stay).
    pub fn cancel(&mut self) {
        if let Some(r) = &mut self.run {
            r.runner.cancel();
        }
    }

    /// Advances a time-sliced run; called every frame, window open or not, with the last
    /// frame's duration in seconds (the Analyses window's budget).
    pub fn on_frame(&mut self, ctx: &egui::Context, frame_dt: f64) {
        if let Some(r) = &mut self.run {
            r.runner.on_frame_dt(ctx, frame_dt);
        }
    }

    /// The status element's `compare`.
    pub fn status(&self) -> CompareStatus {
        let (done, total) = self.progress();
        CompareStatus {
            open: self.open,
            state: self.state().map_or("idle", RunState::name).to_owned(),
            done,
            total,
            arms: self
                .outcome()
                .map(|o| {
                    o.rows
                        .iter()
                        .map(|r| CompareArmStatus {
                            name: r.name.clone(),
                            k_median: r.k_median,
                            structural_zero: r.structural_zero,
                            structural_joint: r.structural_joint,
                        })
                        .collect()
                })
                .unwrap_or_default(),
        }
    }

    /// Draws the window (when open) over `area`; returns the arm whose "Open" was clicked.
    pub fn show(
        &mut self,
        ctx: &egui::Context,
        current: &Robot,
        area: egui::Rect,
    ) -> Option<Robot> {
        self.run_rect = None;
        let mut open = self.open;
        let opened = egui::Window::new("Compare arms")
            .open(&mut open)
            .default_size([(area.width() - 20.0).clamp(360.0, 760.0), 640.0])
            .default_pos(area.min + egui::vec2(30.0, 30.0))
            .vscroll(true)
            .show(ctx, |ui| self.contents(ui, current))
            .and_then(|r| r.inner)
            .flatten();
        self.open = open;
        opened
    }

    fn contents(&mut self, ui: &mut Ui, current: &Robot) -> Option<Robot> {
        self.arm_checklist(ui, current);
        ui.separator();
        self.settings(ui);
        self.run_controls(ui, current);
        ui.separator();
        let outcome = self.outcome()?;
        let opened = self.table(ui, &outcome);
        self.plots(ui, &outcome);
        opened
    }

    fn arm_checklist(&mut self, ui: &mut Ui, current: &Robot) {
        ui.label("Arms (each over N uniform configurations inside its joint limits):");
        ui.horizontal_wrapped(|ui| {
            for (p, on) in PRESETS.iter().zip(self.picked.iter_mut()) {
                ui.checkbox(on, preset_label(p.key))
                    .accessible_name(pick_name(p.key));
            }
            if preset_key_of(current).is_none() {
                ui.checkbox(&mut self.this_arm, THIS_ARM)
                    .accessible_name(pick_name(THIS_ARM))
                    .on_hover_text(format!("the arm in the main view: {}", current.name()));
            }
        });
    }

    fn settings(&mut self, ui: &mut Ui) {
        let c = &mut self.config;
        ui.horizontal_wrapped(|ui| {
            ui.label("N");
            ui.add(
                DragValue::new(&mut c.configs)
                    .range(0..=1_000_000)
                    .speed(10),
            )
            .on_hover_text("configurations per arm (at least 2)");
            ui.label("γ");
            ui.add(DragValue::new(&mut c.gamma).range(0.0..=10.0).speed(0.01))
                .on_hover_text("the table's K > γ column counts the samples above it");
            ui.label("seed");
            ui.add(DragValue::new(&mut c.seed).speed(1));
            ui.label("optimize starts");
            ui.add(DragValue::new(&mut c.starts).range(1..=256))
                .on_hover_text("starts of the short optimize run that gives the best K");
        });
        ui.horizontal(|ui| {
            ui.label("length scale L");
            for s in Scale::ALL {
                ui.radio_value(&mut self.scale, s, s.label());
            }
        })
        .response
        .on_hover_text(
            "the linear rows of J are divided by L: give every arm 1 m (the paper's units) or \
             auto (its characteristic length) to compare arms of different sizes",
        );
    }

    fn run_controls(&mut self, ui: &mut Ui, current: &Robot) {
        let running = self.state() == Some(RunState::Running);
        ui.horizontal(|ui| {
            let run = ui
                .add_enabled(!running, egui::Button::new("Run"))
                .on_hover_text("compare the picked arms")
                .accessible_name(RUN);
            self.run_rect = Some(run.rect);
            if run.clicked() {
                self.start(current, ui.ctx());
            }
            if running && ui.button("Cancel").accessible_name(CANCEL).clicked() {
                self.cancel();
            }
            if ui
                .add_enabled(self.run.is_some(), egui::Button::new("Export CSV…"))
                .accessible_name(EXPORT)
                .clicked()
                && let Some(o) = self.run.as_ref().and_then(|r| r.runner.outcome())
            {
                self.export = save_text(TextKind::Csv, &o.file_name(), &o.to_csv());
            }
        });
        if let Some(e) = &self.error {
            ui.colored_label(palette::WORST, e);
        }
        if let Some(run) = &self.run {
            let (done, total) = run.runner.progress();
            let state = run.runner.state();
            let frac = if total == 0 {
                1.0
            } else {
                done as f32 / total as f32
            };
            ui.add(
                ProgressBar::new(frac)
                    .show_percentage()
                    .animate(state == RunState::Running),
            );
            ui.label(
                RichText::new(format!(
                    "{}: {done} of {total} units, {} arms, in {:.1} s",
                    state.name(),
                    run.robots.len(),
                    run.runner.elapsed_s()
                ))
                .small(),
            );
            if let Some(f) = run.runner.failure() {
                ui.colored_label(palette::WORST, f);
            }
        }
        match &self.export {
            Some(Ok(m)) => {
                ui.label(RichText::new(m).small());
            }
            Some(Err(e)) => {
                ui.colored_label(palette::WORST, e);
            }
            None => {}
        }
    }

    /// The rows' order: by the sort column, else as compared.
    pub fn order(&self, rows: &[ArmComparison]) -> Vec<usize> {
        let mut order: Vec<usize> = (0..rows.len()).collect();
        if let Some((col, desc)) = self.sort {
            order.sort_by(|&a, &b| {
                let o = col.cmp(&rows[a], &rows[b]);
                if desc { o.reverse() } else { o }
            });
        }
        order
    }

    /// The table; returns the robot whose "Open" was clicked.
    fn table(&mut self, ui: &mut Ui, outcome: &CompareOutcome) -> Option<Robot> {
        let gamma = outcome.rows.first().map_or(self.config.gamma, |r| r.gamma);
        ui.label(format!(
            "K (eq. 3) over the samples; K > γ = {gamma}; σave (eq. 6); best K: a short \
             optimize run and the ascent from the best sample. Click a header to sort."
        ));
        let order = self.order(&outcome.rows);
        let mut opened = None;
        let mut sort = self.sort;
        egui::ScrollArea::horizontal().show(ui, |ui| {
            egui::Grid::new("compare_table")
                .striped(true)
                .spacing([10.0, 4.0])
                .show(ui, |ui| {
                    ui.label("");
                    for col in Column::ALL {
                        let arrow = match sort {
                            Some((c, true)) if c == col => " v",
                            Some((c, false)) if c == col => " ^",
                            _ => "",
                        };
                        if ui
                            .add(
                                egui::Button::new(
                                    RichText::new(format!("{}{arrow}", col.label())).strong(),
                                )
                                .frame(false),
                            )
                            .accessible_name(sort_name(col))
                            .clicked()
                        {
                            sort = match sort {
                                Some((c, desc)) if c == col => Some((col, !desc)),
                                _ => Some((col, col != Column::Name && col != Column::Structural)),
                            };
                        }
                    }
                    ui.end_row();
                    for i in order {
                        let r = &outcome.rows[i];
                        if ui
                            .small_button("Open")
                            .on_hover_text("load this arm into the main view")
                            .accessible_name(open_name(&r.name))
                            .clicked()
                        {
                            opened = self.run.as_ref().and_then(|run| run.robots.get(i).cloned());
                        }
                        row_cells(ui, r);
                        ui.end_row();
                    }
                    if let Some(p) = &outcome.provisional {
                        ui.label(RichText::new("running").italics().small())
                            .on_hover_text(format!(
                                "provisional: {} samples so far, no optimize run yet",
                                p.configs
                            ));
                        row_cells(ui, p);
                        ui.end_row();
                    }
                });
            // Room for the floating horizontal scroll bar, which would cover the last row.
            ui.add_space(
                ui.spacing().scroll.bar_width + 2.0 * ui.spacing().scroll.bar_outer_margin + 4.0,
            );
        });
        self.sort = sort;
        opened
    }

    /// Box plots of K per arm and the worst-joint shares as stacked bars.
    fn plots(&self, ui: &mut Ui, outcome: &CompareOutcome) {
        let rows: Vec<&ArmComparison> = outcome
            .rows
            .iter()
            .chain(outcome.provisional.as_ref())
            .collect();
        if rows.is_empty() {
            return;
        }
        let names: Vec<String> = rows.iter().map(|r| r.name.clone()).collect();
        let label = move |names: &[String], x: f64| -> String {
            let i = x.round();
            if (x - i).abs() < 1e-6 && i >= 0.0 {
                names.get(i as usize).cloned().unwrap_or_default()
            } else {
                String::new()
            }
        };
        let boxes: Vec<BoxElem> = rows
            .iter()
            .enumerate()
            .map(|(i, r)| {
                BoxElem::new(
                    i as f64,
                    BoxSpread::new(r.k_min, r.k_p25, r.k_median, r.k_p75, r.k_max),
                )
                .name(&r.name)
                .box_width(0.5)
            })
            .collect();
        ui.label("K per arm: box = quartiles and median, whiskers = min and max.");
        let box_names = names.clone();
        Plot::new("compare_k_boxes")
            .height(200.0)
            .include_y(0.0)
            .allow_scroll(false)
            .y_axis_label("K")
            .x_axis_formatter(move |m, _| label(&box_names, m.value))
            .show(ui, |p| {
                p.box_plot(BoxPlot::new("K", boxes).color(palette::K_LINE));
            });
        ui.label("Which joint's failure sets K: share of the samples.");
        let joints = rows
            .iter()
            .map(|r| r.worst_joint_share.len())
            .max()
            .unwrap_or(0);
        let mut charts: Vec<BarChart> = Vec::with_capacity(joints);
        for j in 0..joints {
            let bars: Vec<Bar> = rows
                .iter()
                .enumerate()
                .map(|(i, r)| {
                    Bar::new(i as f64, r.worst_joint_share.get(j).copied().unwrap_or(0.0))
                        .width(0.5)
                })
                .collect();
            let colour = palette::gradient32(j as f32 / (joints.max(2) - 1) as f32);
            let chart = {
                let below: Vec<&BarChart> = charts.iter().collect();
                BarChart::new(format!("joint {}", j + 1), bars)
                    .color(colour)
                    .stack_on(&below)
            };
            charts.push(chart);
        }
        Plot::new("compare_worst_shares")
            .height(200.0)
            .include_y(0.0)
            .include_y(1.0)
            .allow_scroll(false)
            .legend(Legend::default())
            .y_axis_label("share")
            .x_axis_formatter(move |m, _| label(&names, m.value))
            .show(ui, |p| {
                for c in charts {
                    p.bar_chart(c);
                }
            });
    }
}

/// One row's cells, the structural zero's reason on hover.
fn row_cells(ui: &mut Ui, r: &ArmComparison) {
    ui.label(&r.name);
    for x in [r.k_median, r.k_p90, r.k_p99, r.k_max] {
        ui.label(format!("{x:.4}"));
    }
    ui.label(format!("{:.1} %", 100.0 * r.fraction_above));
    ui.label(format!("{:.4}", r.best_k));
    if r.structural_zero {
        let text = match r.structural_joint {
            Some(j) => format!("yes (joint {j})"),
            None => "yes".to_owned(),
        };
        ui.colored_label(palette::WORST, text)
            .on_hover_text(r.reason.as_deref().unwrap_or("K = 0 at every sample"));
    } else {
        ui.label("no");
    }
    ui.label(format!("{:.4}", r.sigma_ave));
    ui.label(format!("{:.3}", r.reach));
    ui.label(format!("{}", r.length_scale));
}
