// Browser checks of the velocity ellipsoids and the Manifold window, driven through the
// app's status JSON (docs/app.md, "Status element for tests").
import { readFileSync, writeFileSync } from "node:fs";
import { decodePng, imageStats } from "./png.mjs";
import { click, download, pickFile, status, until } from "./harness.mjs";

const centre = ([x, y, w, h]) => [x + w / 2, y + h / 2];

// Moves the pointer to [x, y] (a pixel up and down, so that egui draws frames) until
// `pred(status)` holds; the deadline in seconds and app frames (harness.mjs, `until`).
async function pointerUntil(page, [x, y], pred, what, opts = {}) {
  return until(page, pred, what, { ...opts, nudge: [x, y] });
}

// Clicks the control `rectOf(status)` gives until the app has the click, then waits until
// `pred(status)` (harness.mjs, `click`: a click is retried only when it was not received).
async function clickUntil(page, rectOf, pred, what, view, opts = {}) {
  return click(page, rectOf, pred, what, { nudge: centre(view), ...opts });
}

// The ellipsoids of J and ᶠJ are drawn for the worst failure; hovering another bar of the fσm
// chart shows that failure's; leaving the chart returns to the worst.
export async function ellipsoidChecks(page, view) {
  const s0 = await pointerUntil(page, centre(view), (s) => s.ellipsoids && s.failure_bars.length > 0,
    "the ellipsoid status");
  const e = s0.ellipsoids;
  if (e.shown !== 2 || e.failure !== s0.worst_joint || e.motion !== "translational") {
    throw new Error(`ellipsoids at start: ${JSON.stringify(e)} (worst joint ${s0.worst_joint})`);
  }
  const [a, b, c] = e.semi_axes_m, [fa] = e.failure_semi_axes_m;
  if (!(a >= b && b >= c && c >= 0 && a > 0 && fa <= a * (1 + 1e-6))) {
    throw new Error(`semi-axes: J ${e.semi_axes_m}, ᶠJ ${e.failure_semi_axes_m}`);
  }
  const other = (s0.worst_joint % s0.failure_bars.length) + 1; // another joint, 1-based
  const [bx, by, bw, bh] = s0.failure_bars[other - 1];
  const hovered = await pointerUntil(page, [bx + bw / 2, by + 0.8 * bh],
    (s) => s.ellipsoids.failure === other, `the ellipsoid of failure ${other} on hover`);
  const back = await pointerUntil(page, centre(view),
    (s) => s.ellipsoids.failure === s.worst_joint, "the worst failure's ellipsoid again");
  return {
    worst: s0.worst_joint, semi_axes_m: e.semi_axes_m, failure_semi_axes_m: e.failure_semi_axes_m,
    hovered: hovered.ellipsoids.failure, hovered_semi_axes_m: hovered.ellipsoids.failure_semi_axes_m,
    back: back.ellipsoids.failure,
  };
}

const poseGap = (a, b) => Math.max(
  ...a.tool_position.map((x, i) => Math.abs(x - b.tool_position[i])),
  ...a.tool_rotation.flat().map((x, i) => Math.abs(x - b.tool_rotation.flat()[i])));

// Opens the Manifold window, traces the manifold through the current configuration (a closed
// loop or an arc), clicks the plot at two places and checks that θ and K change
// while the tool's pose stays where it was; closes the window again.
export async function manifoldChecks(page, view, shot = "") {
  const s0 = await status(page);
  await clickUntil(page, (s) => s.manifold_open, (s) => s.manifold_trace, "the Manifold window", view);
  const t0 = Date.now();
  const traced = await clickUntil(page, (s) => s.manifold_trace,
    (s) => s.manifold && s.manifold.state !== "tracing" && s.manifold_plot, "the trace", view,
    { seconds: 60, frames: 120, keys: ["manifold"] });
  const m = traced.manifold;
  if (m.state !== "done" || !(m.points > 50) || !(m.k_max >= s0.k - 1e-9)) {
    throw new Error(`manifold trace: ${JSON.stringify(m)} (K here ${s0.k})`);
  }
  if (!(m.ghosts > 1)) throw new Error(`no ghost arms drawn: ${JSON.stringify(m)}`);
  if (shot) writeFileSync(shot, await page.screenshot());
  const moves = [];
  for (const frac of [0.3, 0.7]) {
    let before = null;
    const after = await clickUntil(page, (s) => s.manifold_plot, (s) => {
      const moved = s.theta_deg.some((t, i) => Math.abs(t - before.theta_deg[i]) > 1e-3);
      // The arm glides there through the traced points: wait for the end of the glide.
      return moved && !s.manifold.gliding;
    }, `θ to move after a click on the manifold plot at ${frac}`, view, {
      at: ([px, py, pw, ph]) => [px + frac * pw, py + 0.5 * ph],
      before: (s) => { before = s; },
      keys: ["theta_deg", "manifold"],
    });
    const gap = poseGap(after, s0);
    if (!(gap < 1e-6)) throw new Error(`the pose moved by ${gap} along the manifold`);
    moves.push({ at: frac, k: after.k, s: after.manifold.current_s, pose_gap: gap });
  }
  if (Math.abs(moves[0].k - moves[1].k) < 1e-9 && Math.abs(moves[0].k - s0.k) < 1e-9) {
    throw new Error(`K did not change along the manifold: ${JSON.stringify(moves)}`);
  }
  await clickUntil(page, (s) => s.manifold_open, (s) => !s.manifold_trace, "the Manifold window to close", view);
  return {
    points: m.points, closed: m.closed, k_max: m.k_max, length: m.length, components: m.components, ghosts: m.ghosts,
    trace_s: m.seconds, wall_s: (Date.now() - t0) / 1000, k_start: s0.k, moves,
  };
}

// The 3-D volume: opens the Analyses window on its 3-D volume tab, loads a result
// file computed for another robot (refused, naming it, nothing drawn) and one for this robot
// (its cells at or above the threshold drawn in the 3D view), then closes the window. `files`:
// {own, shares (the FT-global % of each of its cells), other, otherName}.
export async function volumeChecks(page, view, files, shot = "") {
  await clickUntil(page, (s) => s.analysis_open, (s) => s.analysis_volume_tab, "the Analyses window", view);
  await clickUntil(page, (s) => s.analysis_volume_tab, (s) => s.volume_load, "the 3-D volume tab", view);
  const load = async (file, pred, what) => pickFile(page, (s) => s.volume_load, file, pred,
    `Load results… (${what})`, { nudge: centre(view), keys: ["volume"] });
  const refused = await load(files.other,
    (s) => s.volume && /not loaded/.test(s.volume.message || ""), "the refusal of another robot's result");
  if (!refused.volume.message.includes(files.otherName) || refused.volume.points !== 0 || refused.volume.cells_drawn !== 0) {
    throw new Error(`another robot's result: ${JSON.stringify(refused.volume)}`);
  }
  const loaded = await load(files.own,
    (s) => s.volume && s.volume.points > 0 && s.volume.cells_drawn > 0, "the loaded result");
  const v = loaded.volume;
  // Drawn: the cells at or above the threshold (1 % of the FT-global share at start), counted
  // from the file's own cells.
  const shown = files.shares.filter((p) => p >= v.threshold_pct).length;
  if (v.kind !== "volume" || v.points !== files.shares.length || v.drawn !== shown || v.cells_drawn !== shown || !(shown > 0)) {
    throw new Error(`loaded result: ${JSON.stringify(v)}; the file has ${files.shares.length} cells, ${shown} at ≥ ${v.threshold_pct} %`);
  }
  if (shot) writeFileSync(shot, await page.screenshot());
  // Save PNG… downloads a picture of the 3D view: a PNG the view's size, the cells in it.
  // The picture is taken from a later frame's screenshot: the nudges draw those frames.
  const dl = await download(page, (s) => s.volume_png, "Save PNG…", { nudge: centre(view), keys: ["volume"] });
  const png = decodePng(readFileSync(await dl.path()));
  const dpr = await page.evaluate(() => window.devicePixelRatio);
  if (Math.abs(png.width - view[2] * dpr) > 2 || Math.abs(png.height - view[3] * dpr) > 2) {
    throw new Error(`the PNG is ${png.width}×${png.height}, the view ${view[2]}×${view[3]} at ${dpr}`);
  }
  const picture = imageStats(png);
  if (!(picture.distinct >= 20)) throw new Error(`the PNG of the view looks empty: ${JSON.stringify(picture)}`);
  await clickUntil(page, (s) => s.analysis_open, (s) => !s.analysis_volume_tab, "the Analyses window to close", view);
  return {
    refused: refused.volume.message, points: v.points, cells_drawn: v.cells_drawn, threshold_pct: v.threshold_pct,
    source: v.source, png: { file: dl.suggestedFilename(), width: png.width, height: png.height, distinct: picture.distinct },
  };
}

// The volume view's draw cost (`?volumebench`): the synthetic grid of 10⁵ cells is built once
// and drawn for 24 frames, then hidden for 24 (a software renderer takes about 2 s a frame of 10⁵ boxes); returns the status's figures.
export async function volumeBench(page, url) {
  await page.goto(url);
  // 48 frames of about 2 s each on a software renderer; the app asks for every frame itself.
  const s = await until(page, (st) => st.volume_bench && st.volume_bench.done, "the volume benchmark",
    { seconds: 300, frames: 200, cap: 1500, keys: ["volume_bench"] });
  const b = s.volume_bench;
  if (!(b.cells >= 90000 && b.batch_ms > 0 && b.frame_ms_shown > 0 && b.frame_ms_hidden > 0)) {
    throw new Error(`volume benchmark: ${JSON.stringify(b)}`);
  }
  return b;
}
