//! The workspace in 3-D (Figs. 5, 6 and 8 as a volume): every point of a
//! [`WorkspaceCloud`] — a 3-D grid computed in the Analyses window, or a result file of
//! `ftarm volume`, `slice` or `workspace` — drawn in the 3D view as a small translucent box
//! coloured by its share of the orientation volume, with a threshold that hides the points
//! below a share and a clipping plane to look inside. What is drawn is decided here, on the
//! CPU, so it can be counted headless; the boxes are instanced ([`CellInstance`]) and
//! uploaded only when what is drawn changes.

use std::sync::Arc;

use egui::{Color32, Rect, RichText, Ui};
use ftarm::analysis::slice::SliceQuantity;
use ftarm::analysis::workspace_cloud::{CloudPoint, CloudSource, WorkspaceCloud};
use glam::Vec3;

use crate::style::palette;
use crate::view3d::arm_mesh::CellInstance;

/// Accessible name of the threshold slider.
pub const THRESHOLD: &str = "volume threshold";
/// Accessible name of the clipping plane's checkbox.
pub const CLIP: &str = "volume clip";
/// Accessible name of the clipping plane's offset slider.
pub const CLIP_OFFSET: &str = "volume clip offset";

/// Accessible name of the clipping plane's radio button for axis `i` (0, 1, 2: x, y, z).
pub fn clip_axis_name(i: usize) -> String {
    format!("volume clip axis {}", ["x", "y", "z"][i.min(2)])
}

/// The threshold at start, %: cells with no share at all (the bulk of a fault-tolerant view)
/// are hidden so that the rest can be seen; 0 shows every cell.
pub const DEFAULT_THRESHOLD_PCT: f64 = 1.0;

/// Edge of a drawn box as a fraction of its cell (the gaps let the eye see inside).
pub const BOX_FRACTION: f64 = 0.7;

/// A clipping plane: the points on one side of `axis` = `offset` are hidden.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clip {
    /// Whether the plane clips.
    pub enabled: bool,
    /// 0, 1, 2 for x, y, z.
    pub axis: usize,
    /// Where the plane is, relative to the ball's centre, m.
    pub offset: f64,
    /// Keep the points below the plane (else those above).
    pub keep_below: bool,
}

impl Default for Clip {
    fn default() -> Self {
        Self {
            enabled: false,
            axis: 1,
            offset: 0.0,
            keep_below: true,
        }
    }
}

impl Clip {
    /// Whether `p` (relative to the ball's centre) is kept.
    pub fn keeps(&self, p: [f64; 3]) -> bool {
        if !self.enabled {
            return true;
        }
        let x = p[self.axis.min(2)];
        if self.keep_below {
            x <= self.offset
        } else {
            x >= self.offset
        }
    }
}

/// What is shown and where it came from.
#[derive(Debug, Clone)]
pub struct VolumeSource {
    /// The points.
    pub cloud: Arc<WorkspaceCloud>,
    /// Where they came from, for the window and the status ("3-D grid 12³ …", a file name).
    pub label: String,
    /// The tool position at the design configuration, m (the design point, marked).
    pub design_point: Option<[f64; 3]>,
}

/// The drawn boxes of one frame, with the key of what they show (re-uploaded only when it
/// changes).
#[derive(Debug, Clone)]
pub struct CellBatch {
    /// Changes whenever the instances do.
    pub key: u64,
    /// The boxes, far to near for the current view octant.
    pub cells: Vec<CellInstance>,
}

/// The volume view's state.
#[derive(Debug, Clone)]
pub struct VolumeView {
    /// Draw the volume in the 3D view.
    pub show: bool,
    /// The quantity that colours the points.
    pub quantity: SliceQuantity,
    /// Points below this share (%) are hidden.
    pub threshold_pct: f64,
    /// The clipping plane.
    pub clip: Clip,
    /// Opacity of a box.
    pub opacity: f32,
    source: Option<VolumeSource>,
    /// Bumped by every new source.
    generation: u64,
    batch: Option<(BatchKey, Arc<CellBatch>)>,
    /// Points of the source estimated from coarser cells.
    estimated: usize,
    /// The key of the last batch built: never reused, so the renderer re-uploads every new
    /// batch (whatever source it is of).
    last_key: u64,
    /// A new source: the 3D view frames the whole ball on its next draw.
    fit: bool,
    /// [`Self::counts`] for the selection it was counted with (the status asks every frame).
    counted: std::cell::Cell<Option<(CountKey, (usize, usize))>>,
}

/// What [`VolumeView::counts`] depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
struct CountKey {
    generation: u64,
    quantity: SliceQuantity,
    threshold_pct: f64,
    clip: Clip,
}

impl Default for VolumeView {
    fn default() -> Self {
        Self {
            show: true,
            quantity: SliceQuantity::FaultTolerantGlobal,
            threshold_pct: DEFAULT_THRESHOLD_PCT,
            clip: Clip::default(),
            opacity: 0.45,
            source: None,
            generation: 0,
            batch: None,
            last_key: 0,
            estimated: 0,
            fit: false,
            counted: std::cell::Cell::new(None),
        }
    }
}

/// Everything a batch depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
struct BatchKey {
    generation: u64,
    quantity: SliceQuantity,
    threshold_pct: f64,
    clip: Clip,
    opacity: f32,
    octant: [bool; 3],
}

impl VolumeView {
    /// Shows `source` (replacing what was shown); the view frames the whole ball unless the
    /// source is a newer snapshot of the same run (same label).
    pub fn set_source(&mut self, source: VolumeSource) {
        self.fit |= self.source.as_ref().is_none_or(|s| s.label != source.label);
        if !source.cloud.has(self.quantity) {
            self.quantity = SliceQuantity::ALL
                .into_iter()
                .find(|&q| source.cloud.has(q))
                .unwrap_or(SliceQuantity::Reachable);
        }
        self.estimated = source.cloud.points.iter().filter(|p| p.estimated).count();
        self.source = Some(source);
        self.generation += 1;
        self.batch = None;
    }

    /// Shows nothing.
    pub fn clear(&mut self) {
        self.source = None;
        self.estimated = 0;
        self.generation += 1;
        self.batch = None;
    }

    /// Whether the view should frame the ball (once per new source).
    pub fn take_fit(&mut self) -> bool {
        std::mem::take(&mut self.fit) && self.show
    }

    /// The corners of the cube around the ball, m, when something is shown (for framing).
    pub fn bounds(&self) -> Option<[Vec3; 8]> {
        let s = self.source.as_ref().filter(|_| self.show)?;
        let c = Vec3::from(s.cloud.centre.map(|x| x as f32));
        let r = s.cloud.radius as f32;
        Some(std::array::from_fn(|i| {
            let sign = |b: usize| if i >> b & 1 == 1 { 1.0 } else { -1.0 };
            c + Vec3::new(sign(0), sign(1), sign(2)) * r
        }))
    }

    /// What is shown, if anything.
    pub fn source(&self) -> Option<&VolumeSource> {
        self.source.as_ref()
    }

    /// The share of `p` shown, %.
    fn share(&self, p: &CloudPoint) -> Option<f64> {
        p.percent(self.quantity)
    }

    /// Whether point `p` of `cloud` is drawn: its share is at least the threshold and the
    /// clipping plane keeps it.
    fn drawn(&self, cloud: &WorkspaceCloud, p: &CloudPoint) -> bool {
        let c = cloud.centre;
        let rel = [
            p.position[0] - c[0],
            p.position[1] - c[1],
            p.position[2] - c[2],
        ];
        self.share(p).is_some_and(|s| s >= self.threshold_pct) && self.clip.keeps(rel)
    }

    /// Points of the source still estimated from coarser cells (a grid in progress).
    pub fn estimated(&self) -> usize {
        self.estimated
    }

    /// (points drawn, points in the source), counted once per selection.
    pub fn counts(&self) -> (usize, usize) {
        let key = CountKey {
            generation: self.generation,
            quantity: self.quantity,
            threshold_pct: self.threshold_pct,
            clip: self.clip,
        };
        if let Some((k, c)) = self.counted.get()
            && k == key
        {
            return c;
        }
        let c = self.count();
        self.counted.set(Some((key, c)));
        c
    }

    fn count(&self) -> (usize, usize) {
        self.source.as_ref().map_or((0, 0), |s| {
            let drawn = s
                .cloud
                .points
                .iter()
                .filter(|p| self.drawn(&s.cloud, p))
                .count();
            (drawn, s.cloud.points.len())
        })
    }

    /// The boxes to draw with the eye at `eye` (m), far to near: sorted along the diagonal of
    /// the view's octant, which orders the boxes of a grid back to front for any view
    /// direction in that octant. Rebuilt only when the source, an option or the octant
    /// changes; `None` when hidden or empty.
    pub fn batch(&mut self, eye: Vec3) -> Option<Arc<CellBatch>> {
        let source = self.source.as_ref().filter(|_| self.show)?;
        let c = source.cloud.centre;
        let d = eye - Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32);
        let key = BatchKey {
            generation: self.generation,
            quantity: self.quantity,
            threshold_pct: self.threshold_pct,
            clip: self.clip,
            opacity: self.opacity,
            octant: [d.x >= 0.0, d.y >= 0.0, d.z >= 0.0],
        };
        if let Some((k, b)) = &self.batch
            && *k == key
        {
            return Some(b.clone());
        }
        let cloud = &source.cloud;
        let sign = key.octant.map(|s| if s { 1.0 } else { -1.0 });
        let size = (cloud.cell_size * BOX_FRACTION) as f32;
        let mut cells: Vec<(f64, CellInstance)> = cloud
            .points
            .iter()
            .filter(|p| self.drawn(cloud, p))
            .filter_map(|p| {
                let share = self.share(p)?;
                let [r, g, b] = palette::gradient((share / 100.0) as f32);
                let q = p.position;
                let depth = sign[0] * q[0] + sign[1] * q[1] + sign[2] * q[2];
                Some((
                    depth,
                    CellInstance {
                        centre_size: [q[0] as f32, q[1] as f32, q[2] as f32, size],
                        // Estimated from a coarser cell (a grid in progress): faded.
                        color: [r, g, b, self.opacity * if p.estimated { 0.4 } else { 1.0 }],
                    },
                ))
            })
            .collect();
        // Ascending along the eye's octant diagonal: far first.
        cells.sort_by(|a, b| a.0.total_cmp(&b.0));
        self.last_key += 1;
        let batch = Arc::new(CellBatch {
            key: self.last_key,
            cells: cells.into_iter().map(|(_, c)| c).collect(),
        });
        self.batch = Some((key, batch.clone()));
        Some(batch)
    }

    /// The window's controls: what is shown, the quantity, the threshold, the clipping plane
    /// and the opacity.
    pub fn controls(&mut self, ui: &mut Ui) {
        let Some(source) = &self.source else {
            ui.label("Nothing in the 3D view yet: run a 3-D grid or load a result file.");
            return;
        };
        let cloud = source.cloud.clone();
        ui.label(RichText::new(crate::style::shown_text::shown(ui, &source.label)).small());
        let (drawn, total) = self.counts();
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.show, "show in the 3D view");
            ui.label(format!("{drawn} of {total} points drawn"));
        });
        ui.horizontal(|ui| {
            ui.label("colour by");
            for q in SliceQuantity::ALL {
                ui.add_enabled_ui(cloud.has(q), |ui| {
                    ui.radio_value(&mut self.quantity, q, q.label());
                });
            }
        });
        ui.horizontal(|ui| {
            ui.label("hide below");
            ui.add(
                egui::Slider::new(&mut self.threshold_pct, 0.0..=100.0)
                    .suffix(" %")
                    .step_by(0.5),
            )
            .on_hover_text("points whose share of the orientation volume is below this are hidden")
            .accessible_name(THRESHOLD);
        });
        let r = cloud.radius.max(1e-3);
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.clip.enabled, "clip at")
                .accessible_name(CLIP);
            for (i, name) in ["x", "y", "z"].iter().enumerate() {
                ui.radio_value(&mut self.clip.axis, i, *name)
                    .accessible_name(clip_axis_name(i));
            }
            ui.add_enabled(
                self.clip.enabled,
                egui::Slider::new(&mut self.clip.offset, -r..=r).suffix(" m"),
            )
            .accessible_name(CLIP_OFFSET);
            ui.add_enabled_ui(self.clip.enabled, |ui| {
                ui.radio_value(&mut self.clip.keep_below, true, "keep below");
                ui.radio_value(&mut self.clip.keep_below, false, "above");
            });
        });
        ui.horizontal(|ui| {
            ui.label("opacity");
            ui.add(egui::Slider::new(&mut self.opacity, 0.05..=1.0))
                .accessible_name("volume opacity");
        });
        ui.label(
            RichText::new(format!(
                "{} · {} orientations per point · γ = {} · cell {:.3} m",
                source_name(cloud.source),
                cloud.orientations,
                cloud.threshold,
                cloud.cell_size
            ))
            .small(),
        );
    }

    /// The colour bar over the 3D view (bottom left of `rect`), when something is drawn.
    pub fn paint_colour_bar(&self, painter: &egui::Painter, rect: Rect) {
        if !self.show || self.source.is_none() {
            return;
        }
        let bar = Rect::from_min_size(
            egui::pos2(rect.left() + 12.0, rect.bottom() - 40.0),
            egui::vec2(180.0, 10.0),
        );
        let steps = 36;
        let w = bar.width() / steps as f32;
        for i in 0..steps {
            let t = i as f32 / (steps - 1) as f32;
            painter.rect_filled(
                Rect::from_min_size(
                    egui::pos2(bar.min.x + i as f32 * w, bar.min.y),
                    egui::vec2(w + 0.5, bar.height()),
                ),
                0.0,
                palette::gradient32(t),
            );
        }
        let font = egui::FontId::proportional(11.0);
        let text = Color32::from_gray(210);
        painter.text(
            bar.left_top() - egui::vec2(0.0, 3.0),
            egui::Align2::LEFT_BOTTOM,
            format!("{}, % of π²", self.quantity.label()),
            font.clone(),
            text,
        );
        painter.text(
            bar.left_bottom() + egui::vec2(0.0, 2.0),
            egui::Align2::LEFT_TOP,
            "0",
            font.clone(),
            text,
        );
        painter.text(
            bar.right_bottom() + egui::vec2(0.0, 2.0),
            egui::Align2::RIGHT_TOP,
            "100",
            font,
            text,
        );
    }

    /// Every point of the source as CSV (the grid, whatever the threshold and the clipping
    /// plane hide): x, y, z and the three shares, % (empty where a mode did not run).
    pub fn to_csv(&self) -> Option<String> {
        use std::fmt::Write as _;
        let source = self.source.as_ref()?;
        let cloud = &source.cloud;
        let mut s = format!(
            "# {}\n# {}, {} orientations per point, gamma = {}, cell {} m\n\
             x,y,z,reach_pct,ft_global_pct,ft_local_pct\n",
            source.label,
            source_name(cloud.source),
            cloud.orientations,
            cloud.threshold,
            cloud.cell_size
        );
        let pct = |x: Option<f64>| x.map_or_else(String::new, |p| format!("{p:.3}"));
        for p in &cloud.points {
            let _ = writeln!(
                s,
                "{:.5},{:.5},{:.5},{:.3},{},{}",
                p.position[0],
                p.position[1],
                p.position[2],
                p.reach_pct,
                pct(p.ft_global_pct),
                pct(p.ft_local_pct)
            );
        }
        Some(s)
    }
}

/// A name for the kind of source.
pub fn source_name(source: CloudSource) -> &'static str {
    match source {
        CloudSource::Samples => "Monte Carlo positions",
        CloudSource::Slice => "slice cells",
        CloudSource::Volume => "3-D grid cells",
    }
}
