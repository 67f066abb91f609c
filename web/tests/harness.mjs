// Shared pieces of the headless-Chromium tests (browser.test.mjs, soak.mjs, kernelbench.mjs):
// the browser flags per rendering mode, a free local port, polling, the app's status JSON and
// the inputs that wait on the app, not on the clock.
//
// Waiting on the app. Every step reads the app's own status (docs/app.md, "Status element for tests"): its
// `frames` counter and its `inputs` counters (pointer position, presses, releases, clicks,
// keys, drops, pickers, loads, downloads) say whether an input arrived and the step's
// predicate says whether the app acted on it. A wait gives up only when both its deadline in
// seconds and its deadline in the app's frames have passed (a busy machine draws fewer frames
// a second, so the deadline stretches with it), or at a hard cap in seconds (an app that stops
// drawing must still fail). A click is retried only when the status shows that it was not
// received as a click; one that was received and not acted on fails the step.
// FTARM_WAIT_SCALE=2 doubles every deadline (a very slow machine).
import { createServer } from "node:net";

export const COMMON_FLAGS = [
  "--headless", "--no-sandbox", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
  "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
];

export const MODE_FLAGS = {
  // No WebGL and no WebGPU adapter: the page must say so clearly instead of crashing.
  nographics: ["--disable-3d-apis", "--disable-features=WebGPU"],
  webgl: [],
  webgpu: ["--enable-unsafe-webgpu", "--enable-features=Vulkan", "--use-vulkan=swiftshader",
           "--use-webgpu-adapter=swiftshader"],
};

export function freePort() {
  return new Promise((resolve, reject) => {
    const s = createServer();
    s.listen(0, "127.0.0.1", () => { const p = s.address().port; s.close(() => resolve(p)); });
    s.on("error", reject);
  });
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// Multiplies every deadline below (FTARM_WAIT_SCALE, default 1).
export const WAIT_SCALE = Number(process.env.FTARM_WAIT_SCALE || 1);
/// Default deadline of a wait on the app: this many seconds and this many of its frames.
export const WAIT_S = 30;
export const WAIT_FRAMES = 60;

// Polls `fn` (not the app) until it returns a truthy value: for things outside the app (the
// http server, a page's error message before the app runs).
export async function waitFor(fn, what, timeoutMs = 60000) {
  const t0 = Date.now();
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() - t0 > timeoutMs * WAIT_SCALE) throw new Error(`timed out after ${((Date.now() - t0) / 1000).toFixed(1)} s waiting for ${what}`);
    await sleep(100);
  }
}

// The app's hidden `#ftarm-status` JSON (docs/app.md, "Status element for tests"), or null before the first frame.
export async function status(page) {
  const text = await page.evaluate(() => document.getElementById("ftarm-status")?.textContent || "");
  return text ? JSON.parse(text) : null;
}

const centre = ([x, y, w, h]) => [x + w / 2, y + h / 2];
const near = (p, q, tol = 1.5) => p && q && Math.abs(p[0] - q[0]) <= tol && Math.abs(p[1] - q[1]) <= tol;
const sameRect = (a, b) => a && b && a.every((v, i) => Math.abs(v - b[i]) < 0.01);

// A short description of a status for error messages: frames, inputs and the named keys.
export function describe(s, keys = []) {
  if (!s) return "no status yet";
  const out = { frames: s.frames, inputs: s.inputs };
  for (const k of keys) out[k] = s[k];
  return `last status ${JSON.stringify(out)}`;
}

// Polls the app's status until `pred(status)` holds and returns that status. Gives up when
// both `seconds` and `frames` (app frames since the wait began) have passed, or after `cap`
// seconds; the error names `what`, the time and frames waited and the status `keys`.
// `nudge` (an async function, or a point [x, y] to move the pointer to, jittered by a pixel)
// runs before every poll so that the app, which draws only on input or when busy, draws frames.
export async function until(page, pred, what, opts = {}) {
  const seconds = (opts.seconds ?? WAIT_S) * WAIT_SCALE;
  const frames = opts.frames ?? WAIT_FRAMES;
  const cap = (opts.cap ?? Math.max(10 * (opts.seconds ?? WAIT_S), 300)) * WAIT_SCALE;
  const nudge = typeof opts.nudge === "function" ? opts.nudge
    : opts.nudge ? jitter(page, opts.nudge) : null;
  const t0 = Date.now();
  let f0 = null, last = null;
  for (;;) {
    if (nudge) await nudge();
    const s = await status(page);
    if (s) {
      last = s;
      if (f0 === null) f0 = s.frames;
      if (pred(s)) return s;
    }
    const el = (Date.now() - t0) / 1000;
    const df = last ? last.frames - f0 : 0;
    if ((el >= seconds && df >= frames) || el >= cap) {
      throw new Error(`timed out waiting for ${what}: ${el.toFixed(1)} s and ${df} app frames ` +
        `(deadline ${seconds} s and ${frames} frames, cap ${cap} s); ${describe(last, opts.keys)}`);
    }
    await sleep(opts.poll_ms ?? 50);
  }
}

// A nudge: moves the pointer to `p`, a pixel lower every other call (egui draws on a move).
export function jitter(page, p) {
  let k = 0;
  return async () => { k ^= 1; await page.mouse.move(p[0], p[1] + k); };
}

// Waits until the app has drawn `n` more frames than `s` (nudging at `at`).
export async function frames(page, n, at, what = `${n} more frames`) {
  const s0 = await status(page);
  const base = s0 ? s0.frames : 0;
  return until(page, (s) => s.frames >= base + n, what, { nudge: at });
}

// Moves the pointer onto the control that `rectOf(status)` gives and waits until the app has
// seen the pointer there and the control stayed put for a frame (egui hit-tests a click
// against the previous frame's layout, and a new window's first frame is an invisible sizing
// pass). `at(rect)` picks the point (the centre by default). Returns {s, point}.
async function hover(page, rectOf, what, opts = {}) {
  const pick = opts.at || centre;
  let seen = null, point = null, k = 0;
  const nudge = async () => {
    if (point) {
      // A pixel down every other poll: a move to where the pointer is may draw no frame.
      k ^= 1;
      await page.mouse.move(point[0], point[1] + k);
    } else if (opts.nudge) {
      await page.mouse.move(opts.nudge[0], opts.nudge[1] + Math.random());
    }
  };
  const s = await until(page, (s) => {
    const r = rectOf(s);
    if (!r) { seen = null; point = null; return false; }
    if (!seen || !sameRect(r, seen.rect)) { seen = { rect: r, frames: s.frames }; point = pick(r); return false; }
    return s.frames > seen.frames && near(s.inputs.pointer, point);
  }, `${what}: the pointer on its control (the app seeing it there, the control still for a frame)`,
  { nudge, keys: opts.keys });
  return { s, point };
}

// Clicks the control that `rectOf(status)` gives until the app reports the click received
// (inputs.clicks, at the point clicked), then waits until `acted(status)`. A click is retried
// only when it was not received as a click (no release in the status, or a release egui did
// not take as a click: a press held too long by a slow frame); a received click that the app
// does not act on fails. Returns the status in which `acted` held.
// opts: at(rect) → point; nudge [x, y] (where to move while waiting); tries; seconds/frames
// (the deadline of `acted`); keys (status keys for the error message); before(s0) → called
// after the hover with its status, before the press (to note counters).
export async function click(page, rectOf, acted, what, opts = {}) {
  const tries = opts.tries ?? 4;
  const notes = [];
  for (let attempt = 1; attempt <= tries; attempt++) {
    const { s: s0, point } = await hover(page, rectOf, what, opts);
    if (opts.before) opts.before(s0);
    await page.mouse.down();
    await page.mouse.up();
    const i0 = s0.inputs;
    const got = await until(page, (s) => s.inputs.releases > i0.releases, `${what}: the release received`,
      { nudge: point, seconds: 20, frames: 40, cap: 120, keys: opts.keys }).catch((e) => { notes.push(e.message); return null; });
    if (!got) continue;
    if (!(got.inputs.clicks > i0.clicks) || !near(got.inputs.last_click, point)) {
      notes.push(`attempt ${attempt}: the release arrived but not as a click at ${point} (inputs ${JSON.stringify(got.inputs)})`);
      continue;
    }
    return until(page, acted, `${what} (the click at ${point.map((v) => v.toFixed(1))} was received in frame ${got.frames}, ` +
      `inputs.clicks ${i0.clicks} → ${got.inputs.clicks})`, { ...opts, nudge: opts.nudge || point });
  }
  throw new Error(`${what}: no click received in ${tries} tries:\n  ${notes.join("\n  ")}`);
}

// Resolves with the page's next `event` ("filechooser", "download"); never times out by
// itself (the steps below wait on the app), and a page that closes first leaves it pending.
function nextEvent(page, event) {
  let value = null;
  const p = page.waitForEvent(event, { timeout: 0 }).then((v) => { value = v; return v; }, () => null);
  return { p, get: () => value };
}

// Waits for `ev` (nextEvent) after the app started the matching operation; the deadline in
// seconds and frames as for `until` (nudging at `at`).
async function eventAfter(page, ev, what, at, opts = {}) {
  await until(page, () => ev.get() !== null, what, { nudge: at, seconds: opts.seconds ?? 60, frames: opts.frames ?? 60, keys: opts.keys });
  return ev.get();
}

// Clicks the control `rectOf` opens a file picker with, until the click is received; then the
// app must count a picker (inputs.pickers), the browser must show it, `file` is chosen and the
// app must receive it (inputs.loads) and `acted(status)` hold. Returns that status.
export async function pickFile(page, rectOf, file, acted, what, opts = {}) {
  const ev = nextEvent(page, "filechooser");
  let i0 = null;
  const nudge = opts.nudge;
  const opened = await click(page, rectOf, (s) => s.inputs.pickers > i0.pickers,
    `${what}: the app opening its file picker (inputs.pickers)`, { ...opts, before: (s) => { i0 = s.inputs; } });
  const chooser = await eventAfter(page, ev,
    `${what}: the browser's file picker after the app opened one (inputs.pickers ${i0.pickers} → ${opened.inputs.pickers})`, nudge, opts);
  await chooser.setFiles(file);
  await until(page, (s) => s.inputs.loads > opened.inputs.loads, `${what}: the chosen file reaching the app (inputs.loads)`,
    { nudge, keys: opts.keys });
  return until(page, acted, `${what}: the app acting on the chosen file`, { nudge, keys: opts.keys, seconds: opts.seconds, frames: opts.frames });
}

// Clicks the control that `rectOf` saves with until the click is received; the app must offer
// a download (inputs.downloads) and the browser deliver it. Returns the playwright Download.
export async function download(page, rectOf, what, opts = {}) {
  const ev = nextEvent(page, "download");
  let i0 = null;
  const offered = await click(page, rectOf, (s) => s.inputs.downloads > i0.downloads,
    `${what}: the app offering a download (inputs.downloads)`, { ...opts, before: (s) => { i0 = s.inputs; } });
  return eventAfter(page, ev,
    `${what}: the browser's download after the app offered one (inputs.downloads ${i0.downloads} → ${offered.inputs.downloads})`, opts.nudge, opts);
}

// Drags from `from` to `to` (points, or functions of the status giving them) in `steps`
// moves: the press, every move and the release each wait until the app reports them
// (inputs.presses, inputs.pointer, inputs.releases); then waits until `acted(status)`.
export async function drag(page, rectOf, fromFrac, toFrac, acted, what, opts = {}) {
  const steps = opts.steps ?? 8;
  const pointAt = (r, f) => [r[0] + r[2] * f, r[1] + r[3] / 2];
  const { s: s0, point } = await hover(page, rectOf, what, { ...opts, at: (r) => pointAt(r, fromFrac) });
  const r = rectOf(s0);
  await page.mouse.down();
  await until(page, (s) => s.inputs.presses > s0.inputs.presses, `${what}: the press received`, { keys: opts.keys });
  let p = point;
  for (let i = 1; i <= steps; i++) {
    p = pointAt(r, fromFrac + (toFrac - fromFrac) * i / steps);
    await page.mouse.move(p[0], p[1]);
    await until(page, (s) => near(s.inputs.pointer, p), `${what}: the pointer at ${p.map((v) => v.toFixed(1))} during the drag`,
      { keys: opts.keys });
  }
  await page.mouse.up();
  await until(page, (s) => s.inputs.releases > s0.inputs.releases, `${what}: the release received`, { keys: opts.keys });
  return until(page, acted, `${what}: the app acting on the drag`, { ...opts, nudge: opts.nudge || p });
}

// Drops a file `name` with `text` onto the canvas until the app reports the drop received
// (inputs.drops; a drop not received is dispatched again), then waits until the file reached
// the app (inputs.loads) and `acted(status)`.
export async function dropFile(page, name, text, mime, acted, what, opts = {}) {
  const tries = opts.tries ?? 3;
  const notes = [];
  for (let attempt = 1; attempt <= tries; attempt++) {
    const s0 = await until(page, () => true, `${what}: a status`, {});
    await page.evaluate(({ name, text, mime }) => {
      const dt = new DataTransfer();
      dt.items.add(new File([text], name, { type: mime }));
      const canvas = document.getElementById("ftarm_canvas");
      for (const type of ["dragenter", "dragover", "drop"]) {
        canvas.dispatchEvent(new DragEvent(type, { dataTransfer: dt, bubbles: true, cancelable: true }));
      }
    }, { name, text, mime });
    const got = await until(page, (s) => s.inputs.drops > s0.inputs.drops, `${what}: the drop received (inputs.drops)`,
      { nudge: opts.nudge, keys: opts.keys }).catch((e) => { notes.push(e.message); return null; });
    if (!got) continue;
    await until(page, (s) => s.inputs.loads > s0.inputs.loads, `${what}: the dropped file reaching the app (inputs.loads)`,
      { nudge: opts.nudge, keys: opts.keys });
    return until(page, acted, `${what}: the app acting on the dropped file`, { ...opts });
  }
  throw new Error(`${what}: no drop received in ${tries} tries:\n  ${notes.join("\n  ")}`);
}

// Presses `key` (a playwright key name) until the app reports a key press received
// (inputs.keys), then waits until `acted(status)`.
export async function pressKey(page, key, acted, what, opts = {}) {
  const tries = opts.tries ?? 3;
  for (let attempt = 1; attempt <= tries; attempt++) {
    const s0 = await until(page, () => true, `${what}: a status`, {});
    await page.keyboard.press(key);
    const got = await until(page, (s) => s.inputs.keys > s0.inputs.keys, `${what}: the key ${key} received (inputs.keys)`,
      { nudge: opts.nudge, keys: opts.keys }).catch(() => null);
    if (got) return until(page, acted, `${what}: the app acting on the key ${key}`, { ...opts });
  }
  throw new Error(`${what}: the key ${key} was not received in ${tries} tries`);
}
