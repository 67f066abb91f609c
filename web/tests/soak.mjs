// Browser soak of the built web app: drives dist/ in headless Debian chromium for
// FTARM_SOAK_SECONDS (default 600; .ci runs 60) with random slider drags, play/pause, joint
// locks, preset switches, bad robot-file loads and (when the app offers it) an analysis
// started and cancelled. Fails on any console error or page error, on a status that is not
// finite, on a frame gap over the responsiveness limit (UI unresponsive: no frame within the
// limit of an action, and no requestAnimationFrame gap over it once the app runs; the limit is
// 2 s or 5 times the 95th percentile of the page's frame gaps so far, whichever is longer, so
// that a busy machine's uniformly slower frames pass and one long block still fails), on a bad
// file load that does not show an error or changes the robot, on too few JS heap samples (one every 5 s, at least 6) or a
// missing heap metric, or on JS heap growth without bound. Prints frame-time percentiles, heap
// samples and action counts. Every action waits on the app's status (harness.mjs): clicks
// until the app has them, a picker until the app opened it and received the file.
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { COMMON_FLAGS, click, drag, freePort, pickFile, sleep, status, until } from "./harness.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const dist = join(here, "..", "..", "dist");
const seconds = Number(process.env.FTARM_SOAK_SECONDS || 600);
let seed = Number(process.env.FTARM_SOAK_SEED || 1);
const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
const pick = (xs) => xs[Math.floor(rand() * xs.length)];

// The responsiveness limit of `gaps` (ms): 2 s, or 5 times their 95th percentile.
function limitOf(gaps) {
  if (!gaps.length) return 2000;
  const sorted = [...gaps].sort((a, b) => a - b);
  return Math.max(2000, 5 * sorted[Math.floor(0.95 * (sorted.length - 1))]);
}

async function main() {
  if (!existsSync(join(dist, "index.html"))) throw new Error(`no ${dist}/index.html: run web/build.sh`);
  const port = await freePort();
  const server = spawn("python3", ["-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", dist],
    { stdio: "ignore" });
  const profile = mkdtempSync(join(tmpdir(), "ftarm-soak-"));
  const badFile = join(profile, "bad-robot.json");
  const errors = [];
  const counts = {};
  const heap = [];
  const gaps = [];
  let context;
  try {
    for (let i = 0; i < 150; i++) {
      try { if ((await fetch(`http://127.0.0.1:${port}/`)).ok) break; } catch { /* not yet */ }
      await sleep(100);
    }
    context = await chromium.launchPersistentContext(profile, {
      executablePath: "/usr/bin/chromium",
      headless: true,
      args: COMMON_FLAGS,
      viewport: { width: 1500, height: 950 },
    });
    const page = context.pages()[0] || (await context.newPage());
    page.on("console", (m) => { if (m.type() === "error") errors.push(`console.error: ${m.text()}`); });
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    await page.addInitScript(() => {
      window.__ftarmGaps = [];
      let last = performance.now();
      const tick = (t) => { window.__ftarmGaps.push(t - last); last = t; requestAnimationFrame(tick); };
      requestAnimationFrame(tick);
    });
    await page.goto(`http://127.0.0.1:${port}/#robot=optimized&theta=0,40,100,300,300,250,90`);
    await until(page, (s) => s.frames > 2, "the app's third frame", { seconds: 60 });
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable");
    // Frame gaps count from here: loading and compiling the wasm is not a frame gap.
    await page.evaluate(() => window.__ftarmGaps.splice(0));
    const t0 = Date.now();
    // A JS heap sample every 5 s of the soak, on a timer of its own (a busy machine makes each
    // action slower, not the samples fewer).
    let nextHeap = 0, heapError = null, sampling = false;
    const heapSample = async () => {
      if (sampling || heapError || Date.now() - t0 < nextHeap) return;
      sampling = true;
      try {
        const { metrics } = await cdp.send("Performance.getMetrics");
        const used = metrics.find((m) => m.name === "JSHeapUsedSize")?.value;
        if (typeof used !== "number" || !(used > 0)) throw new Error(`no JSHeapUsedSize metric: ${JSON.stringify(metrics.map((m) => m.name))}`);
        heap.push(used);
        nextHeap += 5000;
      } catch (e) {
        heapError = e;
      } finally {
        sampling = false;
      }
    };
    const sampler = setInterval(() => { if (Date.now() - t0 < seconds * 1000) heapSample(); }, 500);
    // The responsiveness limit (see the top): 2 s, or 5 times the 95th percentile of the
    // frame gaps measured so far.
    // (The limit is checked on every gap at the end, against all of them; while the soak runs,
    // the wait for a frame after each action uses the limit of the gaps so far.)
    const gapLimit = () => limitOf(gaps);
    const takeGaps = async () => { gaps.push(...(await page.evaluate(() => window.__ftarmGaps.splice(0)))); };
    const view = (await status(page)).view;
    const viewC = [view[0] + view[2] / 2, view[1] + view[3] / 2];
    // Calibration: 20 frame gaps of the page at rest (nudged) before the first action.
    await until(page, () => gaps.length >= 20, "20 frame gaps before the first action", {
      nudge: async () => { await page.mouse.move(viewC[0], viewC[1] + Math.random()); await takeGaps(); },
    });
    // A soak action's click: waits until the app has it (retried only when it was not
    // received), and that the app drew the frame after it.
    const act = (rectOf, what) => click(page, rectOf, () => true, what, { nudge: viewC });
    while (Date.now() - t0 < seconds * 1000) {
      const s = await status(page);
      if (!s) throw new Error("status element vanished");
      if (typeof s.k !== "number" || !Number.isFinite(s.k) || s.theta_deg.some((t) => typeof t !== "number")) {
        throw new Error(`status not finite: ${JSON.stringify(s)}`);
      }
      const actions = ["drag", "drag", "play"];
      if (s.locks?.length) actions.push("lock");
      if (s.presets?.length) actions.push("preset");
      if (s.files) actions.push("badfile");
      if (s.analysis_start || s.analysis_open) actions.push("analysis");
      const action = pick(actions);
      counts[action] = (counts[action] || 0) + 1;
      if (action === "drag" && s.sliders.length) {
        const i = Math.floor(rand() * s.sliders.length);
        await drag(page, (st) => st.sliders[i], rand(), rand(), () => true, `drag of slider ${i + 1}`, { steps: 5, nudge: viewC });
      } else if (action === "play" && s.play) {
        await act((st) => st.play, "play/pause");
      } else if (action === "lock") {
        const i = Math.floor(rand() * s.locks.length);
        await act((st) => st.locks[i], `lock ${i + 1}`);
      } else if (action === "preset") {
        const i = Math.floor(rand() * s.presets.length);
        await act((st) => st.presets[i], `preset ${i + 1}`);
      } else if (action === "badfile") {
        const junk = pick(['{"name": "x", "joints": [', '{"name":"x","joints":[{"alpha_deg":0,"a":1e9,"d":0}]}',
          "not json at all", '{"name":"x","joints":[{"alpha_deg":0,"a":1,"d":0,"colour":1}]}']);
        writeFileSync(badFile, junk);
        const robot = (await status(page)).robot;
        // pickFile waits until the file reached the app (inputs.loads): the status line is then
        // this load's.
        const after = await pickFile(page, (st) => st.files?.[0], badFile, (st) => (st.file_status || "").startsWith("error"),
          `a bad file load (${JSON.stringify(junk)})`, { nudge: viewC, keys: ["file_status", "robot"] });
        if (after.robot !== robot) throw new Error(`a bad file load changed the robot: ${robot} → ${after.robot}`);
        counts.badfile_refused = (counts.badfile_refused || 0) + 1;
      } else if (action === "analysis") {
        if (!s.analysis_start && !s.analysis_cancel) {
          await click(page, (st) => st.analysis_open, (st) => !!st.analysis_start, "Analyses (opening the window)", { nudge: viewC });
        }
        if (!s.analysis_cancel) {
          let before = null;
          await click(page, (st) => st.analysis_start, (st) => JSON.stringify(st.analysis) !== before,
            "Run in the Analyses window", { nudge: viewC, before: (st) => { before = JSON.stringify(st.analysis); }, keys: ["analysis"] });
          counts.analysis_started = (counts.analysis_started || 0) + 1;
          // Cancel after a random part of the run (the soak's own pace), if it is still going.
          await sleep(500 + 1500 * rand());
        }
        const s2 = await status(page);
        if (s2.analysis_cancel) {
          await click(page, (st) => st.analysis_cancel, (st) => !st.analysis || st.analysis.state !== "running",
            "Cancel in the Analyses window", { nudge: viewC, tries: 1 }).catch((e) => {
            // The run can finish on its own between the status above and the click.
            if (!/no click received/.test(e.message)) throw e;
          });
          counts.analysis_cancelled = (counts.analysis_cancelled || 0) + 1;
        }
      }
      // Responsiveness: a frame must be drawn within the limit of every action.
      const before = (await status(page)).frames;
      const tA = Date.now();
      await page.mouse.move(700 + 10 * rand(), 400);
      for (;;) {
        const f = (await status(page)).frames;
        if (f > before) break;
        if (Date.now() - tA > gapLimit()) throw new Error(`no frame for ${gapLimit().toFixed(0)} ms after ${action}`);
        await sleep(20);
      }
      await takeGaps();
      await sleep(100 + 400 * rand());
      await heapSample();
    }
    await heapSample();
    clearInterval(sampler);
    if (heapError) throw heapError;
    await takeGaps();
  } finally {
    if (context) await context.close();
    server.kill();
    rmSync(profile, { recursive: true, force: true });
  }
  gaps.sort((a, b) => a - b);
  const q = (p) => gaps.length ? gaps[Math.min(gaps.length - 1, Math.floor(p * gaps.length))].toFixed(1) : "n/a";
  const mb = (x) => (x / 1048576).toFixed(1);
  console.log(`soak ${seconds} s: actions ${JSON.stringify(counts)}`);
  console.log(`frame time ms: p50 ${q(0.5)} p99 ${q(0.99)} max ${q(1)} over ${gaps.length} frames`);
  console.log(`JS heap MiB: ${heap.map(mb).join(" ")}`);
  if (errors.length) throw new Error(`console/page errors:\n  ${errors.join("\n  ")}`);
  if (!gaps.length) throw new Error("no frame gaps measured");
  const limit = limitOf(gaps);
  const maxGap = Math.max(...gaps);
  console.log(`responsiveness limit ${limit.toFixed(0)} ms (2 s or 5 × the p95 frame gap), longest gap ${maxGap.toFixed(0)} ms`);
  if (!(maxGap <= limit)) throw new Error(`frame gap of ${maxGap.toFixed(0)} ms (limit ${limit.toFixed(0)} ms) in ${gaps.length} frames`);
  if (heap.length < 6) throw new Error(`only ${heap.length} JS heap samples (need 6: run at least 30 s)`);
  const third = Math.floor(heap.length / 3);
  const avg = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
  const first = avg(heap.slice(0, third)), last = avg(heap.slice(-third));
  if (last > first * 1.5 + 16 * 1048576) throw new Error(`JS heap grows: ${mb(first)} → ${mb(last)} MiB`);
  if (counts.badfile && counts.badfile_refused !== counts.badfile) throw new Error(`bad file loads: ${JSON.stringify(counts)}`);
  console.log("PASS soak");
}

main().catch((e) => { console.error(`FAIL soak: ${e.stack || e}`); process.exit(1); });
