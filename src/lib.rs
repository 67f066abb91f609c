//! The eframe visualiser (native and web): a 3D view of the arm, joint sliders with locks,
//! the fσm failure chart (eqs. 2–4), readouts of K, F, I (eqs. 3, 7), σ₁…σ₆ and σ_ave (eq. 6),
//! the self-motion of eq. 8 and a robot panel with presets, files and a DH table editor.
//!
//! [`FtApp::show`] draws everything into a [`egui::Ui`]; it needs no GPU, so the
//! `egui_kittest` tests drive it headless while [`eframe::App::ui`] adds the wgpu 3D view.
//!
//! The rooms, bottom up (no folder imports one above it; `tests/app_layers.rs` checks it):
//! [`style`] (colours, names as the font draws them), [`state`] (the model, the self-motion,
//! the saved state, permalinks, files), [`view3d`] (camera, meshes, renderer, shaders),
//! [`runs`] (studies on a thread or time-sliced), [`diagnostics`] (status JSON, benchmarks,
//! smoke test), [`panels`] (every panel and window) and [`app`] (the frame: logic → ui →
//! status).

pub mod app;
pub mod diagnostics;
pub mod panels;
pub mod runs;
pub mod state;
pub mod style;
pub mod view3d;

pub use app::{DEFAULT_START_DEG, FtApp, default_robot};
pub use diagnostics::smoke::{EXIT_AFTER_ENV, EXIT_WHEN_FILE_ENV};

/// The README's Rust example, compiled and run by `cargo test --doc`.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeExample;

/// Window / canvas options shared by native and web: a depth buffer for the 3D view.
pub const DEPTH_BITS: u8 = view3d::arm_renderer::DEPTH_BITS;
