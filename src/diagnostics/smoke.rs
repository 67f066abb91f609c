//! The native smoke test's exit (`tests/native_xvfb.sh`): with [`EXIT_AFTER_ENV`] set the app
//! keeps drawing, says when it drew its first and its 20th frame, and closes the window after
//! n frames — and, with [`EXIT_WHEN_FILE_ENV`], only once that file exists, so that a test
//! takes its screenshot of a drawn window on a machine of any speed and then lets it go.

use std::path::PathBuf;

/// Environment variable: exit after this many frames (native smoke tests under Xvfb).
pub const EXIT_AFTER_ENV: &str = "FTARM_EXIT_AFTER_FRAMES";

/// Environment variable, with [`EXIT_AFTER_ENV`]: the app also waits (drawing) until this
/// file exists before it exits, and says when it has drawn 20 frames, so that a test can take
/// its screenshot of a drawn window on a machine of any speed and then let it go.
pub const EXIT_WHEN_FILE_ENV: &str = "FTARM_EXIT_WHEN_FILE";

/// When to close the window; off unless [`EXIT_AFTER_ENV`] is set.
#[derive(Debug, Default)]
pub struct Smoke {
    exit_after: Option<u64>,
    exit_when_file: Option<PathBuf>,
}

impl Smoke {
    /// The smoke test the environment asks for, if any.
    pub fn from_env() -> Self {
        Self {
            exit_after: std::env::var(EXIT_AFTER_ENV)
                .ok()
                .and_then(|v| v.parse().ok()),
            exit_when_file: std::env::var_os(EXIT_WHEN_FILE_ENV).map(PathBuf::from),
        }
    }

    /// After frame `frames` (rendered by `renderer`): keeps drawing, reports frames 2 and 20,
    /// and closes the window once n frames are drawn (and the file exists, if one is named),
    /// printing `summary()` — the figures the smoke test checks — first.
    pub fn on_frame(
        &mut self,
        ctx: &egui::Context,
        frames: u64,
        renderer: &str,
        summary: impl FnOnce() -> Vec<String>,
    ) {
        let Some(n) = self.exit_after else { return };
        ctx.request_repaint();
        if frames == 2 {
            println!("ftarm-app: first frame drawn (renderer {renderer})");
        }
        if frames == 20 {
            println!("ftarm-app: 20 frames drawn");
        }
        let released = self.exit_when_file.as_ref().is_none_or(|f| f.exists());
        if frames >= n && released {
            for line in summary() {
                println!("ftarm-app: {line}");
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            self.exit_after = None;
        }
    }
}
