// Tests of harness.mjs's waiting against a simulated app, without a browser: a
// click that the app does not receive as a click is retried, one that it receives and does not
// act on fails at once naming the step, and a wait's deadline counts the app's frames as well
// as seconds (a slow app gets more time, a stalled one still fails).
import assert from "node:assert/strict";
import { click, pickFile, until } from "./harness.mjs";

// A page whose app draws a frame on every pointer event (and `drawEvery` ms on its own), with
// a button at BUTTON. `lose(n)` says whether the n-th press/release pair is taken as a long
// press (not a click); `acts` whether a click on the button does anything.
const BUTTON = [100, 100, 40, 20];
function fakePage({ lose = () => false, acts = true, framesPerEvent = 1, picker = false } = {}) {
  const st = {
    frames: 1, toggled: 0, picked: null,
    inputs: { pointer: null, presses: 0, releases: 0, clicks: 0, last_click: null, keys: 0, drops: 0, pickers: 0, loads: 0, downloads: 0 },
    button: BUTTON,
  };
  let pairs = 0, chooserWaiters = [];
  const inside = ([x, y]) => x >= BUTTON[0] && x <= BUTTON[0] + BUTTON[2] && y >= BUTTON[1] && y <= BUTTON[1] + BUTTON[3];
  let pos = [0, 0];
  const page = {
    st,
    mouse: {
      move: async (x, y) => { pos = [x, y]; st.inputs.pointer = [x, y]; st.frames += framesPerEvent; },
      down: async () => { st.inputs.presses++; st.frames += framesPerEvent; },
      up: async () => {
        st.inputs.releases++;
        st.frames += framesPerEvent;
        if (!lose(pairs++)) {
          st.inputs.clicks++;
          st.inputs.last_click = [...pos];
          if (acts && inside(pos)) {
            st.toggled++;
            if (picker) {
              st.inputs.pickers++;
              const chooser = { setFiles: async (f) => { st.picked = f; st.inputs.loads++; st.frames++; } };
              chooserWaiters.forEach((w) => w(chooser));
              chooserWaiters = [];
            }
          }
        }
      },
    },
    evaluate: async () => JSON.stringify(st),
    waitForEvent: (name) => new Promise((resolve) => { if (name === "filechooser") chooserWaiters.push(resolve); }),
  };
  return page;
}

const tests = {
  "a received click acts once": async () => {
    const page = fakePage();
    const s = await click(page, (s) => s.button, (s) => s.toggled > 0, "the button");
    assert.equal(s.toggled, 1);
    assert.equal(page.st.inputs.presses, 1, "one press: no retry");
  },
  "a release not taken as a click is retried, only that": async () => {
    const page = fakePage({ lose: (n) => n < 2 });
    const s = await click(page, (s) => s.button, (s) => s.toggled > 0, "the button");
    assert.equal(s.toggled, 1, "toggled once, not three times");
    assert.equal(page.st.inputs.presses, 3, "two lost clicks, then one received");
  },
  "a click received and not acted on fails without a retry, naming the step": async () => {
    const page = fakePage({ acts: false });
    await assert.rejects(
      click(page, (s) => s.button, (s) => s.toggled > 0, "the inert button", { seconds: 0.2, frames: 5 }),
      /the inert button \(the click at .* was received/);
    assert.equal(page.st.inputs.presses, 1, "no retry of a received click");
  },
  "clicks never received as clicks fail after the tries": async () => {
    const page = fakePage({ lose: () => true });
    await assert.rejects(click(page, (s) => s.button, (s) => s.toggled > 0, "the lossy button", { tries: 3 }),
      /the lossy button: no click received in 3 tries/);
    assert.equal(page.st.inputs.presses, 3);
  },
  "a wait outlasts its seconds while the app has drawn few frames": async () => {
    const page = fakePage();
    let polls = 0;
    const t0 = Date.now();
    // The app draws a frame only on every 4th poll's nudge; the condition holds at frame 40.
    const s = await until(page, (s) => s.frames >= 40, "frame 40",
      { seconds: 0.05, frames: 60, nudge: async () => { if (++polls % 4 === 0) page.st.frames++; } });
    assert.ok(s.frames >= 40);
    assert.ok(Date.now() - t0 > 50, "it waited past its seconds because the frames had not passed");
  },
  "a stalled app fails at the cap": async () => {
    const page = fakePage();
    await assert.rejects(until(page, () => false, "something", { seconds: 0.05, frames: 10, cap: 0.3 }),
      /timed out waiting for something: .* 0 app frames/);
  },
  "a picker: the app's count, the browser's chooser, the file's arrival": async () => {
    const page = fakePage({ picker: true });
    const s = await pickFile(page, (s) => s.button, "/tmp/x.json", (s) => s.picked === "/tmp/x.json", "Load…");
    assert.equal(s.inputs.pickers, 1);
    assert.equal(s.inputs.loads, 1);
  },
};

let failed = 0;
for (const [name, fn] of Object.entries(tests)) {
  try {
    await fn();
    console.log(`ok   ${name}`);
  } catch (e) {
    failed++;
    console.log(`FAIL ${name}: ${e.stack || e}`);
  }
}
if (failed) process.exit(1);
console.log("PASS harness");
