//! Loading and saving files — robot files (JSON or URDF), analysis result files (JSON or CSV),
//! CSV exports and PNG pictures: a native file dialog (rfd) on the desktop, a file picker and
//! a download in the browser, and files dropped onto the window or the page
//! ([`read_dropped`]). Loads arrive asynchronously on the web, so the app polls
//! [`FileIo::take_loaded`] every frame.

use ftarm::model::urdf::document::MAX_URDF_BYTES;

/// Largest file read for loading (the URDF limit; robot JSON has its own, smaller limit,
/// checked by the parser).
pub const MAX_READ_BYTES: usize = MAX_URDF_BYTES;

/// The extensions the Load dialog offers.
pub const LOAD_EXTENSIONS: [&str; 4] = ["json", "urdf", "xml", "xacro"];

/// What a [`FileIo`] opens: the dialog's filter and the largest file read.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OpenFilter {
    /// Name of the dialog's filter.
    pub name: &'static str,
    /// Extensions offered natively.
    pub extensions: &'static [&'static str],
    /// The browser picker's `accept`.
    pub accept: &'static str,
    /// Largest file read, bytes.
    pub max_bytes: usize,
    /// What the files are, for the size message ("robot files").
    pub what: &'static str,
}

/// Robot JSON or URDF files.
pub const ROBOT_FILES: OpenFilter = OpenFilter {
    name: "robot JSON or URDF",
    extensions: &LOAD_EXTENSIONS,
    accept: ".json,.urdf,.xml,.xacro,application/json",
    max_bytes: MAX_READ_BYTES,
    what: "robot files",
};

/// Result files of `ftarm volume`, `slice` and `workspace` (`--result` JSON or `--csv`).
pub const RESULT_FILES: OpenFilter = OpenFilter {
    name: "ftarm result (JSON or CSV)",
    extensions: &["json", "csv"],
    accept: ".json,.csv,application/json,text/csv",
    max_bytes: 256 << 20,
    what: "result files",
};

/// How many file pickers (dialogs) were opened, files loaded and files offered for saving
/// since the start: the status's `inputs` (tests wait on them).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// File pickers (dialogs natively) opened.
    pub pickers: u64,
    /// Files that reached the app from a picker or a drop ([`FileIo::take_loaded`]).
    pub loads: u64,
    /// Files offered for saving (downloads; save dialogs natively).
    pub downloads: u64,
}

static PICKERS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
static LOADS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
static DOWNLOADS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

fn bump(counter: &std::sync::atomic::AtomicU64) {
    counter.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
}

/// The counts so far (of the whole process: every [`FileIo`] and save).
pub fn counts() -> Counts {
    use std::sync::atomic::Ordering::Relaxed;
    Counts {
        pickers: PICKERS.load(Relaxed),
        loads: LOADS.load(Relaxed),
        downloads: DOWNLOADS.load(Relaxed),
    }
}

/// A loaded file: its name and text.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Loaded {
    /// File name (for error messages).
    pub name: String,
    /// The text, or why it could not be read.
    pub text: Result<String, String>,
}

/// Pending file operations.
#[derive(Debug)]
pub struct FileIo {
    filter: OpenFilter,
    #[cfg(target_arch = "wasm32")]
    pending: std::rc::Rc<std::cell::RefCell<Option<Loaded>>>,
    #[cfg(not(target_arch = "wasm32"))]
    pending: Option<Loaded>,
}

impl Default for FileIo {
    /// Robot files.
    fn default() -> Self {
        Self::new(ROBOT_FILES)
    }
}

impl FileIo {
    /// Opens files of `filter`.
    pub fn new(filter: OpenFilter) -> Self {
        Self {
            filter,
            pending: Default::default(),
        }
    }
}

/// The kinds of text file the app writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextKind {
    /// A robot file.
    RobotJson,
    /// A robot as URDF.
    Urdf,
    /// Analysis results.
    Csv,
    /// A picture of the 3D view.
    Png,
}

impl TextKind {
    /// File name extension.
    pub fn extension(self) -> &'static str {
        match self {
            Self::RobotJson => "json",
            Self::Urdf => "urdf",
            Self::Csv => "csv",
            Self::Png => "png",
        }
    }

    /// Name of the file dialog's filter.
    pub fn filter_name(self) -> &'static str {
        match self {
            Self::RobotJson => "robot JSON",
            Self::Urdf => "URDF",
            Self::Csv => "CSV",
            Self::Png => "PNG image",
        }
    }

    /// MIME type of a download.
    pub fn mime(self) -> &'static str {
        match self {
            Self::RobotJson => "application/json",
            Self::Urdf => "application/xml",
            Self::Csv => "text/csv",
            Self::Png => "image/png",
        }
    }
}

/// A JSON file name for a robot called `name`.
pub fn file_name(name: &str) -> String {
    file_name_as(name, TextKind::RobotJson)
}

/// A file name of `kind` for a robot called `name`.
pub fn file_name_as(name: &str, kind: TextKind) -> String {
    let slug: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    let mut squeezed = String::with_capacity(slug.len());
    for c in slug.chars() {
        if !(c == '_' && squeezed.ends_with('_')) {
            squeezed.push(c);
        }
    }
    let slug = squeezed.trim_matches('_');
    let ext = kind.extension();
    if slug.is_empty() {
        format!("robot.{ext}")
    } else {
        format!("{slug}.{ext}")
    }
}

/// Text of a robot file's bytes: UTF-8 (a byte-order mark dropped), at most
/// [`MAX_READ_BYTES`].
pub fn text_of(bytes: Vec<u8>) -> Result<String, String> {
    text_within(bytes, &ROBOT_FILES)
}

/// Text of the bytes of a file of `filter`: UTF-8 (a byte-order mark dropped), at most its
/// `max_bytes`.
pub fn text_within(bytes: Vec<u8>, filter: &OpenFilter) -> Result<String, String> {
    if bytes.len() > filter.max_bytes {
        return Err(too_big(bytes.len() as u64, filter));
    }
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "not a text file (invalid UTF-8 at byte {})",
            e.utf8_error().valid_up_to()
        )
    })?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(t) => t.to_owned(),
        None => text,
    })
}

/// "file is N bytes; robot files are limited to M MiB".
fn too_big(n: u64, filter: &OpenFilter) -> String {
    format!(
        "file is {n} bytes; {} are limited to {} MiB",
        filter.what,
        filter.max_bytes >> 20
    )
}

/// The name shown for a dropped file: its file name (the path's last part).
fn dropped_name(file: &egui::DroppedFileHandle) -> String {
    let path = file.path();
    path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Reads a file dropped onto the window (natively, from its path).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_dropped(file: &egui::DroppedFileHandle) -> Loaded {
    let size = std::fs::metadata(file.path()).map(|m| m.len());
    let text = match size {
        Ok(n) if n > MAX_READ_BYTES as u64 => Err(format!(
            "file is {n} bytes; robot files are limited to {} MiB",
            MAX_READ_BYTES >> 20
        )),
        _ => file.bytes().and_then(text_of),
    };
    Loaded {
        name: dropped_name(file),
        text,
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl FileIo {
    /// Asks for a file to open.
    pub fn open(&mut self, _ctx: &egui::Context) {
        let f = self.filter;
        bump(&PICKERS);
        let Some(path) = rfd::FileDialog::new()
            .add_filter(f.name, f.extensions)
            .pick_file()
        else {
            return;
        };
        let name = path.display().to_string();
        // Bounded, and a FIFO or device refused before it is opened.
        let text =
            ftarm::file::read_limited_bytes(&name, f.what.trim_end_matches(" files"), f.max_bytes)
                .map_err(|e| e.to_string())
                .and_then(|b| text_within(b, &f));
        self.pending = Some(Loaded { name, text });
    }

    /// Queues a file read elsewhere (a drop, a test): the next [`Self::take_loaded`] returns it.
    pub fn push(&mut self, loaded: Loaded) {
        self.pending = Some(loaded);
    }

    /// Reads a dropped file and queues it.
    pub fn push_dropped(&mut self, _ctx: &egui::Context, file: &egui::DroppedFileHandle) {
        self.pending = Some(read_dropped(file));
    }

    /// The file opened since the last call, if any.
    pub fn take_loaded(&mut self) -> Option<Loaded> {
        let loaded = self.pending.take();
        if loaded.is_some() {
            bump(&LOADS);
        }
        loaded
    }

    /// Hands `loaded` to the next frame as if the file dialog had opened it (tests).
    #[doc(hidden)]
    pub fn deliver(&mut self, loaded: Loaded) {
        self.pending = Some(loaded);
    }

    /// Asks where to save `text` (a robot file of `kind`) and writes it; returns a status
    /// message.
    pub fn save(
        &mut self,
        kind: TextKind,
        suggested: &str,
        text: &str,
    ) -> Option<Result<String, String>> {
        save_text(kind, suggested, text)
    }
}

/// Asks where to save `text` (a file of `kind`) and writes it; `None` if the user cancelled,
/// else a status message.
pub fn save_text(kind: TextKind, suggested: &str, text: &str) -> Option<Result<String, String>> {
    save_bytes(kind, suggested, text.as_bytes())
}

/// Asks where to save `bytes` (a file of `kind`) and writes them; `None` if the user
/// cancelled, else a status message.
#[cfg(not(target_arch = "wasm32"))]
pub fn save_bytes(kind: TextKind, suggested: &str, bytes: &[u8]) -> Option<Result<String, String>> {
    bump(&DOWNLOADS);
    let path = rfd::FileDialog::new()
        .add_filter(kind.filter_name(), &[kind.extension()])
        .set_file_name(suggested)
        .save_file()?;
    let shown = path.display().to_string();
    Some(
        ftarm::file::write_atomic(kind.filter_name(), &shown, bytes)
            .map(|()| format!("saved {shown}"))
            .map_err(|e| e.to_string()),
    )
}

#[cfg(target_arch = "wasm32")]
impl FileIo {
    /// Opens the browser's file picker.
    pub fn open(&mut self, ctx: &egui::Context) {
        use wasm_bindgen::JsCast as _;
        use wasm_bindgen::closure::Closure;
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            return;
        };
        let Ok(input) = document
            .create_element("input")
            .map(|e| e.unchecked_into::<web_sys::HtmlInputElement>())
        else {
            return;
        };
        let f = self.filter;
        input.set_type("file");
        input.set_accept(f.accept);
        // Some browsers only open the picker for an input that is in the document.
        let _ = input.set_attribute("style", "display:none");
        if let Some(body) = document.body() {
            let _ = body.append_child(&input);
        }
        let pending = self.pending.clone();
        let ctx = ctx.clone();
        let input2 = input.clone();
        let on_change = Closure::once_into_js(move |_event: web_sys::Event| {
            let file = input2.files().and_then(|f| f.get(0));
            input2.remove();
            let Some(file) = file else {
                return;
            };
            let name = file.name();
            if file.size() > f.max_bytes as f64 {
                *pending.borrow_mut() = Some(Loaded {
                    name,
                    text: Err(format!("file is larger than {} MiB", f.max_bytes >> 20)),
                });
                ctx.request_repaint();
                return;
            }
            let promise = file.text();
            wasm_bindgen_futures::spawn_local(async move {
                let text = wasm_bindgen_futures::JsFuture::from(promise)
                    .await
                    .map_err(|e| format!("{e:?}"))
                    .and_then(|v| v.as_string().ok_or_else(|| "not text".to_owned()));
                *pending.borrow_mut() = Some(Loaded { name, text });
                ctx.request_repaint();
            });
        });
        input.set_onchange(Some(on_change.unchecked_ref()));
        bump(&PICKERS);
        input.click();
    }

    /// The file opened since the last call, if any.
    pub fn take_loaded(&mut self) -> Option<Loaded> {
        let loaded = self.pending.borrow_mut().take();
        if loaded.is_some() {
            bump(&LOADS);
        }
        loaded
    }

    /// Queues a file read elsewhere (a test): the next [`Self::take_loaded`] returns it.
    pub fn push(&mut self, loaded: Loaded) {
        *self.pending.borrow_mut() = Some(loaded);
    }

    /// Reads a file dropped onto the page (its bytes arrive asynchronously) and queues it.
    pub fn push_dropped(&mut self, ctx: &egui::Context, file: &egui::DroppedFileHandle) {
        let pending = self.pending.clone();
        let ctx = ctx.clone();
        let file = file.clone();
        let f = self.filter;
        wasm_bindgen_futures::spawn_local(async move {
            let name = dropped_name(&file);
            let text = file.bytes_async().await.and_then(|b| text_within(b, &f));
            *pending.borrow_mut() = Some(Loaded { name, text });
            ctx.request_repaint();
        });
    }

    /// Offers `text` (a robot file of `kind`) as a download called `suggested`; returns a
    /// status message.
    pub fn save(
        &mut self,
        kind: TextKind,
        suggested: &str,
        text: &str,
    ) -> Option<Result<String, String>> {
        save_text(kind, suggested, text)
    }
}

/// Offers `bytes` (a file of `kind`) as a download called `suggested`; returns a status
/// message.
#[cfg(target_arch = "wasm32")]
pub fn save_bytes(kind: TextKind, suggested: &str, bytes: &[u8]) -> Option<Result<String, String>> {
    Some(download(kind, suggested, bytes).map(|()| format!("downloaded {suggested}")))
}

#[cfg(target_arch = "wasm32")]
fn download(kind: TextKind, name: &str, bytes: &[u8]) -> Result<(), String> {
    use wasm_bindgen::JsCast as _;
    let err = |e: wasm_bindgen::JsValue| format!("download failed: {e:?}");
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let parts = js_sys::Array::of1(&js_sys::Uint8Array::from(bytes));
    let props = web_sys::BlobPropertyBag::new();
    props.set_type(kind.mime());
    let blob =
        web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &props).map_err(err)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(err)?;
    let a = document
        .create_element("a")
        .map_err(err)?
        .unchecked_into::<web_sys::HtmlAnchorElement>();
    a.set_href(&url);
    a.set_download(name);
    a.click();
    bump(&DOWNLOADS);
    web_sys::Url::revoke_object_url(&url).map_err(err)?;
    Ok(())
}
