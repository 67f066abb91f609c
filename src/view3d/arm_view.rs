//! The 3D view: an egui-wgpu paint callback drawing the [`Scene`] of the arm with a depth
//! buffer and simple lighting, the velocity ellipsoids of J and ᶠJ at the tool point
//! ([`crate::view3d::ellipsoids`]), the workspace volume ([`crate::view3d::volume_view`]) with its design
//! point and colour bar, orbit / pan / zoom by mouse, wheel and touch, and a reset.
//! Without a wgpu render state (headless tests) it falls back to a flat projection drawn
//! with egui's painter, so the app still works and can be tested without a GPU.

use std::sync::Arc;

use egui::{Color32, Pos2, Rect, Sense, Stroke, Ui, Vec2};
use egui_wgpu::wgpu;
use glam::{Mat4, Vec3, Vec4};

use crate::state::ViewSettings;
use crate::state::model::ArmModel;
use crate::style::palette;
use crate::view3d::arm_mesh::{self, Instance, Scene};
use crate::view3d::arm_renderer::{ArmRenderer, Geometry, Globals};
use crate::view3d::camera::OrbitCamera;
use crate::view3d::ellipsoids::{self, EllipsoidOptions, EllipsoidShape};
use crate::view3d::volume_view::{CellBatch, VolumeView};

/// The paint callback: this frame's uniforms and geometry.
struct ArmCallback {
    globals: Globals,
    instances: Vec<Instance>,
    ghosts: Vec<Instance>,
    shells: Vec<Instance>,
    cells: Option<Arc<CellBatch>>,
    lines: Vec<arm_mesh::LineVertex>,
}

impl egui_wgpu::CallbackTrait for ArmCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        _encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(r) = resources.get_mut::<ArmRenderer>() {
            let geometry = Geometry {
                cylinders: &self.instances,
                ghosts: &self.ghosts,
                shells: &self.shells,
                cells: self.cells.as_deref(),
            };
            r.prepare(device, queue, &self.globals, &geometry, &self.lines);
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(r) = resources.get::<ArmRenderer>() {
            r.paint(pass);
        }
    }
}

/// Installs the renderer into egui-wgpu's callback resources (call once at start-up).
pub fn install(render_state: &egui_wgpu::RenderState) {
    let renderer = ArmRenderer::new(&render_state.device, render_state.target_format);
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(renderer);
}

/// The view's transient state (its camera and frame triads are the caller's
/// [`ViewSettings`], part of the saved state).
#[derive(Debug, Clone, Default)]
pub struct ArmView {
    /// Frame the arm on the next draw (after a load, a preset switch or a reset).
    fit_pending: bool,
    /// How much of the view the arm filled last frame (see [`OrbitCamera::extent`]).
    extent: f32,
    /// The velocity ellipsoids shown at the tool point.
    pub ellipsoids: EllipsoidOptions,
    /// The ellipsoids drawn last frame.
    shown: Vec<EllipsoidShape>,
    /// Ghost arms to draw (set each frame by the Manifold window).
    pub ghosts: Vec<Ghost>,
    /// The cylinders of the last ghosts, for the robot they were built for.
    ghost_cache: Option<GhostCache>,
    /// The volume's boxes drawn last frame.
    cells_drawn: usize,
}

/// A translucent pose of the arm (a point of the traced self-motion manifold).
#[derive(Debug, Clone, PartialEq)]
pub struct Ghost {
    /// Its configuration, rad.
    pub theta: Vec<f64>,
    /// The manifold's best K: highlighted.
    pub best: bool,
}

/// Opacity of a ghost arm, and of the best one.
const GHOST_ALPHA: [f32; 2] = [0.16, 0.4];

#[derive(Debug, Clone)]
struct GhostCache {
    robot: ftarm::model::robot::Robot,
    ghosts: Vec<Ghost>,
    cylinders: Vec<(arm_mesh::Cylinder, bool)>,
}

/// The points the camera frames: both ends of every cylinder of the arm (links, joints, base,
/// triads), the grid left out.
pub fn arm_points(scene: &Scene) -> Vec<Vec3> {
    scene
        .cylinders
        .iter()
        .flat_map(|c| [c.from, c.to])
        .collect()
}

impl ArmView {
    /// A view that frames the arm on its first draw.
    pub fn framing() -> Self {
        Self {
            fit_pending: true,
            ..Self::default()
        }
    }

    /// Frames the whole arm on the next draw.
    pub fn request_fit(&mut self) {
        self.fit_pending = true;
    }

    /// Keeps the camera as it is (a restored camera) instead of framing the arm.
    pub fn cancel_fit(&mut self) {
        self.fit_pending = false;
    }

    /// Whether the arm will be framed on the next draw.
    pub fn fit_pending(&self) -> bool {
        self.fit_pending
    }

    /// The largest |x| or |y| of the arm's points in the view last frame, in normalised
    /// device coordinates (1 = the edge of the view; [`crate::view3d::camera::FILL`] right after a fit).
    pub fn extent(&self) -> f32 {
        self.extent
    }

    /// The cylinders of the ghost arms (with whether each belongs to the best pose), built
    /// once per robot and set of ghosts.
    fn ghost_cylinders(&mut self, model: &ArmModel) -> &[(arm_mesh::Cylinder, bool)] {
        let fresh = self
            .ghost_cache
            .as_ref()
            .is_some_and(|c| c.ghosts == self.ghosts && c.robot == *model.robot());
        if !fresh {
            let robot = model.robot();
            let cylinders = self
                .ghosts
                .iter()
                .filter_map(|g| {
                    let m = ArmModel::with_theta(robot.clone(), &g.theta).ok()?;
                    let color = if g.best {
                        palette::GHOST_BEST
                    } else {
                        palette::GHOST
                    };
                    Some(
                        arm_mesh::ghost(&m, color)
                            .into_iter()
                            .map(move |c| (c, g.best)),
                    )
                })
                .flatten()
                .collect();
            self.ghost_cache = Some(GhostCache {
                robot: robot.clone(),
                ghosts: self.ghosts.clone(),
                cylinders,
            });
        }
        self.ghost_cache.as_ref().map_or(&[], |c| &c.cylinders)
    }

    /// The ghost arms drawn last frame.
    pub fn ghosts_drawn(&self) -> usize {
        self.ghost_cache
            .as_ref()
            .filter(|c| c.ghosts == self.ghosts)
            .map_or(0, |c| c.ghosts.len())
    }

    /// The ellipsoids drawn last frame (the failure's first, then the whole arm's).
    pub fn shown_ellipsoids(&self) -> &[EllipsoidShape] {
        &self.shown
    }

    /// The volume's boxes drawn last frame.
    pub fn cells_drawn(&self) -> usize {
        self.cells_drawn
    }

    /// Draws the view into the rest of `ui` through the camera of `saved`, with `volume`'s
    /// boxes; `gpu` says whether a wgpu renderer is installed.
    pub fn show(
        &mut self,
        ui: &mut Ui,
        model: &ArmModel,
        saved: &mut ViewSettings,
        gpu: bool,
        volume: &mut VolumeView,
    ) {
        let rect = ui.available_rect_before_wrap();
        let resp = ui.allocate_rect(rect, Sense::click_and_drag());
        self.interact(ui, &resp, rect, &mut saved.camera);
        let mut scene = arm_mesh::build(model, saved.show_frames);
        if volume.show
            && let Some(p) = volume.source().and_then(|s| s.design_point)
        {
            scene.cylinders.extend(arm_mesh::marker(
                p.map(|x| x as f32).into(),
                0.03 * scene.reach,
            ));
        }
        let m = model.report();
        let best = palette::best_failure(m);
        self.shown = ellipsoids::shapes(model, &self.ellipsoids, |f| {
            palette::gradient(palette::rank(m.sigma_fail[f], m.k, best))
        });
        let aspect = rect.width() / rect.height().max(1.0);
        let mut points = arm_points(&scene);
        if volume.take_fit() {
            self.fit_pending = true;
        }
        if self.fit_pending
            && let Some(corners) = volume.bounds()
        {
            // A volume is framed whole, the arm inside it.
            points.extend(corners);
        }
        if self.fit_pending {
            saved.camera = OrbitCamera::framing(&points, scene.reach, aspect);
            self.fit_pending = false;
        }
        self.extent = saved.camera.extent(&points, scene.reach, aspect);
        let view_proj = saved.camera.view_proj(scene.reach, aspect);
        let painter = ui.painter_at(rect);
        painter.rect_filled(rect, 0.0, Color32::from_rgb(28, 30, 36));
        let eye = saved.camera.eye(scene.reach);
        let cells = volume.batch(eye);
        self.cells_drawn = cells.as_ref().map_or(0, |b| b.cells.len());
        if gpu {
            let callback = ArmCallback {
                globals: Globals {
                    view_proj: view_proj.to_cols_array_2d(),
                    eye: [eye.x, eye.y, eye.z, 1.0],
                    params: [0.0, 0.22, 0.0, 0.0],
                },
                instances: scene
                    .cylinders
                    .iter()
                    .filter_map(|c| c.instance())
                    .collect(),
                ghosts: self
                    .ghost_cylinders(model)
                    .iter()
                    .filter_map(|(c, best)| c.translucent(GHOST_ALPHA[usize::from(*best)]))
                    .collect(),
                shells: self
                    .shown
                    .iter()
                    .filter_map(|e| e.instance(0.004 * scene.reach))
                    .collect(),
                cells,
                lines: scene.lines.clone(),
            };
            painter.add(egui_wgpu::Callback::new_paint_callback(rect, callback));
        } else {
            let ghosts = Scene {
                cylinders: self.ghost_cylinders(model).iter().map(|g| g.0).collect(),
                lines: Vec::new(),
                reach: scene.reach,
            };
            paint_flat(&painter, rect, view_proj, &ghosts);
            if let Some(b) = &cells {
                paint_flat_cells(&painter, rect, view_proj, b);
            }
            paint_flat(&painter, rect, view_proj, &scene);
            for e in self.shown.iter().rev() {
                paint_flat_ellipsoid(&painter, rect, view_proj, e);
            }
        }
        volume.paint_colour_bar(&painter, rect);
        self.overlay(ui, rect, model, &mut saved.show_frames);
    }

    fn interact(&mut self, ui: &Ui, resp: &egui::Response, rect: Rect, camera: &mut OrbitCamera) {
        let (multi, scroll, zoom, shift) = ui.input(|i| {
            (
                i.multi_touch(),
                i.smooth_scroll_delta,
                i.zoom_delta(),
                i.modifiers.shift,
            )
        });
        if let Some(touch) = multi.filter(|_| resp.hovered() || resp.dragged()) {
            // Two fingers: pan by their mean motion and pinch to zoom.
            let d = touch.translation_delta;
            camera.pan(glam::Vec2::new(d.x, d.y), rect.height());
            camera.zoom(touch.zoom_delta);
            return;
        }
        if resp.dragged() {
            let d = resp.drag_delta();
            let d = glam::Vec2::new(d.x, d.y);
            let pan = resp.dragged_by(egui::PointerButton::Secondary)
                || resp.dragged_by(egui::PointerButton::Middle)
                || shift;
            if pan {
                camera.pan(d, rect.height());
            } else {
                camera.orbit(d);
            }
        }
        if resp.hovered() {
            if scroll.y != 0.0 {
                camera.zoom((scroll.y * 0.004).exp());
            }
            if zoom != 1.0 {
                camera.zoom(zoom);
            }
        }
        if resp.double_clicked() {
            self.request_fit();
        }
    }

    fn overlay(&mut self, ui: &mut Ui, rect: Rect, model: &ArmModel, show_frames: &mut bool) {
        let area = Rect::from_min_size(
            rect.min + Vec2::splat(8.0),
            Vec2::new(rect.width() - 16.0, 24.0),
        );
        let mut child = ui.new_child(
            egui::UiBuilder::new()
                .max_rect(area)
                .layout(egui::Layout::left_to_right(egui::Align::Center)),
        );
        // The view is always dark: keep the overlay readable in the light theme too.
        child.style_mut().visuals = egui::Visuals::dark();
        if child
            .button("Reset view")
            .on_hover_text("frame the whole arm (or double-click the view)")
            .clicked()
        {
            self.request_fit();
        }
        child.checkbox(show_frames, "frame triads");
        child
            .checkbox(&mut self.ellipsoids.show, "ellipsoids")
            .on_hover_text(
                "the velocity ellipsoids of J and of ᶠJ for the worst failure F (hover or click \
                 a bar of the fσm chart for another): what 1 rad/s of joint speed reaches in \
                 0.25 s, and what is left once F locks",
            );
        if self.ellipsoids.show {
            child
                .checkbox(&mut self.ellipsoids.rotational, "rotational")
                .on_hover_text(
                    "the angular-velocity ellipsoids (1 rad drawn as the length scale L)",
                );
        }
        child.label(
            egui::RichText::new(format!(
                "{} · drag: orbit · right/shift-drag: pan · wheel/pinch: zoom",
                crate::style::shown_text::shown(ui, model.robot().name())
            ))
            .small()
            .color(Color32::from_gray(170)),
        );
    }
}

/// Projects `p` to the screen; `None` behind the camera.
fn project(vp: Mat4, rect: Rect, p: Vec3) -> Option<(Pos2, f32)> {
    let c: Vec4 = vp * p.extend(1.0);
    if c.w <= 1e-6 {
        return None;
    }
    let ndc = c.truncate() / c.w;
    let x = rect.left() + (ndc.x * 0.5 + 0.5) * rect.width();
    let y = rect.top() + (0.5 - ndc.y * 0.5) * rect.height();
    Some((Pos2::new(x, y), ndc.z))
}

/// Flat fallback: grid lines and cylinders as thick strokes, far ones first.
fn paint_flat(painter: &egui::Painter, rect: Rect, vp: Mat4, scene: &Scene) {
    for pair in scene.lines.chunks_exact(2) {
        if let (Some((a, _)), Some((b, _))) = (
            project(vp, rect, Vec3::from(pair[0].pos)),
            project(vp, rect, Vec3::from(pair[1].pos)),
        ) {
            painter.line_segment([a, b], Stroke::new(1.0, Color32::from_gray(70)));
        }
    }
    let mut items: Vec<(f32, Pos2, Pos2, f32, Color32)> = Vec::new();
    let px_per_m = {
        // Approximate scale at the scene centre for stroke widths.
        let o = project(vp, rect, Vec3::ZERO);
        let x = project(vp, rect, Vec3::new(0.0, 0.0, scene.reach * 0.1));
        match (o, x) {
            (Some((a, _)), Some((b, _))) => (a.distance(b) / (scene.reach * 0.1)).max(1.0),
            _ => 100.0,
        }
    };
    for c in &scene.cylinders {
        if let (Some((a, za)), Some((b, zb))) = (project(vp, rect, c.from), project(vp, rect, c.to))
        {
            let w = (2.0 * c.radius * px_per_m).clamp(1.0, 40.0);
            let color = palette::rgb32(c.color);
            items.push((za.max(zb), a, b, w, color));
        }
    }
    items.sort_by(|x, y| y.0.total_cmp(&x.0));
    for (_, a, b, w, color) in items {
        painter.line_segment([a, b], Stroke::new(w, color));
    }
}

/// Most boxes the flat fallback draws (as dots; the GPU draws them all).
const FLAT_CELLS: usize = 20_000;

/// Flat fallback of the volume: a dot per box (far to near, at most [`FLAT_CELLS`]).
fn paint_flat_cells(painter: &egui::Painter, rect: Rect, vp: Mat4, batch: &CellBatch) {
    let step = batch.cells.len().div_ceil(FLAT_CELLS).max(1);
    for c in batch.cells.iter().step_by(step) {
        let [x, y, z, _] = c.centre_size;
        if let Some((p, _)) = project(vp, rect, Vec3::new(x, y, z)) {
            let [r, g, b, a] = c.color;
            painter.circle_filled(p, 2.0, palette::rgb32([r, g, b]).gamma_multiply(a));
        }
    }
}

/// Flat fallback of an ellipsoid: its three principal ellipses, projected.
fn paint_flat_ellipsoid(painter: &egui::Painter, rect: Rect, vp: Mat4, e: &EllipsoidShape) {
    let [r, g, b, _] = e.color;
    let color = palette::rgb32([r, g, b]).gamma_multiply(0.8);
    for (i, k) in [(0, 1), (1, 2), (2, 0)] {
        let points: Vec<Pos2> = (0..=48)
            .filter_map(|s| {
                let t = s as f32 / 48.0 * std::f32::consts::TAU;
                let p = e.centre
                    + e.directions.col(i) * (e.semi_axes[i] * t.cos())
                    + e.directions.col(k) * (e.semi_axes[k] * t.sin());
                project(vp, rect, p).map(|(q, _)| q)
            })
            .collect();
        painter.add(egui::Shape::line(points, Stroke::new(1.5, color)));
    }
}
