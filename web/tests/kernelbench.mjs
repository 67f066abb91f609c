// wasm vs native throughput on the same workload (src/workload/): loads each build's page with
// `?kernelbench` (no self-motion playing) in headless Chromium, reads µs per K, per K > 0.2
// test and per stepper step, and ms per manifold trace, from the status element, and runs native
// `ftarm bench --json --configurations 20000` in between, for a few alternating rounds.
// Prints every measurement, then the median and best of each figure and wasm/native ratios.
//
// Usage: node web/tests/kernelbench.mjs [DIST ...]        (default: dist/)
// Env: FTARM_ROUNDS (default 3), FTARM_BROWSER_MODES (default "webgl"; also "webgpu"),
//      FTARM_NATIVE=path to the ftarm binary (default target/release/ftarm; "" skips native).
import { chromium } from "playwright-core";
import { spawn, execFileSync } from "node:child_process";
import { mkdtempSync, rmSync, existsSync, readFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, dirname, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import { COMMON_FLAGS as FLAGS, MODE_FLAGS, freePort, sleep, waitFor } from "./harness.mjs";

const here = dirname(fileURLToPath(import.meta.url));
const root = join(here, "..", "..");
const dists = (process.argv.slice(2).length ? process.argv.slice(2) : [join(root, "dist")]).map((d) => resolve(d));
const rounds = Number(process.env.FTARM_ROUNDS || 3);
const modes = (process.env.FTARM_BROWSER_MODES || "webgl").split(",").filter(Boolean);
const native = process.env.FTARM_NATIVE ?? join(root, "target", "release", "ftarm");
const START = "robot=optimized&theta=0,40,100,300,300,250,90";

const load = () => readFileSync("/proc/loadavg", "utf8").split(" ").slice(0, 3).join(" ");
const us = (perS) => 1e6 / perS;
const median = (xs) => { const s = [...xs].sort((a, b) => a - b); const m = s.length >> 1; return s.length % 2 ? s[m] : (s[m - 1] + s[m]) / 2; };
const FIGURES = [["K", "k_per_s", "k_eval_single"], ["K>0.2", "threshold_per_s", "threshold_single"],
                 ["step", "stepper_step_per_s", "stepper_step_single"]];
// Milliseconds per trace of the self-motion manifold (the same in both: a time, not a rate).
const TRACE = ["manifold trace", "manifold_trace_ms", "manifold_trace_ms"];

/** One page load with `?kernelbench`: the app's KernelBench. */
async function browserRun(mode, port) {
  const profile = mkdtempSync(join(tmpdir(), `ftarm-kb-${mode}-`));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium", headless: true,
    args: [...FLAGS, ...MODE_FLAGS[mode]], viewport: { width: 1500, height: 950 },
  });
  try {
    const page = context.pages()[0] || (await context.newPage());
    const errors = [];
    page.on("pageerror", (e) => errors.push(e.message));
    await page.goto(`http://127.0.0.1:${port}/?kernelbench#${START}`);
    const s = await waitFor(async () => {
      const t = await page.evaluate(() => document.getElementById("ftarm-status")?.textContent || "");
      const st = t ? JSON.parse(t) : null;
      return st && st.kernel_bench ? st : null;
    }, "kernel_bench in the status", 60000);
    if (errors.length) throw new Error(errors.join("; "));
    return { renderer: s.renderer, ...s.kernel_bench };
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

function nativeRun() {
  const out = execFileSync(native, ["bench", "--json", "--configurations", "20000"], { encoding: "utf8" });
  return JSON.parse(out);
}

async function main() {
  const servers = [];
  const ports = [];
  for (const d of dists) {
    if (!existsSync(join(d, "index.html"))) throw new Error(`no ${d}/index.html`);
    const port = await freePort();
    servers.push(spawn("python3", ["-m", "http.server", String(port), "--bind", "127.0.0.1", "--directory", d], { stdio: "ignore" }));
    ports.push(port);
  }
  const results = {}; // key → [{k_per_s, …}]
  const push = (key, r) => (results[key] ||= []).push(r);
  try {
    for (const port of ports) {
      await waitFor(async () => { try { return (await fetch(`http://127.0.0.1:${port}/`)).ok; } catch { return false; } },
        "http server", 15000);
    }
    for (let round = 1; round <= rounds; round++) {
      if (native) {
        const r = nativeRun();
        push("native", { k_per_s: r.k_eval_single, threshold_per_s: r.threshold_single, stepper_step_per_s: r.stepper_step_single,
          manifold_trace_ms: r.manifold_trace_ms });
        console.log(`round ${round} ${new Date().toISOString().slice(11, 19)} load ${load()} native: ` +
          FIGURES.map(([n, , k]) => `${n} ${us(r[k]).toFixed(3)} µs`).join(", ") + `, ${TRACE[0]} ${r[TRACE[2]].toFixed(2)} ms`);
      }
      for (const [i, d] of dists.entries()) {
        for (const mode of modes) {
          const r = await browserRun(mode, ports[i]);
          push(`${d} ${mode}`, r);
          console.log(`round ${round} ${new Date().toISOString().slice(11, 19)} load ${load()} ${d} ${mode} (${r.renderer}): ` +
            FIGURES.map(([n, w]) => `${n} ${us(r[w]).toFixed(3)} µs`).join(", ") +
            `, ${TRACE[0]} ${r[TRACE[1]].toFixed(2)} ms (${r.manifold_points} points)`);
        }
      }
    }
  } finally {
    for (const s of servers) s.kill();
  }
  // The machine may be shared: the median is the typical figure, the best the least disturbed.
  const nat = results.native;
  for (const [label, pick] of [["median", median], ["best", (xs) => Math.max(...xs)]]) {
    console.log(`${label} of ${rounds} (µs; ratio to native):`);
    for (const [key, rs] of Object.entries(results)) {
      console.log(`  ${key}: ` + FIGURES.map(([n, w]) => {
        const m = us(pick(rs.map((r) => r[w])));
        const ratio = nat && key !== "native" ? ` (${(m / us(pick(nat.map((r) => r[w])))).toFixed(2)}×)` : "";
        return `${n} ${m.toFixed(3)}${ratio}`;
      }).join(", ") + (() => {
        // A time: the median, or the least (the best) of the rounds.
        const ms = (xs) => (label === "median" ? median(xs) : Math.min(...xs));
        const m = ms(rs.map((r) => r.manifold_trace_ms));
        const ratio = nat && key !== "native" ? ` (${(m / ms(nat.map((r) => r.manifold_trace_ms))).toFixed(2)}×)` : "";
        return `, ${TRACE[0]} ${m.toFixed(2)} ms${ratio}`;
      })());
    }
  }
}

main().catch((e) => { console.error(e); process.exit(1); });
