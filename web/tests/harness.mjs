// Shared pieces of the headless-Chromium tests (browser.test.mjs, soak.mjs, kernelbench.mjs):
// the browser flags per rendering mode, a free local port, polling and the app's status JSON.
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

export async function waitFor(fn, what, timeoutMs = 60000) {
  const t0 = Date.now();
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() - t0 > timeoutMs) throw new Error(`timed out waiting for ${what}`);
    await sleep(100);
  }
}

// The app's hidden `#ftarm-status` JSON (README, "Status keys"), or null before the first frame.
export async function status(page) {
  const text = await page.evaluate(() => document.getElementById("ftarm-status")?.textContent || "");
  return text ? JSON.parse(text) : null;
}
