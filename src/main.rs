//! `ftarm-app`: the visualiser. Natively it opens a window (`cargo run --release`); in the
//! browser (wasm32) it starts on the page's `#ftarm_canvas` (see `web/build.sh`).
//! An optional first argument is a permalink hash (`#robot=pa10&theta=…`).

#![cfg_attr(not(debug_assertions), windows_subsystem = "windows")]

#[cfg(not(target_arch = "wasm32"))]
fn main() -> eframe::Result {
    if let Some(message) = ftarm::cpu::unsupported() {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("ftarm — fault-tolerant arm visualiser")
            .with_inner_size([1500.0, 920.0])
            .with_min_inner_size([900.0, 600.0]),
        depth_buffer: ftarm_app::DEPTH_BITS,
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "ftarm",
        options,
        Box::new(|cc| Ok(Box::new(ftarm_app::FtApp::new(cc)))),
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use eframe::wasm_bindgen::JsCast as _;

    eframe::WebLogger::init(log::LevelFilter::Warn).ok();
    // Show any panic on the page (eframe's own hook, installed by WebRunner::new, chains to
    // this one and also logs it to the console).
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        show_error(&format!("The app crashed: {info}"));
        previous(info);
    }));
    let web_options = eframe::WebOptions {
        depth_buffer: ftarm_app::DEPTH_BITS,
        ..Default::default()
    };
    wasm_bindgen_futures::spawn_local(async move {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Some(canvas) = document
            .get_element_by_id("ftarm_canvas")
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_error("The page has no canvas #ftarm_canvas.");
            return;
        };
        let start = eframe::WebRunner::new()
            .start(
                canvas,
                web_options,
                Box::new(|cc| Ok(Box::new(ftarm_app::FtApp::new(cc)))),
            )
            .await;
        match start {
            Ok(()) => {
                if let Some(el) = document.get_element_by_id("loading") {
                    el.remove();
                }
            }
            Err(e) => show_error(&format!(
                "The app could not start: {e:?}. It needs WebGPU or WebGL2; check that \
                 hardware acceleration is enabled in your browser."
            )),
        }
    });
}

/// Replaces the loading screen with an error message.
#[cfg(target_arch = "wasm32")]
fn show_error(message: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(el) = document.get_element_by_id("loading") {
        el.remove();
    }
    if let Some(el) = document.get_element_by_id("error") {
        el.set_text_content(Some(message));
        let _ = el.set_attribute("style", "display:block");
    }
    if let Some(body) = document.body() {
        let _ = body.set_attribute("data-ftarm-error", "1");
    }
}
