// Real-browser test of the built web app (dist/): Debian's chromium driven by playwright-core.
//
//  * loads dist/ from a local python http.server, waits for the app's status element;
//  * checks the canvas shows the arm (not blank; red and green joints present);
//  * drags joint 2's slider and sees θ2 and K change;
//  * Load JSON (file picker) loads a robot file, Save JSON downloads it back;
//  * Load… with a URDF (panda.urdf of the core's test data) draws the arm framed in the view,
//    the sliders span the file's limits (a drag past the end stops there), the joint names and
//    K show (K equal to the native CLI's `ftarm measure` on the same file and θ when a CLI
//    binary is built); a URDF dropped onto the canvas loads; Save as URDF downloads; the
//    permalink of the URDF robot reopens it;
//  * plays the self-motion for a few seconds and sees K rise;
//  * a reload restores the saved state, a broken saved state gives defaults and a notice;
//  * fails on any console error, page error or panic;
//  * benchmarks stepper steps/s while drawing (speed 2000 steps/frame) and prints the .wasm size;
//  * prints `?kernelbench`: µs per K, per K > 0.2 test and per stepper step on `ftarm bench`'s
//    workload (src/workload/), to compare with native `ftarm bench --configurations 20000`.
//
//  * without WebGL2/WebGPU the page shows a clear message (mode "nographics").
// Env: FTARM_BROWSER_MODES (default "webgl,webgpu,nographics"), FTARM_SHOTS=dir for screenshots,
// FTARM_DIST=dir to test another build than dist/.
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync, statSync, writeFileSync, readFileSync, mkdirSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { execFileSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import { decodePng, imageStats } from "./png.mjs";
import {
  COMMON_FLAGS, MODE_FLAGS, click, download, drag, dropFile, frames, freePort, pickFile, status, until, waitFor,
} from "./harness.mjs";
import { ellipsoidChecks, manifoldChecks, volumeBench, volumeChecks } from "./view_checks.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const dist = process.env.FTARM_DIST || join(here, "..", "..", "dist");
const modes = (process.env.FTARM_BROWSER_MODES || "webgl,webgpu,nographics").split(",").filter(Boolean);
const shots = process.env.FTARM_SHOTS || "";
const centre = ([x, y, w, h]) => [x + w / 2, y + h / 2];
const START = "robot=optimized&theta=0,40,100,300,300,250,90";
const urdfDir = join(here, "..", "..", "crates", "ftarm", "tests", "data", "urdf");
// The native CLI that cargo test builds, for a cross-check of K (skipped when absent).
const cli = [process.env.FTARM_CLI, join(here, "..", "..", "target", "debug", "ftarm"),
  join(here, "..", "..", "target", "release", "ftarm")].find((p) => p && existsSync(p));

// Revolute joint limits (degrees) of a URDF's joints, in file order.
function urdfLimitsDeg(text) {
  const out = [];
  for (const m of text.matchAll(/<joint name="([^"]+)" type="revolute">.*?<limit lower="([^"]+)" upper="([^"]+)"/g)) {
    out.push({ name: m[1], deg: [Number(m[2]) * 180 / Math.PI, Number(m[3]) * 180 / Math.PI] });
  }
  return out;
}

// Whether a screenshot of the 3D view shows an arm (many colours, red and green joints).
async function viewShowsArm(page, [vx, vy, vw, vh], shot) {
  const png = await page.screenshot({ clip: { x: vx, y: vy + 30, width: vw, height: vh - 30 } });
  if (shot) writeFileSync(shot, png);
  const st = imageStats(decodePng(png));
  return { ok: st.distinct >= 40 && st.farShare >= 0.02 && st.redShare >= 0.0003 && st.greenShare >= 0.0003, st };
}

// Load… a URDF, drop another onto the canvas, Save as URDF, and reopen the URDF robot from its
// permalink.
async function urdfChecks(page, context, port, profile, view, errors) {
  const out = {};
  const pandaText = readFileSync(join(urdfDir, "panda.urdf"), "utf8");
  const limits = urdfLimitsDeg(pandaText);
  const viewC = centre(view);
  await pickFile(page, (s) => s.files?.[0], join(urdfDir, "panda.urdf"), (s) => s.robot === "panda",
    "Load… with panda.urdf", { nudge: viewC, keys: ["robot", "file_status", "chain_picker"] });
  // A few more frames: the camera frames the new arm, the screenshot below sees it drawn.
  const su = await frames(page, 3, viewC, "frames after the URDF loaded");
  if (su.joint_names.join(",") !== limits.map((l) => l.name).join(",")) {
    throw new Error(`joint names ${su.joint_names} vs the file's ${limits.map((l) => l.name)}`);
  }
  limits.forEach((l, i) => {
    const r = su.ranges_deg[i];
    if (Math.abs(r[0] - l.deg[0]) > 1e-9 || Math.abs(r[1] - l.deg[1]) > 1e-9) {
      throw new Error(`slider ${i + 1} spans ${r}, the file says ${l.deg}`);
    }
  });
  if (!(su.k >= 0 && Number.isFinite(su.k))) throw new Error(`K readout ${su.k}`);
  if (!/panda\.urdf/.test(su.robot_source || "")) throw new Error(`source ${su.robot_source}`);
  const shown = await viewShowsArm(page, su.view, shots && join(shots, "urdf-panda.png"));
  if (!shown.ok) throw new Error(`the URDF arm is not drawn: ${JSON.stringify(shown.st)}`);
  if (Math.abs(su.view_extent - 0.85) > 0.02) throw new Error(`the Panda fills ${su.view_extent} of the view, not 0.85`);
  out.load = { robot: su.robot, k: su.k, extent: su.view_extent, canvas: shown.st };
  // The file's zero pose is singular (K = 0): drag joints 2–6 away from it (each drag waits
  // until the app has the press, every move and the release, then until θ of that joint moved).
  let sk = su;
  for (const [j, to] of [[1, 0.35], [2, 0.65], [3, 0.35], [4, 0.65], [5, 0.35]]) {
    const before = sk.theta_deg[j];
    sk = await drag(page, (s) => s.sliders[j], 0.5, to, (s) => Math.abs(s.theta_deg[j] - before) > 1e-3,
      `drag of slider ${j + 1} to ${to} of its width`, { keys: ["theta_deg", "k"] });
  }
  if (!(sk.k > 0.001)) throw new Error(`K = ${sk.k} after dragging joints 2–6 (θ ${sk.theta_deg})`);
  out.k_after_drag = sk.k;
  // Native K on the same file and θ (the CLI's reference path; wasm and native agree to 1e-9).
  if (cli) {
    const m = JSON.parse(execFileSync(cli, ["measure", "--robot", join(urdfDir, "panda.urdf"),
      "--theta-deg", sk.theta_deg.join(","), "--json"], { encoding: "utf8" }));
    if (Math.abs(m.k - sk.k) > 1e-9) throw new Error(`K in the browser ${sk.k}, native ${m.k}`);
    out.native_k = m.k;
  } else {
    out.native_k = "skipped (no target/debug/ftarm)";
  }
  // A drag of joint 1's slider past its right end stops at the file's upper limit.
  {
    const before = sk.theta_deg[0];
    const sd = await drag(page, (s) => s.sliders[0], 0.5, 1.5, (s) => Math.abs(s.theta_deg[0] - before) > 1e-3,
      "drag of slider 1 past its right end", { steps: 10, keys: ["theta_deg"] });
    if (Math.abs(sd.theta_deg[0] - limits[0].deg[1]) > 1e-6) {
      throw new Error(`θ1 = ${sd.theta_deg[0]} after a drag past the end, limit ${limits[0].deg[1]}`);
    }
    out.slider_end = sd.theta_deg[0];
  }
  // Save as URDF downloads the robot as URDF.
  {
    const saved = await download(page, (s) => s.files?.[2], "Save as URDF", { nudge: viewC, keys: ["file_status"] });
    const text = readFileSync(await saved.path(), "utf8");
    const revolute = (text.match(/type="revolute"/g) || []).length;
    if (!text.includes("<robot") || revolute !== 7) throw new Error(`downloaded URDF with ${revolute} revolute joints`);
    out.saved = saved.suggestedFilename();
  }
  // The permalink of the URDF robot reopens it in a new page.
  {
    const s = await status(page);
    const p2 = await context.newPage();
    p2.on("console", (m) => { if (m.type() === "error") errors.push(`console.error: ${m.text()}`); });
    p2.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    await p2.goto(`http://127.0.0.1:${port}/?permalink#${s.link}`);
    const r = await frameAfter(p2, 3, viewC);
    if (r.robot !== "panda" || r.joint_names.join(",") !== s.joint_names.join(",")) {
      throw new Error(`the permalink opened ${r.robot} ${r.joint_names}`);
    }
    const dTheta = Math.max(...r.theta_deg.map((t, i) => Math.abs(t - s.theta_deg[i])));
    if (!(s.k > 0.001) || dTheta > 1e-4 || Math.abs(r.k - s.k) > 1e-6) throw new Error(`the permalink gives θ off by ${dTheta}, K ${r.k} vs ${s.k}`);
    out.permalink = { chars: s.link.length, k: r.k };
    await p2.close();
  }
  // A URDF dropped onto the canvas loads (the bytes come with the drop).
  {
    const text = readFileSync(join(urdfDir, "xarm7.urdf"), "utf8");
    const sd = await dropFile(page, "xarm7.urdf", text, "application/xml", (s) => s.robot === "xarm7",
      "xarm7.urdf dropped onto the canvas", { nudge: viewC, keys: ["robot", "file_status"] });
    if (sd.joint_names[0] !== "joint1") throw new Error(`dropped robot joints ${sd.joint_names}`);
    out.dropped = { robot: sd.robot, status: sd.file_status };
  }
  return out;
}


// The first status at or after frame `n` of a page that just loaded (nudging at `at`, once
// the app's view is known, so that it draws).
async function frameAfter(page, n, at = null) {
  return until(page, (s) => s.frames >= n, `frame ${n} of ${page.url()}`, { nudge: at, seconds: 60, frames: n + 30 });
}

async function runMode(mode, port) {
  const profile = mkdtempSync(join(tmpdir(), `ftarm-chromium-${mode}-`));
  const errors = [];
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    args: [...COMMON_FLAGS, ...MODE_FLAGS[mode]],
    viewport: { width: 1500, height: 950 },
    acceptDownloads: true,
  });
  const result = { mode };
  try {
    const page = context.pages()[0] || (await context.newPage());
    page.on("console", (m) => { if (m.type() === "error") errors.push(`console.error: ${m.text()}`); });
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    await page.goto(`http://127.0.0.1:${port}/#${START}`);
    if (mode === "nographics") {
      const msg = await waitFor(async () => page.evaluate(() =>
        document.body.getAttribute("data-ftarm-error") && document.getElementById("error").textContent),
        "the no-graphics message", 30000);
      if (!/WebGPU or WebGL2/.test(msg)) throw new Error(`unclear message: ${msg}`);
      result.message = msg.slice(0, 120);
      return result;
    }
    const s0 = await frameAfter(page, 2);
    const bad = await page.evaluate(() => document.body.getAttribute("data-ftarm-error"));
    if (bad) throw new Error("the page shows an error: " + (await page.textContent("#error")));
    result.renderer = s0.renderer;
    result.graphics = await page.evaluate(() => window.ftarmGraphics);
    if (!s0.renderer.startsWith("wgpu")) throw new Error(`no wgpu renderer: ${s0.renderer}`);

    // 1. The canvas shows the arm.
    const [vx, vy, vw, vh] = s0.view;
    const viewC = [vx + vw / 2, vy + vh / 2];
    // A few frames drawn on pointer moves, so the layout settles before the screenshot.
    await frames(page, 5, viewC, "5 frames before the screenshot");
    const png = await page.screenshot({ clip: { x: vx, y: vy + 30, width: vw, height: vh - 30 } });
    if (shots) { mkdirSync(shots, { recursive: true }); writeFileSync(join(shots, `view-${mode}.png`), png); }
    const st = imageStats(decodePng(png));
    result.canvas = st;
    if (st.distinct < 40 || st.farShare < 0.02) throw new Error(`3D view looks blank: ${JSON.stringify(st)}`);
    if (st.redShare < 0.0003 || st.greenShare < 0.0003) {
      throw new Error(`no red/green joints in the 3D view: ${JSON.stringify(st)}`);
    }

    // 2. Drag joint 2's slider (joint 1 only turns the whole arm, K is blind to it).
    const k0 = s0.k, t0 = s0.theta_deg[1];
    const s1 = await drag(page, (s) => s.sliders[1], 0.5, 0.8, (s) => Math.abs(s.theta_deg[1] - t0) >= 1,
      "drag of slider 2", { steps: 10, keys: ["theta_deg", "k"] });
    result.slider = { theta2: [t0, s1.theta_deg[1]], k: [k0, s1.k] };
    if (Math.abs(s1.theta_deg[1] - t0) < 1) throw new Error(`θ2 did not move: ${t0} → ${s1.theta_deg[1]}`);
    if (Math.abs(s1.k - k0) < 1e-4) throw new Error(`K did not change: ${k0} → ${s1.k}`);

    // 3. Self-motion: press play, K rises (the stepper asks for frames while it plays).
    const kStart = s1.k;
    await click(page, (s) => s.play, (s) => s.running || s.steps > 0, "Play", { nudge: viewC, keys: ["running", "steps"] });
    const s2 = await until(page, (s) => s.steps > 0 && s.k > kStart + 1e-3, "K to rise while playing",
      { seconds: 60, frames: 120, keys: ["k", "steps", "running", "finish"] }).catch(async () => status(page));
    result.selfmotion = { k: [kStart, s2.k], steps: s2.steps, running: s2.running, finish: s2.finish };
    if (s2.steps <= 0) throw new Error("self-motion took no steps");
    if (!(s2.k > kStart + 1e-3)) throw new Error(`K did not rise: ${kStart} → ${s2.k}`);
    if (shots) writeFileSync(join(shots, `after-play-${mode}.png`), await page.screenshot());

    // 3a. Analyses: open the window, run the quick trajectory (Fig. 4) time-sliced between
    // frames; the UI keeps drawing while it runs and the run finishes with every point.
    {
      // Pause the self-motion (unless it finished on its own).
      if ((await status(page)).running) {
        await click(page, (s) => s.play, (s) => !s.running, "Pause", { nudge: viewC, keys: ["running"] });
      }
      const opts = { nudge: viewC, keys: ["analysis", "analysis_open", "analysis_start"] };
      await click(page, (s) => s.analysis_open, (s) => !!s.analysis_start, "Analyses (opening the window)", opts);
      // The click waits until the window's Run button stayed put for a frame (egui sizes a new
      // window in an invisible first pass).
      const running = await click(page, (s) => s.analysis_start, (s) => !!s.analysis, "Run in the Analyses window", opts);
      // Frames and time count from the first status that shows the run in progress.
      if (running.analysis.state !== "running") {
        throw new Error(`the analysis was never seen running: ${JSON.stringify(running.analysis)}`);
      }
      const tRun = Date.now();
      const framesRun = running.frames;
      // The UI must keep drawing while the run is time-sliced between frames: the longest
      // stretch without a new frame is measured from the polled status, not a frame count
      // (which depends on how fast the machine draws: 4 to 6 frames per run under CI's
      // software renderers).
      let lastFrames = framesRun, lastNew = tRun, longestGap = 0;
      const done = await until(page, (s) => {
        const now = Date.now();
        if (s && s.frames !== lastFrames) {
          longestGap = Math.max(longestGap, now - lastNew);
          lastFrames = s.frames;
          lastNew = now;
        }
        return s && s.analysis && s.analysis.state !== "running";
      }, "the analysis to finish", { seconds: 180, frames: 600, cap: 1200, keys: ["analysis"] });
      const secs = (Date.now() - tRun) / 1000;
      result.analysis = {
        kind: done.analysis.kind, state: done.analysis.state, units: done.analysis.total,
        seconds: secs, frames_while_running: done.frames - framesRun,
        fps_while_running: (done.frames - framesRun) / secs,
        saw_running: running.analysis.state === "running",
        longest_frame_gap_s: longestGap / 1000,
      };
      if (done.analysis.state !== "finished" || done.analysis.done !== done.analysis.total) {
        throw new Error(`analysis ended ${JSON.stringify(done.analysis)}`);
      }
      if (done.frames - framesRun < 2) {
        throw new Error(`the analysis was not time-sliced: ${done.frames - framesRun} frames while it ran`);
      }
      // A run done in one go would leave one gap as long as the run itself; a time-sliced one
      // leaves gaps of a frame's drawing, which a loaded machine's software renderer can
      // stretch past 2 s: the limit is 2 s or half the run, whichever is longer.
      const gapLimit = Math.max(2000, 500 * secs);
      if (longestGap > gapLimit) {
        throw new Error(`no frame for ${longestGap} ms during the ${secs.toFixed(1)} s analysis (limit ${gapLimit.toFixed(0)} ms)`);
      }
      if (shots) writeFileSync(join(shots, `analysis-${mode}.png`), await page.screenshot());
      // Close the window again so the rest of the test sees the usual layout (it would cover
      // the buttons below).
      await click(page, (s) => s.analysis_open, (s) => !s.analysis_start, "Analyses (closing the window)", opts);
    }

    // 3a'. Compare: open the window, run its default comparison (PA-10 and the Table III arm,
    // N = 500, time-sliced between frames) to the end; PA-10 is structurally intolerant (K ≡ 0
    // by its elbow, joint 4), the optimized arm is not.
    {
      const opts = { nudge: viewC, keys: ["compare", "compare_open", "compare_run"] };
      const sc = await click(page, (s) => s.compare_open, (s) => !!s.compare_run, "Compare (opening the window)", opts);
      if (!sc.compare.open) throw new Error(`compare.open is false: ${JSON.stringify(sc.compare)}`);
      await click(page, (s) => s.compare_run, (s) => s.compare.state !== "idle", "Run in the Compare window", opts);
      const tRun = Date.now();
      const done = await until(page, (s) => s.compare.state !== "running", "the comparison to finish",
        { ...opts, seconds: 240, frames: 600, cap: 1200 });
      const c = done.compare;
      result.compare = {
        state: c.state, units: c.total, seconds: (Date.now() - tRun) / 1000, arms: c.arms,
      };
      if (c.state !== "finished" || c.done !== c.total) {
        throw new Error(`the comparison ended ${JSON.stringify(c)}`);
      }
      const arm = (name) => c.arms.find((a) => a.name === name);
      const pa10 = arm("PA-10");
      const optimized = arm("Optimized (Table III)");
      if (!pa10 || !optimized || c.arms.length !== 2) {
        throw new Error(`expected PA-10 and the optimized arm: ${JSON.stringify(c.arms)}`);
      }
      if (pa10.structural_zero !== true || pa10.structural_joint !== 4) {
        throw new Error(`PA-10 is not structurally zero at its elbow: ${JSON.stringify(pa10)}`);
      }
      if (optimized.structural_zero !== false || !(optimized.k_median > 0)) {
        throw new Error(`the optimized arm should be tolerant: ${JSON.stringify(optimized)}`);
      }
      if (shots) writeFileSync(join(shots, `compare-${mode}.png`), await page.screenshot());
      // Close it again (it covers the buttons below).
      await click(page, (s) => s.compare_open, (s) => !s.compare.open && !s.compare_run, "Compare (closing the window)", opts);
    }

    // 3b. The velocity ellipsoids follow the hovered bar; the Manifold window
    //     traces the self-motion manifold and a click on its plot moves θ with the pose held.
    result.ellipsoids = await ellipsoidChecks(page, [vx, vy, vw, vh]);
    result.manifold = await manifoldChecks(page, [vx, vy, vw, vh], shots && join(shots, `manifold-${mode}.png`));

    // 3b'. The 3-D volume: a result file of another robot is refused by name, one of
    //      this robot is drawn cell by cell (the files come from the native CLI).
    if (cli) {
      const own = join(profile, "volume-optimized.json"), other = join(profile, "volume-panda.json");
      const run = (robot, n, file) => JSON.parse(execFileSync(cli, ["volume", "--robot", robot,
        "--resolution", String(n), "--orientations", "1", "--ik-starts", "1", "--seed", "3",
        "--result", file, "--json"], { encoding: "utf8" }));
      run("optimized", 5, own);
      run("panda", 3, other);
      const cells = JSON.parse(readFileSync(own, "utf8")).body.volume.cells;
      const shares = cells.map((c) => 100 * c.ft_global / c.evaluated);
      result.volume = await volumeChecks(page, [vx, vy, vw, vh],
        { own, shares, other, otherName: "Panda" }, shots && join(shots, `volume-${mode}.png`));
    } else {
      result.volume = "skipped (no target/debug/ftarm to write the result files)";
    }

    // 3c. Load JSON (file picker) loads a robot file; Save JSON downloads the robot.
    {
      const spec = JSON.parse(readFileSync(join(dist, "assets", "robots", "modified.json"), "utf8"));
      spec.name = "Loaded arm";
      const file = join(profile, "loaded.json");
      writeFileSync(file, JSON.stringify(spec));
      const opts = { nudge: viewC, keys: ["robot", "file_status", "files"] };
      const sl = await pickFile(page, (s) => s.files?.[0], file, (s) => s.robot === "Loaded arm", "Load… with loaded.json", opts)
        .catch(async (e) => {
          if (shots) writeFileSync(join(shots, `no-picker-${mode}.png`), await page.screenshot());
          throw e;
        });
      const dl = await download(page, (s) => s.files?.[1], "Save JSON", opts);
      const saved = JSON.parse(readFileSync(await dl.path(), "utf8"));
      if (saved.name !== "Loaded arm" || saved.joints.length !== 7) {
        throw new Error(`downloaded ${saved.name} with ${saved.joints.length} joints`);
      }
      result.files = { loaded: sl.robot, status: sl.file_status, downloaded: dl.suggestedFilename() };
    }

    // 3d. URDF in and out.
    result.urdf = await urdfChecks(page, context, port, profile, [vx, vy, vw, vh], errors);

    // 4. Benchmark: fresh page at speed 2000 steps/frame, steps/s while drawing; timed after the
    //    kernel benchmark (which blocks frame 3 for about 2.5 s) has finished.
    await page.goto(`http://127.0.0.1:${port}/?bench&kernelbench#${START}&speed=2000&play=1&repeat=1`);
    const b0 = await until(page, (s) => s.kernel_bench && s.frames >= 5, "the kernel benchmark",
      { seconds: 60, frames: 30, keys: ["kernel_bench"] });
    // Steps/s over at least 3 s and 10 frames (a measurement; it decides nothing).
    const tA = Date.now(), a = await status(page);
    const b = await until(page, (s) => s.frames >= a.frames + 10 && Date.now() - tA >= 3000, "10 frames and 3 s of the benchmark",
      { seconds: 60, frames: 30 });
    const tB = Date.now();
    const secs = (tB - tA) / 1000;
    result.bench = {
      steps_per_s: (b.steps - a.steps) / secs,
      meter_steps_per_s: b.steps_per_s,
      step_us: b.step_us,
      stepping_only_steps_per_s: b.step_us > 0 ? 1e6 / b.step_us : 0,
      frame_ms: b.frame_ms,
      fps: (b.frames - a.frames) / secs,
      running_at_end: b.running,
      k: [b0.k, b.k],
      kernel: b.kernel_bench,
    };
    for (const key of ["k_per_s", "threshold_per_s", "stepper_step_per_s", "manifold_trace_ms", "manifold_points"]) {
      if (!b.kernel_bench || !(b.kernel_bench[key] > 0)) {
        throw new Error(`no kernel benchmark ${key} in the status: ${JSON.stringify(b.kernel_bench)}`);
      }
    }
    // The Manifold window: one loop of the Table III arm (at eq. 18, its home) traces in ≤ 100 ms in wasm.
    if (b.kernel_bench.manifold_trace_ms > 100) {
      throw new Error(`the manifold trace took ${b.kernel_bench.manifold_trace_ms} ms in the browser (limit 100)`);
    }

    // 4'. The volume view's draw cost per 10⁵ cells.
    result.volume_bench = await volumeBench(page, `http://127.0.0.1:${port}/?volumebench#${START}`);

    // 5. Persistence: a reload without a hash restores the robot and θ; a broken saved state
    //    falls back to the defaults with a notice.
    await page.goto(`http://127.0.0.1:${port}/#robot=pa10&theta=0,30,0,-60,0,40,0`);
    await frameAfter(page, 2);
    // The state is saved when the page goes away.
    await page.goto(`http://127.0.0.1:${port}/?reloaded`);
    const r1 = await frameAfter(page, 2);
    if (r1.robot !== "PA-10" || Math.abs(r1.theta_deg[1] - 30) > 1e-6) {
      throw new Error(`state not restored after reload: ${r1.robot} ${r1.theta_deg}`);
    }
    const p2 = await context.newPage();
    p2.on("console", (m) => { if (m.type() === "error") errors.push(`console.error: ${m.text()}`); });
    p2.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    await p2.addInitScript(() => localStorage.setItem("ftarm.app.v1", "{broken"));
    await p2.goto(`http://127.0.0.1:${port}/?broken`);
    const r2 = await frameAfter(p2, 2);
    if (!(r2.notice || "").includes("Saved state discarded")) throw new Error(`no notice: ${r2.notice}`);
    result.persistence = { restored: r1.robot, broken_notice: r2.notice.slice(0, 60) };
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
  if (errors.length) throw new Error(`${mode}: console/page errors:\n  ${errors.join("\n  ")}`);
  return result;
}

async function main() {
  if (!existsSync(join(dist, "index.html"))) throw new Error(`no ${dist}/index.html: run web/build.sh`);
  const port = await freePort();
  const server = spawn("python3", ["-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", dist],
    { stdio: "ignore" });
  let failed = false;
  try {
    await waitFor(async () => {
      try { return (await fetch(`http://127.0.0.1:${port}/`)).ok; } catch { return false; }
    }, "http server", 15000);
    const wasm = statSync(join(dist, "ftarm_app_bg.wasm")).size;
    console.log(`wasm size: ${wasm} bytes (${(wasm / 1048576).toFixed(2)} MiB)`);
    for (const mode of modes) {
      const t0 = Date.now();
      try {
        const r = await runMode(mode, port);
        console.log(`PASS ${mode} (${((Date.now() - t0) / 1000).toFixed(1)} s): ${JSON.stringify(r)}`);
        if (r.bench) console.log(`BENCH ${mode} (${r.renderer}): ${r.bench.steps_per_s.toFixed(0)} steps/s while drawing at ` +
          `${r.bench.fps.toFixed(1)} fps (meter ${r.bench.meter_steps_per_s.toFixed(0)}); one step ` +
          `${r.bench.step_us.toFixed(0)} µs = ${r.bench.stepping_only_steps_per_s.toFixed(0)} steps/s of stepping alone; ` +
          `kernel in wasm: ${(1e6 / r.bench.kernel.k_per_s).toFixed(2)} µs per K, ` +
          `${(1e6 / r.bench.kernel.threshold_per_s).toFixed(2)} µs per K > 0.2 test, ` +
          `${(1e6 / r.bench.kernel.stepper_step_per_s).toFixed(2)} µs per stepper step ` +
          `(ftarm bench's workload: ≤ 5 steps from each of 200 seeded starts); ` +
          `manifold trace ${r.bench.kernel.manifold_trace_ms.toFixed(1)} ms (${r.bench.kernel.manifold_points} points)`);
      } catch (e) {
        failed = true;
        console.log(`FAIL ${mode} (${((Date.now() - t0) / 1000).toFixed(1)} s): ${e.stack || e}`);
      }
    }
  } finally {
    server.kill();
  }
  process.exit(failed ? 1 : 0);
}

main().catch((e) => { console.error(e); process.exit(1); });
