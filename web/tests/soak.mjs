// Browser soak of the built web app (issue 6): drives dist/ in headless Debian chromium for
// FTARM_SOAK_SECONDS (default 600; .ci runs 60) with random slider drags, play/pause, joint
// locks, preset switches, bad robot-file loads and (when the app offers it) an analysis
// started and cancelled. Fails on any console error or page error, on a status that is not
// finite, on a frame gap over 2 s (UI unresponsive: no frame within 2 s of an action, and no
// requestAnimationFrame gap over 2 s once the app runs), on a bad file load that does not show
// an error or changes the robot, on too few JS heap samples (one every 5 s, at least 6) or a
// missing heap metric, or on JS heap growth without bound. Prints frame-time percentiles, heap
// samples and action counts.
import { chromium } from "playwright-core";
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync, writeFileSync, existsSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname } from "node:path";
import { fileURLToPath } from "node:url";
import { COMMON_FLAGS, freePort, sleep, status } from "./harness.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const dist = join(here, "..", "..", "dist");
const seconds = Number(process.env.FTARM_SOAK_SECONDS || 600);
let seed = Number(process.env.FTARM_SOAK_SEED || 1);
const rand = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
const pick = (xs) => xs[Math.floor(rand() * xs.length)];
const center = ([x, y, w, h]) => [x + w / 2, y + h / 2];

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
    page.on("filechooser", async (fc) => {
      const junk = pick(['{"name": "x", "joints": [', '{"name":"x","joints":[{"alpha_deg":0,"a":1e9,"d":0}]}',
        "not json at all", '{"name":"x","joints":[{"alpha_deg":0,"a":1,"d":0,"colour":1}]}']);
      writeFileSync(badFile, junk);
      await fc.setFiles(badFile).catch((e) => errors.push(`file chooser: ${e.message}`));
    });
    await page.addInitScript(() => {
      window.__ftarmGaps = [];
      let last = performance.now();
      const tick = (t) => { window.__ftarmGaps.push(t - last); last = t; requestAnimationFrame(tick); };
      requestAnimationFrame(tick);
    });
    await page.goto(`http://127.0.0.1:${port}/#robot=optimized&theta=0,40,100,300,300,250,90`);
    for (let i = 0; i < 600; i++) { const s = await status(page); if (s && s.frames > 2) break; await sleep(100); }
    const cdp = await context.newCDPSession(page);
    await cdp.send("Performance.enable");
    // Frame gaps count from here: loading and compiling the wasm is not a frame gap.
    await page.evaluate(() => window.__ftarmGaps.splice(0));
    const t0 = Date.now();
    let nextHeap = 0;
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
      const act = pick(actions);
      counts[act] = (counts[act] || 0) + 1;
      if (act === "drag" && s.sliders.length) {
        const [x, y, w, h] = pick(s.sliders);
        await page.mouse.move(x + w * rand(), y + h / 2);
        await page.mouse.down();
        for (let i = 0; i < 5; i++) await page.mouse.move(x + w * rand(), y + h / 2);
        await page.mouse.up();
      } else if (act === "play" && s.play) {
        await page.mouse.click(...center(s.play));
      } else if (act === "lock") {
        await page.mouse.click(...center(pick(s.locks)));
      } else if (act === "preset") {
        await page.mouse.click(...center(pick(s.presets)));
      } else if (act === "badfile") {
        await page.mouse.click(...center(s.files[0]));
        let after = null;
        for (let i = 0; i < 40 && !after; i++) {
          await sleep(100);
          const s2 = await status(page);
          if (s2.file_status && s2.file_status.startsWith("error")) after = s2;
        }
        if (!after) throw new Error(`a bad file load showed no error: ${JSON.stringify((await status(page)).file_status)}`);
        if (after.robot !== s.robot) throw new Error(`a bad file load changed the robot: ${s.robot} → ${after.robot}`);
        counts.badfile_refused = (counts.badfile_refused || 0) + 1;
      } else if (act === "analysis") {
        let sa = s;
        if (!sa.analysis_start) {
          // Open the Analyses window first (egui acts on the click in a later frame).
          await page.mouse.click(...center(sa.analysis_open));
          for (let i = 0; i < 40 && !sa.analysis_start; i++) {
            await sleep(100);
            await page.mouse.move(700 + 10 * rand(), 400);
            sa = await status(page);
          }
        }
        if (sa.analysis_start) {
          await page.mouse.click(...center(sa.analysis_start));
          counts.analysis_started = (counts.analysis_started || 0) + 1;
        }
        await sleep(500 + 1500 * rand());
        const s2 = await status(page);
        if (s2.analysis_cancel) {
          await page.mouse.click(...center(s2.analysis_cancel));
          counts.analysis_cancelled = (counts.analysis_cancelled || 0) + 1;
        }
      }
      // Responsiveness: a frame must be drawn within 2 s of every action.
      const before = (await status(page)).frames;
      const tA = Date.now();
      await page.mouse.move(700 + 10 * rand(), 400);
      for (;;) {
        const f = (await status(page)).frames;
        if (f > before) break;
        if (Date.now() - tA > 2000) throw new Error(`no frame for 2 s after ${act}`);
        await sleep(20);
      }
      await sleep(100 + 400 * rand());
      if (Date.now() - t0 >= nextHeap) {
        const { metrics } = await cdp.send("Performance.getMetrics");
        const used = metrics.find((m) => m.name === "JSHeapUsedSize")?.value;
        if (typeof used !== "number" || !(used > 0)) throw new Error(`no JSHeapUsedSize metric: ${JSON.stringify(metrics.map((m) => m.name))}`);
        heap.push(used);
        gaps.push(...(await page.evaluate(() => window.__ftarmGaps.splice(0))));
        nextHeap += 5000;
      }
    }
    gaps.push(...(await page.evaluate(() => window.__ftarmGaps.splice(0))));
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
  const maxGap = gaps.length ? gaps[gaps.length - 1] : Infinity;
  if (!(maxGap <= 2000)) throw new Error(`frame gap of ${maxGap.toFixed(0)} ms (over 2 s) in ${gaps.length} frames`);
  if (heap.length < 6) throw new Error(`only ${heap.length} JS heap samples (need 6: run at least 30 s)`);
  const third = Math.floor(heap.length / 3);
  const avg = (xs) => xs.reduce((a, b) => a + b, 0) / xs.length;
  const first = avg(heap.slice(0, third)), last = avg(heap.slice(-third));
  if (last > first * 1.5 + 16 * 1048576) throw new Error(`JS heap grows: ${mb(first)} → ${mb(last)} MiB`);
  if (counts.badfile && counts.badfile_refused !== counts.badfile) throw new Error(`bad file loads: ${JSON.stringify(counts)}`);
  console.log("PASS soak");
}

main().catch((e) => { console.error(`FAIL soak: ${e.stack || e}`); process.exit(1); });
